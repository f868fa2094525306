#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/hostile_text.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/test_config.hpp"

namespace aar {
namespace {

const std::string kSim = AAR_SIM_EXE;
const std::string kDefault = test::TestConfigPath();

/// A 2 s heave pulse: short enough for a coarse reference model to run in a fraction of a second.
std::string WriteShortScenario(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "pulse.yaml").string();
  std::ofstream(path) << "description: short heave pulse\n"
                         "duration_s: 2.0\n"
                         "tanker:\n"
                         "  start_position_m: [0.0, 0.0, -3048.0]\n"
                         "  true_airspeed_mps: 110.0\n"
                         "  alpha_deg: 3.0\n"
                         "  segments:\n"
                         "    - {kind: vertical_gust, duration_s: 2.0, gust_amplitude_m: 0.1,"
                         " gust_period_s: 1.0}\n";
  return path;
}

TEST(AarSimCompare, WritesTheDifferencesAndBothCpuCosts) {
  const auto dir = std::filesystem::path(AAR_BINARY_DIR) / "compare_command_test";
  const std::string scenario = WriteShortScenario(dir);
  const std::string out = (dir / "out").string();
  const auto r =
      test::RunCommand(kSim + " compare --config " + kDefault + " --scenario " + scenario +
                       " --out " + out + " --set reference.segments=10 --modes 4 --no-plot");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out + "/summary.json");
  ASSERT_TRUE(in) << "summary.json";
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["reference_segments"].get<int>(), 10);
  EXPECT_GT(j["basket_difference_max_m"].get<double>(), 0.0);
  EXPECT_LE(j["basket_difference_rms_m"].get<double>(), j["basket_difference_max_m"].get<double>());
  EXPECT_GT(j["reference_cpu_s_per_simulated_s"].get<double>(), 0.0);
  EXPECT_GT(j["modal_cpu_s_per_simulated_s"].get<double>(), 0.0);
  ASSERT_EQ(j["modes_sweep"].size(), 1U);
  EXPECT_EQ(j["modes_sweep"][0]["functions_per_direction"].get<int>(), 4);
  // default shape times: a quarter, half, three quarters and the end of the run
  EXPECT_EQ(j["shape_difference"].size(), 4U);
  EXPECT_TRUE(std::filesystem::exists(out + "/compare.csv"));
  EXPECT_TRUE(std::filesystem::exists(out + "/shapes.csv"));
}

TEST(AarSimCompare, SweepsTheReferenceAgainstItsNextFinerSetting) {
  const auto dir = std::filesystem::path(AAR_BINARY_DIR) / "compare_command_test_sweep";
  const std::string scenario = WriteShortScenario(dir);
  const std::string out = (dir / "out").string();
  const auto r = test::RunCommand(kSim + " compare --config " + kDefault + " --scenario " +
                                  scenario + " --out " + out +
                                  " --set reference.segments=10 --reference-segments 10,8"
                                  " --reference-rtol 1e-5,1e-4 --no-plot");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out + "/summary.json");
  ASSERT_TRUE(in) << "summary.json";
  const nlohmann::json j = nlohmann::json::parse(in);
  const nlohmann::json& segments = j["reference_convergence"]["segments"];
  ASSERT_EQ(segments.size(), 2U);
  // ordered coarse to fine, each against the next finer; the finest has nothing to compare with
  EXPECT_EQ(segments[0]["segments"].get<int>(), 8);
  EXPECT_EQ(segments[0]["against"]["segments"].get<int>(), 10);
  // a coarser lumping moves the basket: O(l0^2) of a 0.1 m pulse response is not zero
  EXPECT_GT(segments[0]["basket_change_max_m"].get<double>(), 0.0);
  EXPECT_FALSE(segments[1].contains("against"));
  const nlohmann::json& tolerance = j["reference_convergence"]["tolerance"];
  ASSERT_EQ(tolerance.size(), 2U);
  EXPECT_DOUBLE_EQ(tolerance[0]["rtol"].get<double>(), 1e-4);
  EXPECT_DOUBLE_EQ(tolerance[0]["against"]["rtol"].get<double>(), 1e-5);
  EXPECT_GT(tolerance[1]["cpu_s_per_simulated_s"].get<double>(), 0.0);
}

