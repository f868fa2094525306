#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/hostile_text.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/test_config.hpp"

namespace aar {
namespace {

const std::string kSim = AAR_SIM_EXE;
const std::string kDefault = test::TestConfigPath();
const std::string kFlow = kSim + " flow --config " + kDefault;

/// Expects exit code 2 and one line on stderr naming every fragment.
void ExpectBadInput(const test::CommandResult& r, const std::vector<std::string>& fragments) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
  for (const auto& f : fragments) EXPECT_NE(r.err.find(f), std::string::npos) << r.err;
}

TEST(AarSimFlow, PointAsJsonListsEachTermAndTheirSum) {
  const auto r = test::RunCommand(kFlow + " --point -30 0 0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frame"], "T");
  EXPECT_EQ(j["point_T_m"][0], -30.0);
  const auto& inc = j["increments_mps"];
  ASSERT_TRUE(inc.contains("free_stream"));
  ASSERT_TRUE(inc.contains("tanker_wake"));
  ASSERT_TRUE(inc.contains("slipstream"));
  // level flight at 110 m/s: the air runs aft; between the vortices it runs down
  EXPECT_EQ(inc["free_stream"][0], -110.0);
  EXPECT_GT(inc["tanker_wake"][2].get<double>(), 1.0);
  // the printed total is the sum of the printed terms (17 digits each: a few roundings)
  constexpr double kSumTol = 1e-12;
  for (std::size_t c = 0; c < 3; ++c) {
    double sum = 0.0;
    for (const auto& [name, v] : inc.items()) sum += v[c].get<double>();
    EXPECT_NEAR(j["total_mps"][c].get<double>(), sum, kSumTol);
  }
}

TEST(AarSimFlow, ReceiverAddsItsBowWaveAndTurbulenceIsNotInTheSteadyPicture) {
  // 8 m ahead of the receiver's reference point, 2 m ahead of its radome on the nose's axis:
  // inside its table's box
  const std::string bow = kFlow + " --set flow.receiver_bow_wave.enabled=true";
  const auto with = test::RunCommand(bow + " --point -32 12.4 9 --receiver -40 12.4 9 --json");
  ASSERT_EQ(with.exit_code, 0) << with.err;
  const auto j = nlohmann::json::parse(with.out);
  EXPECT_EQ(j["receiver_T_m"][0], -40.0);
  EXPECT_EQ(j["point_T_m"][0], -32.0);
  const auto& inc = j["increments_mps"];
  ASSERT_TRUE(inc.contains("bow_wave"));
  ASSERT_TRUE(inc.contains("turbulence"));
  // ahead of the nose the bow wave opposes the free stream: it pushes the air forward (+x_T)
  EXPECT_GT(inc["bow_wave"][0].get<double>(), 0.0);
  for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(inc["turbulence"][c], 0.0);
  // without a receiver the bow wave is zero
  const auto without = test::RunCommand(bow + " --point -32 12.4 9 --json");
  ASSERT_EQ(without.exit_code, 0) << without.err;
  const auto k = nlohmann::json::parse(without.out);
  EXPECT_TRUE(k["receiver_T_m"].is_null());
  for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(k["increments_mps"]["bow_wave"][c], 0.0);
}

TEST(AarSimFlow, SwitchedOffWakeGivesZeroIncrement) {
  const auto r = test::RunCommand(kFlow +
                                  " --set flow.tanker_wake.enabled=false"
                                  " --point -30 0 0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(j["increments_mps"]["tanker_wake"][c], 0.0);
}

TEST(AarSimFlow, PlaneWritesCsvAndPng) {
  const std::string dir = std::string(AAR_BINARY_DIR) + "/flow_command_test_out";
  std::filesystem::remove_all(dir);
  const auto r = test::RunCommand(kFlow + " --plane yz --at -40 --resolution 21 --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream csv(dir + "/flow_yz.csv");
  ASSERT_TRUE(csv.good());
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("x_m,y_m,z_m,free_stream_x_mps", 0), 0u) << header;
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 21 * 21);
  // a PNG file starts with its 8-byte signature
  std::ifstream png(dir + "/flow_yz.png", std::ios::binary);
  char sig[8] = {};
  png.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
}

TEST(AarSimFlow, BadArgumentsExitTwo) {
  ExpectBadInput(test::RunCommand(kFlow), {"exactly one of --point"});
  ExpectBadInput(test::RunCommand(kFlow + " --point 1 2"), {"--point"});
  ExpectBadInput(test::RunCommand(kFlow + " --point 1 2 3 --plane yz --out /tmp/x"),
                 {"exactly one of --point"});
  ExpectBadInput(test::RunCommand(kFlow + " --plane zz --out /tmp/x"), {"--plane"});
  ExpectBadInput(test::RunCommand(kFlow + " --plane yz"), {"--out DIR"});
  ExpectBadInput(test::RunCommand(kFlow + " --plane yz --resolution 1 --out /tmp/x"),
                 {"--resolution"});
  ExpectBadInput(test::RunCommand(kFlow + " --plane yz --extent 5 1 0 1 --out /tmp/x"),
                 {"--extent", "U_MIN < U_MAX"});
  ExpectBadInput(test::RunCommand(kFlow + " --point a b c"), {"--point"});
  ExpectBadInput(test::RunCommand(kFlow + " --point 1 2 3 --receiver 1 2"), {"--receiver"});
}

TEST(AarSimFlow, NonFiniteAndAbsurdCoordinatesAreBadInput) {
  const std::string dir = std::string(AAR_BINARY_DIR) + "/flow_absurd";
  ExpectBadInput(test::RunCommand(kFlow + " --plane yz --at nan --out " + dir), {"--at", "nan"});
  ExpectBadInput(test::RunCommand(kFlow + " --plane yz --at inf --out " + dir), {"--at", "inf"});
  ExpectBadInput(test::RunCommand(kFlow + " --point 1e308 0 0 --json"),
                 {"--point", "1e+308", "finite and within"});
  ExpectBadInput(test::RunCommand(kFlow + " --point -30 0 0 --receiver 0 nan 0"),
                 {"--receiver", "nan"});
  ExpectBadInput(test::RunCommand(kFlow + " --plane xy --extent 0 1e300 0 1 --out " + dir),
                 {"--extent", "1e+300"});
}

TEST(AarSimFlow, HostileOutputFoldersRunNoCommandInThePlot) {
  const auto dir = std::filesystem::path(AAR_BINARY_DIR) / "flow_hostile";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto marker = dir / "MARKER";
  auto slice = [&](const std::string& out) {
    return test::RunArgv(
        {kSim, "flow", "--config", kDefault, "--plane", "yz", "--resolution", "4", "--out", out});
  };
  int k = 0;
  for (const std::string& text : test::HostileTexts(marker)) {
    const std::string out = (dir / ("d" + std::to_string(k++) + text)).string();
    const auto r = slice(out);
    EXPECT_EQ(r.exit_code, 0) << text << ": " << r.err;
    EXPECT_TRUE(std::filesystem::exists(out + "/flow_yz.png")) << text;
    EXPECT_FALSE(std::filesystem::exists(marker)) << "ran a command from: " << text;
  }
  for (const std::string& text : test::ControlTexts(marker)) {
    ExpectBadInput(slice((dir / ("d" + text)).string()), {"--out", "control character"});
    EXPECT_FALSE(std::filesystem::exists(marker)) << "ran a command from: " << text;
  }
}

}  // namespace
}  // namespace aar
