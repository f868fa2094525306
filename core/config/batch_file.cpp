#include "core/config/batch_file.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>

#include "core/common/errors.hpp"
#include "core/config/config.hpp"
#include "core/config/scenario_file.hpp"
#include "core/config/yaml_reader.hpp"

namespace aar {
namespace {

using schema::Origin;
using schema::Reader;

/// Most scenarios, grid axes, values per axis and seeds a batch file may list [-].
constexpr std::size_t kMaxBatchScenarios = 1000;
constexpr std::size_t kMaxBatchAxes = 16;
constexpr std::size_t kMaxBatchSeeds = 100000;

/// The line of a dotted key read earlier, "file:line".
std::string Where(const Origin& origin, const std::string& dotted) {
  return schema::WhereKey(origin, dotted);
}

BatchFile Parse(const YAML::Node& root_in, Origin origin) {
  YAML::Node root = root_in;
  if (root.IsNull() || !root.IsDefined()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) {
    schema::Raise(origin, origin.file + ": expected a mapping of keys at top level");
  }
  BatchFile b;
  b.source = origin.file;
  Reader top(root, "", &origin);
  top.Require("scenarios", "a list of scenario files");
  top.Texts("scenarios", b.scenarios);
  if (b.scenarios.empty() || b.scenarios.size() > kMaxBatchScenarios) {
    top.Fail(top.WhereIs("scenarios"),
             "scenarios: expected 1 to " + std::to_string(kMaxBatchScenarios) +
                 " scenario files, got " + std::to_string(b.scenarios.size()));
  }
  const std::filesystem::path folder = std::filesystem::path(origin.file).parent_path();
  for (std::size_t i = 0; i < b.scenarios.size(); ++i) {
    std::string& s = b.scenarios[i];
    if (s.empty())
      top.Fail(top.WhereIs("scenarios"), "scenarios[" + std::to_string(i) + "]: empty");
    if (std::filesystem::path(s).is_relative() && !origin.file.empty()) {
      s = (folder / s).lexically_normal().string();
    }
    b.scenarios_where.push_back(top.WhereIs("scenarios"));
  }
  top.Texts("sets", b.sets);
  b.sets_where = top.WhereIs("sets");
  for (std::size_t i = 0; i < b.sets.size(); ++i) {
    if (b.sets[i].find('=') == std::string::npos) {
      top.Fail(b.sets_where, "sets[" + std::to_string(i) + "] = '" + b.sets[i] +
                                 "': expected KEY=VALUE (a dotted configuration key)");
    }
  }
  top.List("grid", b.grid, kMaxBatchAxes, [&](Reader& a, BatchGridAxis& axis) {
    a.Require("key", "a dotted configuration key");
    a.Text("key", axis.key);
    a.Require("values", "a list of values");
    a.Texts("values", axis.values);
    axis.where = a.WhereIs("values");
    if (axis.key.empty() || axis.key.find('=') != std::string::npos) {
      a.Fail(a.WhereIs("key"), a.Key("key") + " = '" + axis.key +
                                   "': expected a dotted configuration key without '='");
    }
    if (axis.values.empty()) a.Fail(axis.where, a.Key("values") + ": expected at least one value");
  });
  for (std::size_t i = 0; i < b.grid.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (b.grid[i].key == b.grid[j].key) {
        schema::Raise(origin, Where(origin, "grid[" + std::to_string(i) + "].key") + ": grid[" +
                                  std::to_string(i) + "].key = " + b.grid[i].key +
                                  ": the same key as grid[" + std::to_string(j) + "]");
      }
    }
  }
  top.Integers("seeds", b.seeds, 0, std::numeric_limits<int>::max(), kMaxBatchSeeds);
  b.seeds_where = top.WhereIs("seeds");
  if (top.Has("seeds") && b.seeds.empty()) {
    top.Fail(b.seeds_where, "seeds: expected at least one seed (leave the key out for none)");
  }
  if (!b.seeds.empty()) {
    for (const BatchGridAxis& axis : b.grid) {
      if (axis.key == "flow.turbulence.seed") {
        top.Fail(axis.where, "grid key flow.turbulence.seed: give the seeds under seeds only");
      }
    }
  }
  top.Enum("model", b.model,
           {{"modal", std::string("modal")}, {"reference", std::string("reference")}});
  top.Finish();
  std::size_t runs = b.scenarios.size() * std::max<std::size_t>(1, b.seeds.size());
  for (const BatchGridAxis& axis : b.grid) {
    if (runs > kMaxBatchRuns / axis.values.size()) {
      runs = kMaxBatchRuns + 1;
      break;
    }
    runs *= axis.values.size();
  }
  if (runs > kMaxBatchRuns) {
    schema::Raise(origin, origin.file + ": the batch describes more than " +
                              std::to_string(kMaxBatchRuns) + " runs: split it into files");
  }
  return b;
}

}  // namespace

