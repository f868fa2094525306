#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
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
const std::string kSteady = kSim + " steady --config " + kDefault;

// The shape CSV carries 12 significant digits: half a unit in the 12th figure, relative.
constexpr double kCsvRelTol = 5e-12;
// The held solve closes the root to 1e-9 m; tensions follow to ~1e-6 N (see steady_state_test).
constexpr double kHeldTensionTol = 1e-5;   // [N]
constexpr double kHeldPositionTol = 1e-8;  // [m]

nlohmann::json RunJson(const std::string& args) {
  const auto r = test::RunCommand(kSteady + " " + args + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

TEST(AarSimSteady, PrintsThePlausibleDefaultState) {
  const auto j = RunJson("");
  for (const char* key : {"drogue_trail_m", "drogue_drop_m", "drogue_lateral_m", "tension_root_N",
                          "tension_drogue_N", "root_angle_deg", "drogue_pitch_deg"}) {
    ASSERT_TRUE(j.contains(key) && j[key].is_number()) << key << " in " << j.dump();
  }
  // seed §2.2: refuelling 5-10 m below the tanker with a 30 m hose
  EXPECT_GT(j["drogue_drop_m"].get<double>(), 5.0);
  EXPECT_LT(j["drogue_drop_m"].get<double>(), 10.0);
  EXPECT_GT(j["drogue_trail_m"].get<double>(), 25.0);
  EXPECT_LT(j["drogue_trail_m"].get<double>(), 30.0);
  EXPECT_EQ(j["drogue_lateral_m"].get<double>(), 0.0);
  EXPECT_GT(j["tension_root_N"].get<double>(), j["tension_drogue_N"].get<double>());
  EXPECT_GT(j["tension_drogue_N"].get<double>(), 0.0);
  EXPECT_GT(j["root_angle_deg"].get<double>(), 0.0);
  EXPECT_LT(j["root_angle_deg"].get<double>(), 90.0);
  EXPECT_FALSE(j["held"].get<bool>());
}

TEST(AarSimSteady, SideslipMovesTheBasketDownwind) {
  const auto j = RunJson("--set flight.sideslip_deg=5");
  EXPECT_LT(j["drogue_lateral_m"].get<double>(), -1.0);  // wind from the right: basket left
}

TEST(AarSimSteady, PrintsKeysToStderrWithoutJson) {
  const auto r = test::RunCommand(kSteady);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("drogue_drop_m: "), std::string::npos) << r.err;
}

TEST(AarSimSteady, WritesTheShapeFile) {
  const std::string path = std::string(AAR_BINARY_DIR) + "/steady_shape.csv";
  const auto j = RunJson("--steps 300 --shape " + path);
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "s_m,x_A_m,y_A_m,z_A_m,tension_N");
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<double> row;
    for (std::string cell; std::getline(ss, cell, ',');) row.push_back(std::stod(cell));
    ASSERT_EQ(row.size(), 5u) << line;
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 301u);
  EXPECT_EQ(rows.front()[0], 0.0);
  EXPECT_EQ(rows.front()[1], 0.0);
  EXPECT_NEAR(rows.front()[4], j["tension_root_N"].get<double>(), kCsvRelTol * rows.front()[4]);
  EXPECT_NEAR(rows.back()[0], 30.0, kCsvRelTol * 30.0);
  EXPECT_NEAR(-rows.back()[1], j["drogue_trail_m"].get<double>(),
              kCsvRelTol * 30.0);  // x_A aft < 0
  EXPECT_NEAR(rows.back()[3], j["drogue_drop_m"].get<double>(), kCsvRelTol * 30.0);
}

TEST(AarSimSteady, DrawsAPng) {
  const std::string path = std::string(AAR_BINARY_DIR) + "/steady_plot.png";
  std::remove(path.c_str());
  RunJson("--plot " + path);
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << path;
  char magic[8] = {};
  in.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

TEST(AarSimSteady, HoldAtTheFreePositionReproducesTheFreeState) {
  const auto free = RunJson("");
  std::ostringstream hold;
  hold.precision(17);
  hold << "--hold " << free["drogue_trail_m"].get<double>() << " "
       << free["drogue_lateral_m"].get<double>() << " " << free["drogue_drop_m"].get<double>();
  const auto held = RunJson(hold.str());
  EXPECT_TRUE(held["held"].get<bool>());
  EXPECT_NEAR(held["tension_root_N"].get<double>(), free["tension_root_N"].get<double>(),
              kHeldTensionTol);
  EXPECT_NEAR(held["tension_drogue_N"].get<double>(), free["tension_drogue_N"].get<double>(),
              kHeldTensionTol);
  EXPECT_NEAR(held["drogue_drop_m"].get<double>(), free["drogue_drop_m"].get<double>(),
              kHeldPositionTol);
  ASSERT_EQ(held["probe_force_trail_lateral_drop_N"].size(), 3u);
}

TEST(AarSimSteady, ProbePushingForwardTakesTension) {
  const auto j = RunJson("--hold 28 0 7");
  EXPECT_NEAR(j["drogue_trail_m"].get<double>(), 28.0, kHeldPositionTol);
  EXPECT_LT(j["probe_force_trail_lateral_drop_N"][0].get<double>(),
            0.0);  // the probe pushes forward
  EXPECT_LT(j["tension_drogue_N"].get<double>(), RunJson("")["tension_drogue_N"].get<double>());
}

TEST(AarSimSteady, UnreachableHoldExitsTwoWithOneLine) {
  for (const char* hold : {"40 0 0", "1 0 0"}) {
    SCOPED_TRACE(hold);
    const auto r = test::RunCommand(kSteady + " --json --hold " + hold);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
    EXPECT_NE(r.err.find("hold position"), std::string::npos) << r.err;
  }
}

TEST(AarSimSteady, HoldNeedsThreeNumbers) {
  const auto r = test::RunCommand(kSteady + " --hold 28 0");
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

TEST(AarSimSteady, OverstrainedHoseFailsWithExitOne) {
  const auto r = test::RunCommand(kSteady + " --set hose.axial_stiffness_N=1.0e4");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("strain"), std::string::npos) << r.err;
}

TEST(AarSimSteady, HostilePlotPathsRunNoCommand) {
  const auto dir = std::filesystem::path(AAR_BINARY_DIR) / "steady_hostile";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto marker = dir / "MARKER";
  int k = 0;
  for (const std::string& text : test::HostileTexts(marker)) {
    const auto png = dir / ("p" + std::to_string(k++) + text + ".png");
    std::filesystem::create_directories(png.parent_path());  // the text's own slashes
    const auto r = test::RunArgv({kSim, "steady", "--config", kDefault, "--plot", png.string()});
    EXPECT_EQ(r.exit_code, 0) << text << ": " << r.err;
    EXPECT_TRUE(std::filesystem::exists(png)) << text;
    EXPECT_FALSE(std::filesystem::exists(marker)) << "ran a command from: " << text;
  }
  for (const std::string& text : test::ControlTexts(marker)) {
    const auto r = test::RunArgv(
        {kSim, "steady", "--config", kDefault, "--plot", (dir / (text + ".png")).string()});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
    EXPECT_NE(r.err.find("--plot"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(marker)) << "ran a command from: " << text;
  }
}

}  // namespace
}  // namespace aar
