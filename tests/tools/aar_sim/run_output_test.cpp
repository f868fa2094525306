#include "tools/aar_sim/run_output.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/common/errors.hpp"
#include "core/config/model_params.hpp"
#include "core/config/scenario_file.hpp"
#include "core/sim/linearisation_point.hpp"
#include "core/sim/modal_simulator.hpp"
#include "tests/support/test_config.hpp"

namespace aar::sim {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A 1 s straight flight in turbulence.
Scenario ShortTurbulentFlight() {
  return LoadScenarioFromString(
      "description: short\nduration_s: 1.0\nconfig_overrides: [flow.turbulence.enabled=true]\n"
      "tanker:\n  start_position_m: [0.0, 0.0, -3048.0]\n  true_airspeed_mps: 110.0\n"
      "  alpha_deg: 3.0\n  segments:\n    - {kind: straight, duration_s: 1.0}\n",
      "short.yaml");
}

TEST(RunAndWrite, WritesTheFilesOfARunAndItsSummary) {
  const Scenario scenario = ShortTurbulentFlight();
  const Config config = LoadConfigForScenario(test::TestConfigPath(), scenario, {});
  const auto sim = MakeHoseSimulator(HoseSimParamsFromConfig(config), HoseModelKind::kModal);
  RunWriteOptions options;
  options.out = (fs::path(AAR_BINARY_DIR) / "run_output_files").string();
  options.sets = {"drogue.mass_kg=29.5"};
  std::int64_t last = 0;
  options.on_frame = [&](std::int64_t done, double) { last = done; };
  const nlohmann::json j = RunAndWrite(*sim, scenario, config, options);
  constexpr std::int64_t kFrames = 100;  // 1 s at the fixture's 100 Hz
  EXPECT_EQ(j["frames"], kFrames);
  EXPECT_EQ(last, kFrames);
  EXPECT_TRUE(j["complete"].get<bool>());
  EXPECT_EQ(j["sets"][0], "drogue.mass_kg=29.5");
  EXPECT_EQ(j["final_state_hash"], FinalStateHash(*sim));
  EXPECT_LE(j["basket_lateral_min_m"].get<double>(), j["basket_lateral_max_m"].get<double>());
  EXPECT_EQ(nlohmann::json::parse(Read(fs::path(options.out) / "summary.json")), j);
  // the deployed length: the configured one on a free flight
  const double length_m = config.hose.length_m;
  EXPECT_EQ(j["hose_length_min_m"].get<double>(), length_m);
  EXPECT_EQ(j["hose_length_final_m"].get<double>(), length_m);
  // a header and one row per frame, each with a field per column; the length last
  std::istringstream history(Read(fs::path(options.out) / "history.csv"));
  std::string line;
  std::getline(history, line);
  const auto columns = std::count(line.begin(), line.end(), ',') + 1;
  EXPECT_EQ(line.substr(line.rfind(',') + 1), "hose_length_m");
  std::int64_t rows = 0;
  while (std::getline(history, line)) {
    ++rows;
    ASSERT_EQ(std::count(line.begin(), line.end(), ',') + 1, columns) << line;
    EXPECT_DOUBLE_EQ(std::stod(line.substr(line.rfind(',') + 1)), length_m) << line;
  }
  EXPECT_EQ(rows, kFrames);
}

TEST(RunAndWrite, ARunOnASharedModelWritesTheSameFilesAsARunOnItsOwn) {
  const Scenario scenario = ShortTurbulentFlight();
  const Config seed1 = LoadConfigForScenario(test::TestConfigPath(), scenario, {});
  const Config seed6 =
      LoadConfigForScenario(test::TestConfigPath(), scenario, {"flow.turbulence.seed=6"});
  const HoseSimParams p1 = HoseSimParamsFromConfig(seed1);
  const auto shared = std::make_shared<const ModalSimModel>(p1, ConfiguredLinearisationPoint(p1));
  const auto own = MakeHoseSimulator(HoseSimParamsFromConfig(seed6), HoseModelKind::kModal);
  const auto on_shared = MakeModalSimulator(HoseSimParamsFromConfig(seed6), shared, 6);
  RunWriteOptions a, b;
  a.out = (fs::path(AAR_BINARY_DIR) / "run_output_own").string();
  b.out = (fs::path(AAR_BINARY_DIR) / "run_output_shared").string();
  const nlohmann::json ja = RunAndWrite(*own, scenario, seed6, a);
  const nlohmann::json jb = RunAndWrite(*on_shared, scenario, seed6, b);
  EXPECT_EQ(ja["final_state_hash"], jb["final_state_hash"]);
  EXPECT_EQ(Read(fs::path(a.out) / "history.csv"), Read(fs::path(b.out) / "history.csv"));
  EXPECT_EQ(Read(fs::path(a.out) / "coefficients.csv"), Read(fs::path(b.out) / "coefficients.csv"));
}

TEST(RunAndWrite, AFolderThatCannotBeMadeIsBadInput) {
  const Scenario scenario = ShortTurbulentFlight();
  const Config config = LoadConfigForScenario(test::TestConfigPath(), scenario, {});
  const auto sim = MakeHoseSimulator(HoseSimParamsFromConfig(config), HoseModelKind::kModal);
  RunWriteOptions options;
  options.out = "/proc/aar_cannot_be_made";
  EXPECT_THROW(RunAndWrite(*sim, scenario, config, options), InputError);
}

}  // namespace
}  // namespace aar::sim
