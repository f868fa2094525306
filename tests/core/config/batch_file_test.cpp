#include "core/config/batch_file.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/errors.hpp"
#include "tests/support/test_config.hpp"

namespace aar {
namespace {

/// Expects `text` (a batch file called b.yaml) to be rejected with every one of `parts` in the
/// message.
void ExpectRejected(const std::string& text, const std::vector<std::string>& parts) {
  try {
    LoadBatchFromString(text, "b.yaml");
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const InputError& e) {
    for (const std::string& part : parts) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
          << "'" << part << "' not in: " << e.what();
    }
  }
}

const std::string kTwoByThree =
    "scenarios: [a.yaml, /abs/b.yaml]\n"
    "sets: [flow.turbulence.enabled=true]\n"
    "grid:\n"
    "  - key: drogue.mass_kg\n"
    "    values: [25, 30, 35]\n"
    "  - key: flow.turbulence.severity\n"
    "    values: [light, moderate]\n"
    "seeds: [4, 9]\n";

TEST(BatchFile, ExpandsScenarioMajorThenTheGridLastAxisFastestThenSeeds) {
  const BatchFile b = LoadBatchFromString(kTwoByThree, "dir/b.yaml");
  ASSERT_EQ(b.scenarios.size(), 2u);
  EXPECT_EQ(b.scenarios[0], "dir/a.yaml");  // relative to the batch file
  EXPECT_EQ(b.scenarios[1], "/abs/b.yaml");
  const std::vector<BatchRun> runs = ExpandBatch(b);
  ASSERT_EQ(runs.size(), 2u * 3u * 2u * 2u);
  for (std::size_t k = 0; k < runs.size(); ++k) EXPECT_EQ(runs[k].index, k);
  const std::vector<std::string> second = {"flow.turbulence.enabled=true", "drogue.mass_kg=25",
                                           "flow.turbulence.severity=light",
                                           "flow.turbulence.seed=9"};
  EXPECT_EQ(runs[1].sets, second);
  EXPECT_EQ(runs[2].sets[2], "flow.turbulence.severity=moderate");
  EXPECT_EQ(runs[4].sets[1], "drogue.mass_kg=30");
  EXPECT_EQ(runs[12].scenario, 1u);
  // every run is a distinct combination
  std::set<std::pair<std::size_t, std::vector<std::string>>> distinct;
  for (const BatchRun& r : runs) distinct.emplace(r.scenario, r.sets);
  EXPECT_EQ(distinct.size(), runs.size());
}

TEST(BatchFile, WithoutGridOrSeedsEachScenarioIsOneRun) {
  const std::vector<BatchRun> runs = ExpandBatch(LoadBatchFromString("scenarios: [a, b]\n", "b"));
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_TRUE(runs[0].sets.empty());
  EXPECT_EQ(runs[1].seed_index, -1);
}

TEST(BatchFile, TheShardsPartitionTheRuns) {
  const std::vector<BatchRun> runs = ExpandBatch(LoadBatchFromString(kTwoByThree, "b.yaml"));
  for (std::size_t n : {1u, 3u, 5u, 24u, 30u}) {
    std::vector<int> owners(runs.size(), 0);
    for (std::size_t i = 1; i <= n; ++i) {
      const BatchShard shard =
          ParseBatchShard("--shard", std::to_string(i) + "/" + std::to_string(n));
      for (const BatchRun& r : runs) owners[r.index] += InBatchShard(shard, r.index) ? 1 : 0;
    }
    EXPECT_TRUE(std::all_of(owners.begin(), owners.end(), [](int c) { return c == 1; })) << n;
  }
}

TEST(BatchFileRejects, BadShards) {
  for (const char* text : {"0/4", "5/4", "1/0", "a/4", "1/", "/4", "2", "1/4x", "-1/4"}) {
    try {
      ParseBatchShard("--shard", text);
      ADD_FAILURE() << "accepted " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("--shard = '") + text), std::string::npos)
          << e.what();
    }
  }
}

TEST(BatchFileRejects, MissingScenarios) {
  ExpectRejected("seeds: [1]\n", {"b.yaml", "scenarios"});
  ExpectRejected("scenarios: []\n", {"b.yaml:1", "scenarios", "1 to 1000"});
}

TEST(BatchFileRejects, UnknownKeyWithItsLine) {
  ExpectRejected("scenarios: [a]\nseed: [1]\n", {"b.yaml:2", "seed"});
  ExpectRejected("scenarios: [a]\ngrid:\n  - key: a.b\n    value: [1]\n", {"b.yaml", "grid[0]"});
}

