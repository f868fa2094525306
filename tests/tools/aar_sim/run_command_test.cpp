#include <filesystem>
#include <fstream>
#include <ostream>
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
const std::string kScenarios = std::string(AAR_SOURCE_DIR) + "/config/scenarios/";

nlohmann::json Summary(const std::string& dir) {
  std::ifstream in(dir + "/summary.json");
  return nlohmann::json::parse(in);
}

TEST(AarSimRun, ApproachWritesHistoriesSummaryAndPlot) {
  const std::string dir = std::string(AAR_BINARY_DIR) + "/run_approach";
  const auto r = test::RunCommand(kSim + " run --config " + kDefault + " --scenario " + kScenarios +
                                  "approach.yaml --out " + dir + " --plot");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = Summary(dir);
  EXPECT_EQ(j["frames"], 4000);
  EXPECT_EQ(j["rejected_steps"], 0);
  // seed Fig. 12: the bow wave moves the basket sideways by centimetres
  EXPECT_GT(j["basket_lateral_peak_to_peak_m"].get<double>(), 0.01);
  EXPECT_TRUE(std::ifstream(dir + "/fig12.png").good());
  // a receiver flies: the docking picture too, without events
  EXPECT_TRUE(std::ifstream(dir + "/docking.png").good());
  EXPECT_TRUE(std::ifstream(dir + "/coefficients.csv").good());
  EXPECT_NE(r.err.find("100%"), std::string::npos);  // the progress bar ran to the end
}

TEST(AarSimRun, ADockingRunDrawsItsViewsPushInReelAndTensionWithTheEvents) {
  // issue: --plot draws the approach in three views, push-in, reel travel and tension with the
  // events marked (docking.png, beside fig12.png); dock.yaml has a capture and a disconnect
  const std::string dir = std::string(AAR_BINARY_DIR) + "/run_dock_plot";
  const auto r = test::RunCommand(kSim + " run --config " + kDefault + " --scenario " + kScenarios +
                                  "dock.yaml --out " + dir + " --plot");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = Summary(dir);
  EXPECT_EQ(j["events"]["capture"].get<int>(), 1);
  EXPECT_LT(j["hose_length_min_m"].get<double>(), j["hose_length_final_m"].get<double>() - 1.0);
  EXPECT_TRUE(std::ifstream(dir + "/fig12.png").good());
  const auto png = std::filesystem::path(dir) / "docking.png";
  ASSERT_TRUE(std::filesystem::exists(png));
  EXPECT_GT(std::filesystem::file_size(png), 10000U);  // six panels, not an empty canvas
}

TEST(AarSimRun, TheSameRunTwiceEndsInTheSameState) {
  const std::string a = std::string(AAR_BINARY_DIR) + "/run_gust_a";
  const std::string b = std::string(AAR_BINARY_DIR) + "/run_gust_b";
  for (const auto& dir : {a, b}) {
    std::string command = kSim;
    command += " run --config ";
    command += kDefault;
    command += " --scenario ";
    command += kScenarios;
    command += "gust.yaml --out ";
    command += dir;
    const auto r = test::RunCommand(command);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(Summary(a)["final_state_hash"], Summary(b)["final_state_hash"]);
}

TEST(AarSimRun, MissingScenarioExitsTwo) {
  const auto r = test::RunCommand(kSim + " run --config " + kDefault +
                                  " --scenario /nonexistent.yaml --out /tmp/aar_run_none");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("/nonexistent.yaml"), std::string::npos) << r.err;
}

/// A straight-flight scenario of `duration` (default 0.2 s) described by `description` (YAML
/// double-quoted, escaped).
std::string WriteDescribedScenario(const std::filesystem::path& path,
                                   const std::string& description,
                                   const std::string& duration = "0.2") {
  std::string quoted;
  for (const char c : description) {
    if (c == '"' || c == '\\') quoted += '\\';
    if (c == '\n') {
      quoted += "\\n";
    } else if (c == '\r') {
      quoted += "\\r";
    } else {
      quoted += c;
    }
  }
  std::ofstream(path) << "description: \"" << quoted << "\"\nduration_s: " << duration << "\n"
                      << "tanker:\n  start_position_m: [0.0, 0.0, -3048.0]\n"
                      << "  true_airspeed_mps: 110.0\n  alpha_deg: 3.0\n"
                      << "  segments:\n    - {kind: straight, duration_s: " << duration << "}\n";
  return path.string();
}

