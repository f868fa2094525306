#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/app/cli.hpp"
#include "core/app/gnuplot.hpp"
#include "core/app/program.hpp"
#include "core/common/errors.hpp"
#include "core/config/batch_file.hpp"
#include "core/config/config.hpp"
#include "core/config/model_params.hpp"
#include "core/config/scenario_file.hpp"
#include "core/sim/linearisation_point.hpp"
#include "core/sim/modal_simulator.hpp"
#include "core/sim/scenario_run.hpp"
#include "tools/aar_sim/commands.hpp"
#include "tools/aar_sim/run_output.hpp"

namespace aar::sim {
namespace {

/// The command line of `aar_sim batch`.
struct BatchOptions {
  cli::ConfigOptions config;
  std::string batch;
  std::string out;
  unsigned jobs = 0;  // 0: std::thread::hardware_concurrency()
  std::string shard;
  bool plot = false;
};

/// One run of the batch as it will be done: its configuration resolved, its model chosen.
struct PlannedRun {
  BatchRun run;
  Config config;
  std::size_t model = 0;    // index of its shared model (modal runs)
  std::int64_t frames = 0;  // frames it steps [-]
  nlohmann::json summary;   // what RunAndWrite returned (or the failure)
  bool failed = false;      // it threw, or its model could not be built
  std::string error;        // why
};

/// A model shared by every run of one configuration (the turbulence seed left out).
struct SharedModel {
  std::size_t first_run = 0;                   // the run whose parameters build it
  std::shared_ptr<const ModalSimModel> model;  // null until built, or when it failed
  std::string error;                           // why it could not be built
  std::size_t users = 0;                       // runs that step against it [-]
};

/// What identifies a run's model: the resolved configuration with the seed left out (the seed
/// only draws the turbulence of the initial state, ModalSimModel::MakeState(seed)).
std::string ModelKey(Config config) {
  config.flow.turbulence.seed = 0;
  return ConfigToYaml(config);
}

/// The file stem of the summary: "summary", or "summary_shard_I_of_N" for a shard.
std::string SummaryStem(const BatchOptions& options, const BatchShard& shard) {
  if (options.shard.empty()) return "summary";
  return "summary_shard_" + std::to_string(shard.index) + "_of_" + std::to_string(shard.count);
}

/// The folder of run `index` under `out`: runs/000042.
std::string RunFolder(const std::string& out, std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof(name), "runs/%06zu", index);
  return out + "/" + name;
}

/// `text` as a CSV field: quoted, inner quotes doubled.
std::string CsvField(const std::string& text) {
  std::string q = "\"";
  for (const char c : text) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

/// A number of the summary, or an empty field when the run has none.
std::string CsvNumber(const nlohmann::json& summary, const char* key) {
  if (!summary.contains(key) || !summary[key].is_number()) return "";
  char text[40];
  std::snprintf(text, sizeof(text), "%.10g", summary[key].get<double>());
  return text;
}

/// Progress over the whole batch on stderr: a bar redrawn in place on a terminal, otherwise a
/// plain line every kPlainInterval.
class BatchProgress {
 public:
  BatchProgress(std::int64_t total_frames, std::size_t total_runs)
      : total_frames_(total_frames),
        total_runs_(total_runs),
        tty_(isatty(STDERR_FILENO) != 0),
        start_(std::chrono::steady_clock::now()) {}

  /// Draws the state of `frames` and `runs` done; `last` ends the line.
  void Show(std::int64_t frames, std::size_t runs, bool last) {
    const double fraction =
        total_frames_ > 0 ? static_cast<double>(frames) / static_cast<double>(total_frames_) : 1.0;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta = fraction > 0.0 ? wall * (1.0 - fraction) / fraction : 0.0;
    constexpr int kWidth = 40;
    const int filled = static_cast<int>(kWidth * fraction);
    std::fprintf(stderr, "%s[%.*s%*s] %3d%%  %zu/%zu runs  %6.1f s elapsed, %6.1f s to go%s",
                 tty_ ? "\r" : "", filled, "########################################",
                 kWidth - filled, "", static_cast<int>(100.0 * fraction), runs, total_runs_, wall,
                 eta, tty_ && !last ? "" : "\n");
    std::fflush(stderr);
  }
  /// How long to wait between two lines.
  [[nodiscard]] std::chrono::milliseconds interval() const {
    return tty_ ? std::chrono::milliseconds(200) : kPlainInterval;
  }

 private:
  static constexpr std::chrono::milliseconds kPlainInterval{10000};
  std::int64_t total_frames_;
  std::size_t total_runs_;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
};

/// Runs `work(i)` for i in [0, count) on `jobs` threads (each takes the next i); `work` must not
/// throw.
template <class F>
void ParallelFor(std::size_t count, unsigned jobs, F&& work) {
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next.fetch_add(1); i < count; i = next.fetch_add(1)) work(i);
  };
  std::vector<std::thread> threads;
  const std::size_t n = std::min<std::size_t>(jobs, std::max<std::size_t>(count, 1));
  for (std::size_t t = 1; t < n; ++t) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
}