TEST(BatchFileRejects, GridAxisWithoutValuesOrKey) {
  ExpectRejected("scenarios: [a]\ngrid:\n  - key: drogue.mass_kg\n    values: []\n",
                 {"b.yaml:4", "grid[0].values", "at least one"});
  ExpectRejected("scenarios: [a]\ngrid:\n  - values: [1]\n", {"b.yaml", "grid[0].key"});
  ExpectRejected("scenarios: [a]\ngrid:\n  - key: a=b\n    values: [1]\n",
                 {"b.yaml:3", "grid[0].key", "without '='"});
}

TEST(BatchFileRejects, TheSameGridKeyTwice) {
  ExpectRejected(
      "scenarios: [a]\ngrid:\n  - {key: drogue.mass_kg, values: [1]}\n"
      "  - {key: drogue.mass_kg, values: [2]}\n",
      {"b.yaml:4", "grid[1].key", "grid[0]"});
}

TEST(BatchFileRejects, SeedsEmptyNegativeOrAlsoInTheGrid) {
  ExpectRejected("scenarios: [a]\nseeds: []\n", {"b.yaml:2", "seeds", "at least one"});
  ExpectRejected("scenarios: [a]\nseeds: [1, -2]\n", {"b.yaml:2", "seeds[1]"});
  ExpectRejected(
      "scenarios: [a]\nseeds: [1]\ngrid:\n  - {key: flow.turbulence.seed, values: [3]}\n",
      {"b.yaml:4", "flow.turbulence.seed", "seeds only"});
}

TEST(BatchFileRejects, SetsWithoutAnEqualsSign) {
  ExpectRejected("scenarios: [a]\nsets: [drogue.mass_kg]\n", {"b.yaml:2", "sets[0]", "KEY=VALUE"});
}

TEST(BatchFileRejects, UnknownModel) {
  ExpectRejected("scenarios: [a]\nmodel: lumped\n", {"b.yaml:2", "model", "modal|reference"});
}

TEST(BatchFileRejects, TooManyRuns) {
  std::string values = "[";
  for (int i = 0; i < 1001; ++i) values += (i ? "," : "") + std::to_string(i);
  values += "]";
  ExpectRejected("scenarios: [a]\ngrid:\n  - {key: x.a, values: " + values +
                     "}\n  - {key: x.b, values: " + values + "}\n",
                 {"b.yaml", "more than 1000000 runs"});
}

TEST(BatchFileRejects, SyntaxError) {
  ExpectRejected("scenarios: [a\n", {"b.yaml", "YAML syntax"});
}

/// A batch file in the build tree naming the shipped scenario `scenario`.
std::string WriteBatch(const std::string& name, const std::string& body) {
  const std::filesystem::path path = std::filesystem::path(AAR_BINARY_DIR) / name;
  std::ofstream(path) << "scenarios: [" << test::ScenarioPath("straight") << "]\n" << body;
  return path.string();
}

TEST(BatchFileChecks, AGridValueTheConfigurationRefusesNamesItsLine) {
  const BatchFile b = LoadBatch(
      WriteBatch("check_grid.yaml", "grid:\n  - key: drogue.mass_kg\n    values: [30, -3]\n"));
  try {
    CheckBatch(b, test::TestConfigPath(), {});
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("check_grid.yaml:4: grid[0].values[1] (drogue.mass_kg = -3)"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("kg"), std::string::npos) << m;
  }
}

TEST(BatchFileChecks, AnUnknownKeyInSetsOrAMissingScenarioNamesTheLine) {
  EXPECT_THROW(CheckBatch(LoadBatch(WriteBatch("check_sets.yaml", "sets: [hose.colour=red]\n")),
                          test::TestConfigPath(), {}),
               InputError);
  const BatchFile missing = LoadBatchFromString("scenarios: [/nonexistent.yaml]\n", "m.yaml");
  try {
    CheckBatch(missing, test::TestConfigPath(), {});
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("m.yaml:1: scenarios[0]: /nonexistent.yaml"),
              std::string::npos)
        << e.what();
  }
}

TEST(BatchFileChecks, TheShippedExampleIsValid) {
  const BatchFile b =
      LoadBatch(std::string(AAR_SOURCE_DIR) + "/config/batches/turbulence_seeds.yaml");
  EXPECT_NO_THROW(CheckBatch(b, test::ShippedConfigPath(), {}));
  EXPECT_EQ(ExpandBatch(b).size(), 16u);
}

}  // namespace
}  // namespace aar
