#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/run_command.hpp"
#include "tests/support/test_config.hpp"

namespace aar {
namespace {

namespace fs = std::filesystem;

const std::string kSim = AAR_SIM_EXE;
const std::string kConfig = test::TestConfigPath();

/// The whole content of a file.
std::string Read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json Json(const fs::path& path) { return nlohmann::json::parse(Read(path)); }

/// A short straight flight in turbulence (`duration` s) and a short turn, which re-linearises.
struct Scenarios {
  std::string straight;
  std::string turn;
};

Scenarios WriteScenarios(const fs::path& dir) {
  fs::create_directories(dir);
  Scenarios s{(dir / "straight.yaml").string(), (dir / "turn.yaml").string()};
  const std::string tanker =
      "tanker:\n  start_position_m: [0.0, 0.0, -3048.0]\n  true_airspeed_mps: 110.0\n"
      "  alpha_deg: 3.0\n";
  std::ofstream(s.straight) << "description: straight in turbulence\nduration_s: 1.5\n"
                            << "config_overrides: [flow.turbulence.enabled=true]\n"
                            << tanker << "  segments:\n    - {kind: straight, duration_s: 1.5}\n";
  std::ofstream(s.turn) << "description: roll into a bank\nduration_s: 3.0\n"
                        << "config_overrides: [flow.turbulence.enabled=true]\n"
                        << tanker << "  segments:\n    - {kind: straight, duration_s: 0.2}\n"
                        << "    - {kind: turn, duration_s: 2.8, bank_deg: 20.0, "
                           "roll_rate_deg_per_s: 20.0}\n";
  return s;
}

/// The batch of the tests: 2 scenarios x 2 drogue masses x 2 seeds = 8 runs.
std::string WriteBatch(const fs::path& dir, const Scenarios& s) {
  const std::string path = (dir / "batch.yaml").string();
  std::ofstream(path) << "scenarios: [" << s.straight << ", " << s.turn << "]\n"
                      << "grid:\n  - key: drogue.mass_kg\n    values: [29.5, 33.0]\n"
                      << "seeds: [3, 11]\n";
  return path;
}

test::CommandResult Batch(const std::vector<std::string>& extra) {
  std::vector<std::string> argv = {kSim, "batch", "--config", kConfig};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return test::RunArgv(argv, 300);
}

TEST(AarSimBatch, EveryRunIsBitIdenticalToTheSameRunDoneAlone) {
  const fs::path dir = fs::path(AAR_BINARY_DIR) / "batch_identical";
  fs::remove_all(dir);
  const Scenarios s = WriteScenarios(dir);
  const std::string batch = WriteBatch(dir, s);
  const auto r = Batch({"--batch", batch, "--out", (dir / "out").string(), "--jobs", "2", "--set",
                        "hose.relinearisation.min_interval_s=0.5", "--plot"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("8/8 runs"), std::string::npos) << r.err;  // the progress reached the end
  // one shared model per drogue mass: the scenarios and the seeds share theirs
  EXPECT_NE(r.err.find("8 runs (shard 1/1), 2 shared models"), std::string::npos) << r.err;
  const nlohmann::json summary = Json(dir / "out/summary.json");
  ASSERT_EQ(summary["runs"].size(), 8u);
  EXPECT_TRUE(fs::exists(dir / "out/summary.csv"));
  EXPECT_TRUE(fs::exists(dir / "out/summary_spread.png"));
  std::int64_t relinearisations = 0;
  for (const nlohmann::json& row : summary["runs"]) {
    const std::size_t k = row["run"].get<std::size_t>();
    ASSERT_EQ(row["status"], "ok") << row.dump();
    std::vector<std::string> argv = {kSim,         "run",
                                     "--config",   kConfig,
                                     "--scenario", row["scenario"].get<std::string>(),
                                     "--out",      (dir / ("alone" + std::to_string(k))).string()};
    for (const auto& set : row["sets"]) {
      argv.push_back("--set");
      argv.push_back(set.get<std::string>());
    }
    const auto alone = test::RunArgv(argv, 120);
    ASSERT_EQ(alone.exit_code, 0) << alone.err;
    const fs::path a = dir / ("alone" + std::to_string(k));
    const fs::path b = row["folder"].get<std::string>();
    EXPECT_EQ(Read(a / "history.csv"), Read(b / "history.csv")) << k;
    EXPECT_EQ(Read(a / "coefficients.csv"), Read(b / "coefficients.csv")) << k;
    EXPECT_EQ(Json(a / "summary.json")["final_state_hash"],
              Json(b / "summary.json")["final_state_hash"])
        << k;
    EXPECT_TRUE(fs::exists(b / "fig12.png")) << k;
    relinearisations += row["result"]["relinearisations"].get<std::int64_t>();
  }
  EXPECT_GT(relinearisations, 0);  // the turns re-linearised: their later models are their own
  // the seeds differ: same scenario and mass, other seed, other end state
  EXPECT_NE(summary["runs"][0]["result"]["final_state_hash"],
            summary["runs"][1]["result"]["final_state_hash"]);
}

/// The rows of a summary CSV without the timing columns (step_cpu_s, us_per_step) and the
/// folder, keyed by run.
std::map<int, std::string> RowsWithoutTiming(const fs::path& csv) {
  std::map<int, std::string> rows;
  std::istringstream in(Read(csv));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream f(line);
    std::string field;
    while (std::getline(f, field, ',')) fields.push_back(field);
    std::string kept;
    for (std::size_t i = 0; i + 1 < fields.size(); ++i) {
      if (i == 9 || i == 10) continue;  // step_cpu_s, us_per_step
      kept += fields[i] + ",";
    }
    rows[std::stoi(fields[0])] = kept;
  }
  return rows;
}

TEST(AarSimBatch, TheShardsTogetherAreTheWholeBatch) {
  const fs::path dir = fs::path(AAR_BINARY_DIR) / "batch_shards";
  fs::remove_all(dir);
  const Scenarios s = WriteScenarios(dir);
  const std::string batch = WriteBatch(dir, s);
  ASSERT_EQ(Batch({"--batch", batch, "--out", (dir / "whole").string(), "--jobs", "1"}).exit_code,
            0);
  std::map<int, std::string> joined;
  for (const char* shard : {"1/3", "2/3", "3/3"}) {
    const auto r = Batch({"--batch", batch, "--out", (dir / "shards").string(), "--shard", shard});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  for (int i = 1; i <= 3; ++i) {
    const auto part =
        RowsWithoutTiming(dir / ("shards/summary_shard_" + std::to_string(i) + "_of_3.csv"));
    for (const auto& [k, row] : part) {
      EXPECT_EQ(k % 3 + 1, i);
      EXPECT_TRUE(joined.emplace(k, row).second) << "run " << k << " in two shards";
    }
  }
  EXPECT_EQ(joined, RowsWithoutTiming(dir / "whole/summary.csv"));
  for (int k = 0; k < 8; ++k) {
    char name[32];
    std::snprintf(name, sizeof(name), "runs/%06d/history.csv", k);
    EXPECT_EQ(Read(dir / "whole" / name), Read(dir / "shards" / name)) << k;
  }
}

TEST(AarSimBatch, BadBatchFilesExitTwoNamingFileLineAndKey) {
  const fs::path dir = fs::path(AAR_BINARY_DIR) / "batch_bad";
  fs::remove_all(dir);
  const Scenarios s = WriteScenarios(dir);
  struct Case {
    std::string body;
    std::vector<std::string> parts;
  };
  const std::vector<Case> cases = {
      {"scenarios: [" + s.straight + "]\nseeds: [1]\nsweep: 3\n", {":3", "sweep"}},
      {"scenarios: [" + s.straight + "]\ngrid:\n  - key: drogue.mass_kg\n    values: [30, -1]\n",
       {":4", "grid[0].values[1]", "drogue.mass_kg = -1"}},
      {"scenarios: [" + s.straight + "]\ngrid:\n  - key: drogue.colour\n    values: [red]\n",
       {":4", "grid[0].values[0]", "drogue.colour"}},
      {"scenarios: [" + s.straight + ", /nonexistent.yaml]\n", {":1", "scenarios[1]"}},
      {"scenarios: [" + s.straight + "]\nsets: [flow.turbulence.enabled=false]\nseeds: [1, 2]\n",
       {":3", "seeds", "flow.turbulence.enabled = false"}},
  };
  int k = 0;
  for (const Case& c : cases) {
    const std::string path = (dir / ("bad" + std::to_string(k++) + ".yaml")).string();
    std::ofstream(path) << c.body;
    const auto r = Batch({"--batch", path, "--out", (dir / "out").string()});
    EXPECT_EQ(r.exit_code, 2) << c.body << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
    for (const std::string& part : c.parts) {
      EXPECT_NE(r.err.find(part), std::string::npos) << part << " not in " << r.err;
    }
  }
  const auto shard =
      Batch({"--batch", WriteBatch(dir, s), "--out", (dir / "out").string(), "--shard", "4/3"});
  EXPECT_EQ(shard.exit_code, 2) << shard.err;
  EXPECT_NE(shard.err.find("--shard = '4/3'"), std::string::npos) << shard.err;
}

TEST(AarSimBatch, ARunThatCannotCompleteFailsTheBatchWithExitOne) {
  const fs::path dir = fs::path(AAR_BINARY_DIR) / "batch_rejected";
  fs::remove_all(dir);
  const Scenarios s = WriteScenarios(dir);
  const std::string path = (dir / "b.yaml").string();
  std::ofstream(path) << "scenarios: [" << s.straight << "]\n"
                      << "grid:\n  - key: hose.linear_density_kg_per_m\n    values: [1e-9, 4.1]\n";
  const auto r = Batch({"--batch", path, "--out", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const nlohmann::json summary = Json(dir / "out/summary.json");
  ASSERT_EQ(summary["runs"].size(), 2u);
  EXPECT_NE(summary["runs"][0]["status"], "ok");
  EXPECT_EQ(summary["runs"][1]["status"], "ok");  // the other run still ran
}

}  // namespace
}  // namespace aar