/// The spread of the batch: per run its basket lateral range (as an error bar) and its peak root
/// tension, from the summary CSV (columns 1, 5, 6 and 8 are index, lateral min, lateral max and
/// peak tension). The paths reach gnuplot as ARG1..ARG2.
void WriteSpreadPlot(const std::string& png, const std::string& csv) {
  static const char* const kScript =
      "set terminal pngcairo size 1000,800 font 'sans,10'\nset output ARG1\n"
      "set datafile separator ','\nset grid\nset key off\n"
      "stats ARG2 every ::1 using 1 nooutput\n"
      "if (STATS_records <= 30) { set xtics 1 }\n"
      "set offsets 0.5, 0.5, graph 0.05, graph 0.05\n"
      "set multiplot layout 2,1 title 'batch spread'\n"
      "set title 'basket lateral displacement range per run'\n"
      "set xlabel 'run'\nset ylabel 'lateral [m]'\n"
      "plot ARG2 every ::1 using 1:(($5 + $6) / 2):5:6 with yerrorbars lw 1.5 lc rgb '#1f4e9c'\n"
      "set title 'peak root tension per run'\nset ylabel 'tension [N]'\n"
      "plot ARG2 every ::1 using 1:8 with points pt 7 ps 0.8 lc rgb '#c0392b'\n"
      "unset multiplot\nset output\n";
  cli::RunGnuplot(kScript, {{"--out", png}, {"--out", csv}});
}

/// Writes the summary table (CSV and JSON) of `runs`.
void WriteSummary(const std::string& stem, const BatchFile& batch,
                  const std::vector<PlannedRun>& runs, const std::vector<SharedModel>& models,
                  const BatchOptions& options, const BatchShard& shard, unsigned jobs,
                  double wall_s) {
  std::ofstream csv(stem + ".csv");
  if (!csv) throw InputError(stem + ".csv: cannot write the summary");
  csv << "run,status,frames,rejected_steps,basket_lateral_min_m,basket_lateral_max_m,"
         "basket_lateral_peak_to_peak_m,tension_root_max_N,relinearisations,step_cpu_s,"
         "us_per_step,final_state_hash,scenario,seed";
  for (const BatchGridAxis& axis : batch.grid) csv << ',' << CsvField(axis.key);
  csv << ",folder\n";
  nlohmann::json table = nlohmann::json::array();
  const nlohmann::json no_summary = nlohmann::json::object();  // a run that failed before stepping
  for (const PlannedRun& p : runs) {
    const nlohmann::json& s = p.summary.is_object() ? p.summary : no_summary;
    const std::string status = p.failed ? "failed" : s.value("complete", false) ? "ok" : "rejected";
    const std::string seed =
        p.run.seed_index >= 0
            ? std::to_string(batch.seeds[static_cast<std::size_t>(p.run.seed_index)])
            : "";
    csv << p.run.index << ',' << status << ',' << CsvNumber(s, "frames") << ','
        << CsvNumber(s, "rejected_steps") << ',' << CsvNumber(s, "basket_lateral_min_m") << ','
        << CsvNumber(s, "basket_lateral_max_m") << ','
        << CsvNumber(s, "basket_lateral_peak_to_peak_m") << ','
        << CsvNumber(s, "tension_root_max_N") << ',' << CsvNumber(s, "relinearisations") << ','
        << CsvNumber(s, "step_cpu_s") << ',' << CsvNumber(s, "us_per_step") << ','
        << s.value("final_state_hash", "") << ',' << CsvField(batch.scenarios[p.run.scenario])
        << ',' << seed;
    nlohmann::json row;
    row["run"] = p.run.index;
    row["status"] = status;
    row["scenario"] = batch.scenarios[p.run.scenario];
    row["sets"] = options.config.sets;
    for (const std::string& set : p.run.sets) row["sets"].push_back(set);
    nlohmann::json grid = nlohmann::json::object();
    for (std::size_t a = 0; a < batch.grid.size(); ++a) {
      const std::string& value = batch.grid[a].values[p.run.axes[a]];
      csv << ',' << CsvField(value);
      grid[batch.grid[a].key] = value;
    }
    row["grid"] = grid;
    if (p.run.seed_index >= 0) row["seed"] = std::stoll(seed);
    const std::string folder = RunFolder(options.out, p.run.index);
    csv << ',' << CsvField(folder) << '\n';
    row["folder"] = folder;
    if (p.failed) {
      row["error"] = p.error;
    } else {
      row["result"] = s;
    }
    table.push_back(row);
  }
  nlohmann::json j;
  j["batch"] = batch.source;
  j["config"] = options.config.path;
  j["model"] = batch.model;
  j["shard"] = std::to_string(shard.index) + "/" + std::to_string(shard.count);
  std::size_t built = 0;
  for (const SharedModel& m : models) built += m.model ? 1U : 0U;
  j["shared_models"] = models.size();
  j["shared_models_built"] = built;
  j["jobs"] = jobs;
  j["wall_s"] = wall_s;
  j["runs"] = table;
  std::ofstream(stem + ".json") << j.dump(2) << "\n";
}