BatchFile LoadBatchFromString(const std::string& yaml_text, const std::string& origin_name) {
  Origin origin;
  origin.file = origin_name;
  origin.error = schema::ErrorKind::kInput;
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(origin_name + ":" + std::to_string(e.mark.line + 1) +
                     ": YAML syntax error: " + e.msg);
  }
  return Parse(root, origin);
}

BatchFile LoadBatch(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open batch file");
  std::stringstream text;
  text << in.rdbuf();
  return LoadBatchFromString(text.str(), path);
}

void CheckBatch(const BatchFile& batch, const std::string& config_path,
                const std::vector<std::string>& command_sets) {
  std::vector<std::string> sets = command_sets;
  sets.insert(sets.end(), batch.sets.begin(), batch.sets.end());
  try {
    LoadConfig(config_path, sets);
  } catch (const ConfigError& e) {
    throw InputError(batch.sets_where + ": sets: " + e.what());
  }
  for (std::size_t i = 0; i < batch.scenarios.size(); ++i) {
    try {
      LoadConfigForScenario(config_path, LoadScenario(batch.scenarios[i]), sets);
    } catch (const std::runtime_error& e) {
      throw InputError(batch.scenarios_where[i] + ": scenarios[" + std::to_string(i) +
                       "]: " + e.what());
    }
  }
  for (std::size_t i = 0; i < batch.grid.size(); ++i) {
    const BatchGridAxis& axis = batch.grid[i];
    for (std::size_t j = 0; j < axis.values.size(); ++j) {
      std::vector<std::string> one = sets;
      one.push_back(axis.key + "=" + axis.values[j]);
      try {
        LoadConfig(config_path, one);
      } catch (const ConfigError& e) {
        throw InputError(axis.where + ": grid[" + std::to_string(i) + "].values[" +
                         std::to_string(j) + "] (" + axis.key + " = " + axis.values[j] +
                         "): " + e.what());
      }
    }
  }
}

std::vector<BatchRun> ExpandBatch(const BatchFile& batch) {
  std::vector<BatchRun> runs;
  std::size_t combinations = 1;
  for (const BatchGridAxis& axis : batch.grid) combinations *= axis.values.size();
  const std::size_t seeds = std::max<std::size_t>(1, batch.seeds.size());
  for (std::size_t s = 0; s < batch.scenarios.size(); ++s) {
    for (std::size_t c = 0; c < combinations; ++c) {
      // combination c in mixed radix, the last axis fastest
      std::vector<std::size_t> axes(batch.grid.size());
      std::size_t rest = c;
      for (std::size_t a = batch.grid.size(); a-- > 0;) {
        axes[a] = rest % batch.grid[a].values.size();
        rest /= batch.grid[a].values.size();
      }
      for (std::size_t k = 0; k < seeds; ++k) {
        BatchRun run;
        run.index = runs.size();
        run.scenario = s;
        run.axes = axes;
        run.sets = batch.sets;
        for (std::size_t a = 0; a < batch.grid.size(); ++a) {
          run.sets.push_back(batch.grid[a].key + "=" + batch.grid[a].values[axes[a]]);
        }
        if (!batch.seeds.empty()) {
          run.seed_index = static_cast<int>(k);
          run.sets.push_back("flow.turbulence.seed=" + std::to_string(batch.seeds[k]));
        }
        runs.push_back(std::move(run));
      }
    }
  }
  return runs;
}

BatchShard ParseBatchShard(const std::string& what, const std::string& text) {
  const auto slash = text.find('/');
  BatchShard shard;
  const auto number = [&](std::string_view part, std::size_t& value) {
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    return ec == std::errc() && end == part.data() + part.size() && !part.empty();
  };
  const std::string_view all(text);
  if (slash == std::string::npos || !number(all.substr(0, slash), shard.index) ||
      !number(all.substr(slash + 1), shard.count) || shard.count == 0 || shard.index == 0 ||
      shard.index > shard.count) {
    throw InputError(what + " = '" + text + "': expected I/N with 1 <= I <= N (e.g. 2/8)");
  }
  return shard;
}

bool InBatchShard(const BatchShard& shard, std::size_t index) noexcept {
  return index % shard.count + 1 == shard.index;
}

}  // namespace aar