TEST(AarSimCompare, RejectsABadReferenceTolerance) {
  const auto dir = std::filesystem::path(AAR_BINARY_DIR) / "compare_command_test_bad_rtol";
  const std::string scenario = WriteShortScenario(dir);
  const auto r =
      test::RunCommand(kSim + " compare --config " + kDefault + " --scenario " + scenario +
                       " --out " + (dir / "out").string() + " --reference-rtol 1e-6,0.5");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--reference-rtol"), std::string::npos) << r.err;
}

TEST(AarSimCompare, RejectsABadModeList) {
  const auto dir = std::filesystem::path(AAR_BINARY_DIR) / "compare_command_test_bad";
  const std::string scenario = WriteShortScenario(dir);
  const auto r = test::RunCommand(kSim + " compare --config " + kDefault + " --scenario " +
                                  scenario + " --out " + (dir / "out").string() + " --modes 4,x");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--modes"), std::string::npos) << r.err;
}

/// The short pulse described by `description` (a YAML single-quoted scalar: ' doubled).
std::string WriteDescribedScenario(const std::filesystem::path& path,
                                   const std::string& description) {
  std::string quoted;
  for (const char c : description) {
    quoted += c;
    if (c == '\'') quoted += '\'';
  }
  std::ofstream(path) << "description: '" << quoted << "'\nduration_s: 0.2\n"
                      << "tanker:\n  start_position_m: [0.0, 0.0, -3048.0]\n"
                      << "  true_airspeed_mps: 110.0\n  alpha_deg: 3.0\n"
                      << "  segments:\n    - {kind: straight, duration_s: 0.2}\n";
  return path.string();
}

TEST(AarSimCompare, HostileDescriptionsAndFoldersRunNoCommandInThePlot) {
  const auto dir = std::filesystem::path(AAR_BINARY_DIR) / "compare_hostile";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto marker = dir / "MARKER";
  const std::vector<std::string> fast = {"--set", "reference.segments=10", "--modes", "4"};
  auto compare = [&](const std::string& scenario, const std::string& out) {
    std::vector<std::string> argv = {kSim,         "compare", "--config", kDefault,
                                     "--scenario", scenario,  "--out",    out};
    argv.insert(argv.end(), fast.begin(), fast.end());
    return test::RunArgv(argv);
  };
  int k = 0;
  for (const std::string& text : test::HostileTexts(marker)) {
    const std::string scenario =
        WriteDescribedScenario(dir / ("s" + std::to_string(k) + ".yaml"), text);
    const std::string out = (dir / ("out" + std::to_string(k++) + text)).string();
    const auto r = compare(scenario, out);
    EXPECT_EQ(r.exit_code, 0) << text << ": " << r.err;
    EXPECT_TRUE(std::filesystem::exists(out + "/trajectories.png")) << text;
    EXPECT_FALSE(std::filesystem::exists(marker)) << "ran a command from: " << text;
  }
  // a newline: YAML's single-quoted scalars fold line breaks, so the double-quoted escape is used
  for (const std::string& text : test::ControlTexts(marker)) {
    std::string escaped;
    for (const char c : text)
      escaped += c == '\n'   ? std::string("\\n")
                 : c == '\r' ? std::string("\\r")
                             : std::string(1, c);
    for (char& c : escaped) {
      if (c == '"') c = '\'';
    }
    const auto path = dir / "control.yaml";
    std::ofstream(path) << "description: \"" << escaped << "\"\nduration_s: 0.2\n"
                        << "tanker:\n  start_position_m: [0.0, 0.0, -3048.0]\n"
                        << "  true_airspeed_mps: 110.0\n  alpha_deg: 3.0\n"
                        << "  segments:\n    - {kind: straight, duration_s: 0.2}\n";
    auto r = compare(path.string(), (dir / "control").string());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
    r = compare(WriteDescribedScenario(dir / "plain.yaml", "plain"),
                (dir / ("out" + text)).string());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(marker)) << "ran a command from: " << text;
  }
}

}  // namespace
}  // namespace aar
