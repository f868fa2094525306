#pragma once
/// \file
/// Batch files (format in docs/batch_format.md): a list of scenarios x a grid of configuration
/// values x turbulence seeds, read and validated into the list of runs `aar_sim batch` makes.
/// Run k is one `aar_sim run` with the scenario and the --set list of BatchRun; the order is
/// scenario-major, then the grid (its last axis fastest), then the seeds, so a run's index does
/// not depend on how the batch is split into shards. Not real-time safe (throws InputError
/// naming the file, line and key).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace aar {

/// Most runs one batch file may describe [-].
inline constexpr std::size_t kMaxBatchRuns = 1000000;

/// One axis of the grid: a dotted configuration key and the values it takes.
struct BatchGridAxis {
  std::string key;                  ///< dotted configuration key, as for --set
  std::vector<std::string> values;  ///< its values, as for --set
  std::string where;                ///< "file:line" of the values, for messages
};

/// A batch file, validated.
struct BatchFile {
  std::string source;                  ///< the file, as given
  std::vector<std::string> scenarios;  ///< scenario files (relative ones resolved against source)
  std::vector<std::string> scenarios_where;  ///< "file:line" of each scenario entry
  std::vector<std::string> sets;             ///< --set entries of every run
  std::string sets_where;                    ///< "file:line" of sets
  std::vector<BatchGridAxis> grid;           ///< the axes; the runs take every combination
  std::vector<int> seeds;                    ///< turbulence seeds (empty: the configuration's)
  std::string seeds_where;                   ///< "file:line" of seeds
  std::string model = "modal";               ///< hose model: modal or reference
};

/// One run of a batch.
struct BatchRun {
  std::size_t index = 0;          ///< position in the whole batch, from 0 [-]
  std::size_t scenario = 0;       ///< index into BatchFile::scenarios [-]
  std::vector<std::size_t> axes;  ///< per grid axis, the index of its value [-]
  int seed_index = -1;            ///< index into BatchFile::seeds, -1 without seeds [-]
  std::vector<std::string> sets;  ///< the --set list of this run: sets, grid values, seed
};

/// Loads and validates a batch file (syntax, keys, counts; unknown keys are errors). Throws
/// InputError "file:line: key ...".
BatchFile LoadBatch(const std::string& path);

/// Validates `batch` from a YAML text (`origin` names it in messages). Throws InputError.
BatchFile LoadBatchFromString(const std::string& yaml_text, const std::string& origin);

/// Checks `batch` against the configuration it runs with (`config_path` with `command_sets`, the
/// command line's --set, applied before the batch's): every scenario loads, every sets entry and
/// every grid value is a valid key and value.
/// Throws InputError "batch file:line: ..." with the configuration's or scenario's own message.
void CheckBatch(const BatchFile& batch, const std::string& config_path,
                const std::vector<std::string>& command_sets);

/// Every run of `batch`, in the order of the file comment. Not real-time safe.
std::vector<BatchRun> ExpandBatch(const BatchFile& batch);

/// A part of a batch: shard `index` (1-based) of `count`; run k belongs to shard
/// (k mod count) + 1, so the shards interleave and each gets every scenario's share.
struct BatchShard {
  std::size_t index = 1;  ///< 1..count [-]
  std::size_t count = 1;  ///< shards in all [-]
};

/// Parses "I/N" (1 <= I <= N). Throws InputError naming `what` and the text.
BatchShard ParseBatchShard(const std::string& what, const std::string& text);

/// True when run `index` of the batch belongs to `shard`.
[[nodiscard]] bool InBatchShard(const BatchShard& shard, std::size_t index) noexcept;

}  // namespace aar