int RunBatch(const BatchOptions& options) {
  // load and check everything before the first run
  const BatchFile batch = LoadBatch(options.batch);
  CheckBatch(batch, options.config.path, options.config.sets);
  const BatchShard shard =
      options.shard.empty() ? BatchShard{} : ParseBatchShard("--shard", options.shard);
  if (options.plot) cli::RefuseControlCharacters("--out", options.out);
  std::vector<Scenario> scenarios;
  for (const std::string& path : batch.scenarios) {
    scenarios.push_back(LoadScenario(path));
    if (options.plot) {
      cli::RefuseControlCharacters(path + ": description", scenarios.back().description);
    }
  }
  const bool reference = batch.model == "reference";

  const unsigned jobs =
      options.jobs > 0 ? options.jobs : std::max(1U, std::thread::hardware_concurrency());
  std::vector<PlannedRun> runs;
  for (BatchRun& run : ExpandBatch(batch)) {
    if (!InBatchShard(shard, run.index)) continue;
    PlannedRun p;
    p.run = std::move(run);
    runs.push_back(std::move(p));
  }
  // every run's configuration (a YAML parse each), loaded on the worker threads: serial, they
  // took a share of the batch that grew with its runs
  std::vector<std::exception_ptr> load_errors(runs.size());
  ParallelFor(runs.size(), jobs, [&](std::size_t i) {
    PlannedRun& p = runs[i];
    try {
      std::vector<std::string> sets = options.config.sets;
      sets.insert(sets.end(), p.run.sets.begin(), p.run.sets.end());
      p.config = LoadConfigForScenario(options.config.path, scenarios[p.run.scenario], sets);
    } catch (...) {
      load_errors[i] = std::current_exception();
    }
  });
  std::vector<SharedModel> models;
  std::map<std::string, std::size_t> model_of_key;
  std::int64_t total_frames = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    // the errors in run order, as when the runs are loaded one by one
    if (load_errors[i]) std::rethrow_exception(load_errors[i]);
    PlannedRun& p = runs[i];
    if (p.run.seed_index >= 0 && !p.config.flow.turbulence.enabled) {
      throw InputError(batch.seeds_where + ": seeds: run " + std::to_string(p.run.index) + " (" +
                       batch.scenarios[p.run.scenario] +
                       ") has flow.turbulence.enabled = false, so its seeds would be identical "
                       "runs: enable turbulence under sets or in the scenario");
    }
    p.frames = ScenarioFrames(scenarios[p.run.scenario], 1.0 / p.config.node.rate_hz);
    total_frames += p.frames;
    if (!reference) {
      const auto [it, added] = model_of_key.try_emplace(ModelKey(p.config), models.size());
      if (added) models.push_back(SharedModel{i, nullptr, "", 0});
      p.model = it->second;
      ++models[p.model].users;
    }
  }
  std::error_code ec;
  std::filesystem::create_directories(options.out + "/runs", ec);
  if (ec) throw InputError(options.out + ": cannot create the folder: " + ec.message());
  std::fprintf(stderr,
               "aar_sim batch: %s: %zu runs (shard %zu/%zu), %zu shared models, %u worker "
               "%s\n",
               batch.source.c_str(), runs.size(), shard.index, shard.count, models.size(), jobs,
               jobs == 1 ? "thread" : "threads");

  const auto started = std::chrono::steady_clock::now();
  // the shared models, built in parallel: one per configuration, read-only afterwards
  ParallelFor(models.size(), jobs, [&](std::size_t m) {
    try {
      const HoseSimParams params = HoseSimParamsFromConfig(runs[models[m].first_run].config);
      models[m].model =
          std::make_shared<const ModalSimModel>(params, ConfiguredLinearisationPoint(params));
    } catch (const std::exception& e) {
      models[m].error = e.what();
    }
  });

  // the runs, each with its own state and workspace against its shared model
  std::atomic<std::int64_t> frames_done{0};
  std::atomic<std::size_t> runs_done{0};
  std::mutex mutex;
  std::condition_variable finished;
  bool all_done = false;
  std::thread reporter([&] {
    BatchProgress progress(total_frames, runs.size());
    std::unique_lock lock(mutex);
    while (!finished.wait_for(lock, progress.interval(), [&] { return all_done; })) {
      progress.Show(frames_done.load(), runs_done.load(), false);
    }
    progress.Show(frames_done.load(), runs_done.load(), true);
  });
  ParallelFor(runs.size(), jobs, [&](std::size_t i) {
    PlannedRun& p = runs[i];
    std::int64_t reported = 0;  // frames of this run already counted in frames_done
    try {
      const HoseSimParams params = HoseSimParamsFromConfig(p.config);
      std::unique_ptr<HoseSimulator> sim;
      if (reference) {
        sim = MakeHoseSimulator(params, HoseModelKind::kReference);
      } else if (models[p.model].model) {
        sim = MakeModalSimulator(params, models[p.model].model,
                                 static_cast<std::uint64_t>(p.config.flow.turbulence.seed));
      } else {
        throw std::runtime_error("the model cannot be built: " + models[p.model].error);
      }
      RunWriteOptions write;
      write.out = RunFolder(options.out, p.run.index);
      write.plot = options.plot;
      write.sets = options.config.sets;
      write.sets.insert(write.sets.end(), p.run.sets.begin(), p.run.sets.end());
      write.on_frame = [&](std::int64_t done, double) {
        frames_done.fetch_add(done - reported, std::memory_order_relaxed);
        reported = done;
      };
      p.summary = RunAndWrite(*sim, scenarios[p.run.scenario], p.config, write);
    } catch (const std::exception& e) {
      p.failed = true;
      p.error = e.what();
    }
    frames_done.fetch_add(p.frames - reported, std::memory_order_relaxed);
    runs_done.fetch_add(1);
  });
  {
    const std::lock_guard lock(mutex);
    all_done = true;
  }
  finished.notify_one();
  reporter.join();
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  // the summary table and the plot of the spread
  const std::string stem = options.out + "/" + SummaryStem(options, shard);
  WriteSummary(stem, batch, runs, models, options, shard, jobs, wall_s);
  if (options.plot) WriteSpreadPlot(stem + "_spread.png", stem + ".csv");
  std::size_t bad = 0;
  for (const PlannedRun& p : runs) {
    if (p.failed) {
      ++bad;
      std::fprintf(stderr, "aar_sim batch: run %zu (%s) failed: %s\n", p.run.index,
                   batch.scenarios[p.run.scenario].c_str(), p.error.c_str());
    } else if (!p.summary.value("complete", false)) {
      ++bad;
      std::fprintf(stderr,
                   "aar_sim batch: run %zu (%s): the simulator rejected a step at t = %.3f s\n",
                   p.run.index, batch.scenarios[p.run.scenario].c_str(),
                   p.summary.value("first_rejected_step_s", 0.0));
    }
  }
  std::fprintf(stderr,
               "aar_sim batch: %zu of %zu runs complete in %.2f s wall time on %u %s "
               "(%.0f frames/s); wrote %s.csv and %s.json\n",
               runs.size() - bad, runs.size(), wall_s, jobs, jobs == 1 ? "thread" : "threads",
               wall_s > 0.0 ? static_cast<double>(total_frames) / wall_s : 0.0, stem.c_str(),
               stem.c_str());
  return static_cast<int>(bad == 0 ? kExitOk : kExitFailure);
}

}  // namespace

Command AddBatchCommand(CLI::App& root) {
  auto options = std::make_shared<BatchOptions>();
  CLI::App* app = root.add_subcommand(
      "batch",
      "many runs in parallel: scenarios x --set grids x turbulence seeds from a batch file "
      "(docs/batch_format.md), one shared model per configuration, a summary table and its "
      "spread");
  cli::AddConfigOptions(*app, options->config);
  app->add_option("--batch", options->batch, "batch file (YAML, docs/batch_format.md)")
      ->required()
      ->type_name("FILE");
  app->add_option("--out", options->out,
                  "output folder (created): runs/NNNNNN/ as aar_sim run writes them, "
                  "summary.csv, summary.json")
      ->required()
      ->type_name("DIR");
  app->add_option("--jobs", options->jobs, "worker threads (default: the hardware's cores)")
      ->check(CLI::Range(1U, 1024U))
      ->type_name("N");
  app->add_option("--shard", options->shard,
                  "run only shard I of N (run k belongs to shard k mod N + 1), for array jobs")
      ->type_name("I/N");
  app->add_flag("--plot", options->plot,
                "also draw each run's fig12.png and the batch's summary_spread.png");
  return {app, [options] { return RunBatch(*options); }};
}

}  // namespace aar::sim