TEST(AarSimRun, HostileDescriptionsAndFoldersRunNoCommandInThePlot) {
  const auto dir = std::filesystem::path(AAR_BINARY_DIR) / "run_hostile";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto marker = dir / "MARKER";
  int k = 0;
  for (const std::string& text : test::HostileTexts(marker)) {
    const std::string scenario =
        WriteDescribedScenario(dir / ("s" + std::to_string(k) + ".yaml"), text);
    const std::string out = (dir / ("out" + std::to_string(k++) + text)).string();
    const auto r = test::RunArgv(
        {kSim, "run", "--config", kDefault, "--scenario", scenario, "--out", out, "--plot"});
    EXPECT_EQ(r.exit_code, 0) << text << ": " << r.err;
    EXPECT_TRUE(std::filesystem::exists(out + "/fig12.png")) << text;
    EXPECT_FALSE(std::filesystem::exists(marker)) << "ran a command from: " << text;
  }
  for (const std::string& text : test::ControlTexts(marker)) {
    const std::string scenario = WriteDescribedScenario(dir / "control.yaml", text);
    auto r = test::RunArgv({kSim, "run", "--config", kDefault, "--scenario", scenario, "--out",
                            (dir / "control").string(), "--plot"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
    EXPECT_NE(r.err.find("description"), std::string::npos) << r.err;
    r = test::RunArgv({kSim, "run", "--config", kDefault, "--scenario",
                       WriteDescribedScenario(dir / "plain.yaml", "plain"), "--out",
                       (dir / ("out" + text)).string(), "--plot"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
    EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(marker)) << "ran a command from: " << text;
  }
}

TEST(AarSimRun, RejectedStepsFailWithALineAndASummaryThatSaysSo) {
  const auto dir = std::filesystem::path(AAR_BINARY_DIR) / "run_rejected";
  std::filesystem::create_directories(dir);
  const std::string scenario = WriteDescribedScenario(dir / "s.yaml", "short");
  // ARKODE builds this near-massless hose and rejects its steps; the stages and held methods
  // refuse it when the model is built (their precomputed stage operators are singular)
  const auto r = test::RunArgv(
      {kSim, "run", "--config", kDefault, "--scenario", scenario, "--out", (dir / "out").string(),
       "--set", "hose.linear_density_kg_per_m=1e-9", "--set", "hose.integrator.method=arkode"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("the simulator rejected"), std::string::npos) << r.err;
  const auto j = Summary((dir / "out").string());
  EXPECT_FALSE(j["complete"].get<bool>());
  constexpr double kScenario_s = 0.2;  // the scenario's duration
  EXPECT_LT(j["simulated_s"].get<double>(), kScenario_s);
  EXPECT_TRUE(j.contains("first_rejected_status"));
}

TEST(AarSimRun, TheProgressLineShowsTheRealTimeFactor) {
  const auto dir = std::filesystem::path(AAR_BINARY_DIR) / "run_progress";
  std::filesystem::create_directories(dir);
  const auto r = test::RunArgv({kSim, "run", "--config", kDefault, "--scenario",
                                WriteDescribedScenario(dir / "s.yaml", "short", "2.0"), "--out",
                                (dir / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto at = r.err.find("100%");
  ASSERT_NE(at, std::string::npos) << r.err;
  const auto x = r.err.find("x real time", at);
  ASSERT_NE(x, std::string::npos) << r.err;
  const auto number = r.err.find_last_of(' ', x - 1);
  const double factor = std::strtod(r.err.c_str() + number, nullptr);
  EXPECT_GT(factor, 1.0) << r.err.substr(at, x - at);  // the modal model runs far faster
}

/// What one docking scenario must show in `aar_sim run` (summary.json's event counts).
struct DockingScenarioCase {
  const char* scenario;   ///< file in config/scenarios/
  const char* model;      ///< --model
  bool events_checked;    ///< the counts below are checked
  int contacts_at_least;  ///< contact events [-]
  int captures;           ///< capture events [-]
  int disconnects;        ///< disconnect events [-]
  int breakaways;         ///< breakaway events [-]
  int missed_approaches;  ///< missed approaches [-]
  int whip_warnings;      ///< hose whip warnings [-]
};

/// GoogleTest's name of a case's parameter (not its bytes: CTest's test names stay the same
/// from build to build).
void PrintTo(const DockingScenarioCase& c, std::ostream* os) {
  *os << c.scenario << " --model " << c.model;
}

class AarSimDockingScenario : public ::testing::TestWithParam<DockingScenarioCase> {};

TEST_P(AarSimDockingScenario, RunsAndShowsItsEvents) {
  const DockingScenarioCase& c = GetParam();
  const std::string dir = std::string(AAR_BINARY_DIR) + "/run_" + c.scenario + "_" + c.model;
  // the reference at the comparison runs' 20 segments (tests/core/sim/reference_simulator_test)
  const auto r = test::RunCommand(kSim + " run --config " + kDefault + " --scenario " + kScenarios +
                                  c.scenario + ".yaml --model " + c.model +
                                  " --set reference.segments=20 --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = Summary(dir);
  EXPECT_EQ(j["rejected_steps"], 0);
  EXPECT_TRUE(std::ifstream(dir + "/events.csv").good());
  if (!c.events_checked) return;
  const auto& e = j["events"];
  EXPECT_GE(e["contact"].get<int>(), c.contacts_at_least);
  EXPECT_EQ(e["capture"].get<int>(), c.captures);
  EXPECT_EQ(e["disconnect"].get<int>(), c.disconnects);
  EXPECT_EQ(e["breakaway"].get<int>(), c.breakaways);
  EXPECT_EQ(j["missed_approaches"].get<int>(), c.missed_approaches);
  EXPECT_EQ(e["hose_whip_warning"].get<int>(), c.whip_warnings);
  // the peak root tension since a capture is reported, and only after one
  EXPECT_EQ(j["coupled_peak_tension_N"].get<double>() > 0.0, c.captures > 0);
}

// the reference counts contacts but reports no contact episodes and no missed approaches
// (docs/docking.md), so its rim_hit and miss events are not checked
INSTANTIATE_TEST_SUITE_P(
    Scenarios, AarSimDockingScenario,
    ::testing::Values(DockingScenarioCase{"dock", "modal", true, 0, 1, 1, 0, 0, 0},
                      DockingScenarioCase{"dock", "reference", true, 0, 1, 1, 0, 0, 0},
                      DockingScenarioCase{"rim_hit", "modal", true, 1, 0, 0, 0, 1, 0},
                      DockingScenarioCase{"rim_hit", "reference", false, 0, 0, 0, 0, 0, 0},
                      DockingScenarioCase{"miss", "modal", true, 0, 0, 0, 0, 1, 0},
                      DockingScenarioCase{"miss", "reference", false, 0, 0, 0, 0, 0, 0},
                      DockingScenarioCase{"fast_closure", "modal", true, 1, 1, 1, 0, 0, 1},
                      DockingScenarioCase{"fast_closure", "reference", true, 0, 1, 1, 0, 0, 1},
                      DockingScenarioCase{"breakaway", "modal", true, 1, 1, 0, 1, 0, 0},
                      DockingScenarioCase{"breakaway", "reference", true, 0, 1, 0, 1, 0, 0}),
    [](const ::testing::TestParamInfo<DockingScenarioCase>& p) {
      return std::string(p.param.scenario) + "_" + p.param.model;
    });

}  // namespace
}  // namespace aar
