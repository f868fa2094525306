#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "core/app/cli.hpp"
#include "core/app/gnuplot.hpp"
#include "core/app/program.hpp"
#include "core/config/config.hpp"
#include "core/config/model_params.hpp"
#include "core/config/scenario_file.hpp"
#include "core/sim/scenario.hpp"
#include "core/sim/scenario_run.hpp"
#include "tools/aar_sim/commands.hpp"
#include "tools/aar_sim/run_output.hpp"

namespace aar::sim {
namespace {

/// One line of progress on stderr: a bar, simulated time and the real-time factor so far
/// (simulated time over the wall-clock time since the run started).
class Progress {
 public:
  explicit Progress(std::int64_t total)
      : total_(total), tty_(isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()) {}
  void Update(std::int64_t done, double sim_time) {
    const int percent = total_ > 0 ? static_cast<int>(100 * done / total_) : 100;
    if (percent == last_ && done != total_) return;
    last_ = percent;
    if (!tty_ && percent % 10 != 0) return;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    constexpr int kWidth = 40;
    const int filled = kWidth * percent / 100;
    std::fprintf(stderr, "%s[%.*s%*s] %3d%%  t = %7.2f s  %8.0fx real time%s", tty_ ? "\r" : "",
                 filled, "########################################", kWidth - filled, "", percent,
                 sim_time, wall > 0.0 ? sim_time / wall : 0.0, tty_ ? "" : "\n");
    if (tty_ && done == total_) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  std::int64_t total_;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
  int last_ = -1;
};

/// The command line of `aar_sim run`.
struct RunOptions {
  cli::ConfigOptions config;
  std::string scenario;
  std::string out;
  bool plot = false;
  std::string model = "modal";
};

int RunRun(const RunOptions& options) {
  const Scenario scenario = LoadScenario(options.scenario);
  const Config config = LoadConfigForScenario(options.config.path, scenario, options.config.sets);
  if (options.plot) {
    cli::RefuseControlCharacters("--out", options.out);
    cli::RefuseControlCharacters(scenario.source + ": description", scenario.description);
  }
  std::fprintf(stderr, "aar_sim run: %s (%s), %.1f s at %.0f Hz\n", scenario.source.c_str(),
               scenario.description.c_str(), scenario.duration_s, config.node.rate_hz);
  const std::unique_ptr<HoseSimulator> sim = MakeHoseSimulator(
      HoseSimParamsFromConfig(config),
      options.model == "reference" ? HoseModelKind::kReference : HoseModelKind::kModal);
  Progress progress(ScenarioFrames(scenario, sim->dt()));
  RunWriteOptions write;
  write.out = options.out;
  write.plot = options.plot;
  write.sets = options.config.sets;
  write.on_frame = [&](std::int64_t done, double t) { progress.Update(done, t); };
  const nlohmann::json j = RunAndWrite(*sim, scenario, config, write);
  std::fprintf(stderr,
               "aar_sim run: %lld frames, %.2f us/step, %.0fx real time, basket lateral %.3f .. "
               "%.3f m, %lld re-linearisations; wrote %s\n",
               static_cast<long long>(j["frames"].get<std::int64_t>()),
               j["us_per_step"].get<double>(), j["real_time_factor"].get<double>(),
               j["basket_lateral_min_m"].get<double>(), j["basket_lateral_max_m"].get<double>(),
               static_cast<long long>(j["relinearisations"].get<std::int64_t>()),
               options.out.c_str());
  if (!j["complete"].get<bool>()) {
    std::fprintf(stderr,
                 "aar_sim run: %s: the simulator rejected %lld of %lld steps, the first at t = "
                 "%.3f s (%s); the run is valid up to there only\n",
                 scenario.source.c_str(),
                 static_cast<long long>(j["rejected_steps"].get<std::int64_t>()),
                 static_cast<long long>(j["frames"].get<std::int64_t>()),
                 j["first_rejected_step_s"].get<double>(),
                 j["first_rejected_status"].get<std::string>().c_str());
    return static_cast<int>(kExitFailure);
  }
  return static_cast<int>(kExitOk);
}

}  // namespace

Command AddRunCommand(CLI::App& root) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* app = root.add_subcommand(
      "run", "offline run of a scenario, faster than real time: time histories and a summary");
  cli::AddConfigOptions(*app, options->config);
  app->add_option("--scenario", options->scenario, "scenario file (config/scenarios/)")
      ->required()
      ->type_name("FILE");
  app->add_option("--out", options->out,
                  "output folder (created): history.csv, "
                  "coefficients.csv, summary.json")
      ->required()
      ->type_name("DIR");
  app->add_flag("--plot", options->plot,
                "also draw fig12.png (basket lateral, receiver) and, when a receiver flies, "
                "docking.png (three views, push-in, reel travel, root tension, the events)");
  app->add_option("--model", options->model,
                  "hose model: modal (real time) or reference (nonlinear lumped mass, adaptive)")
      ->check(CLI::IsMember({"modal", "reference"}))
      ->capture_default_str();
  return {app, [options] { return RunRun(*options); }};
}

}  // namespace aar::sim
