#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "core/app/cli.hpp"
#include "core/app/gnuplot.hpp"
#include "core/app/program.hpp"
#include "core/config/config.hpp"
#include "core/config/model_params.hpp"
#include "core/config/scenario_file.hpp"
#include "core/sim/modal_simulator.hpp"
#include "core/sim/reference_simulator.hpp"
#include "core/sim/relinearising_simulator.hpp"
#include "core/sim/scenario.hpp"
#include "core/sim/scenario_run.hpp"
#include "tools/aar_sim/commands.hpp"

namespace aar::sim {
namespace {

/// FNV-1a over the bytes of a sequence of doubles: a fingerprint of a final state.
std::uint64_t Fingerprint(const double* values, std::size_t n) {
  std::uint64_t h = 1469598103934665603ULL;
  const auto* bytes = reinterpret_cast<const unsigned char*>(values);
  for (std::size_t i = 0; i < n * sizeof(double); ++i) {
    h ^= bytes[i];
    h *= 1099511628211ULL;
  }
  return h;
}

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

/// The paper's Fig. 12 layout: basket lateral motion on top, the receiver's probe relative to
/// the basket's steady position below (left out when no receiver flew). The folder and the
/// title reach gnuplot as ARG1..ARG3, the number of panels as ARG4.
void WritePlot(const std::string& dir, const std::string& title, bool receiver) {
  static const char* const kScript =
      "panels = int(ARG4)\n"
      "set terminal pngcairo size 1000,(400 * panels) font 'sans,10'\nset output ARG1\n"
      "set datafile separator ','\nset key autotitle columnhead\nset grid\n"
      "set multiplot layout panels,1 title ARG3 noenhanced\n"
      "set title 'basket (coupling point) lateral displacement'\n"
      "set xlabel 'time [s]'\nset ylabel 'lateral [m]'\n"
      "plot ARG2 using 1:4 with lines lw 2 lc rgb '#1f4e9c' title 'basket lateral'\n"
      "if (panels > 1) {\n"
      "  set title 'receiver probe tip relative to the basket'\n"
      "  set ylabel 'distance [m]'\n"
      "  plot ARG2 using 1:($15 - $3) with lines lw 2 lc rgb '#c0392b' title "
      "'probe trail - basket trail', "
      "ARG2 using 1:($16 - $4) with lines lw 2 lc rgb '#27ae60' title "
      "'probe lateral - basket lateral'\n"
      "}\n"
      "unset multiplot\nset output\n";
  cli::RunGnuplot(kScript, {{"--out", dir + "/fig12.png"},
                            {"--out", dir + "/history.csv"},
                            {"scenario description", title},
                            {"panels", receiver ? "2" : "1"}});
}

/// The command line of `aar_sim run`.
struct RunOptions {
  cli::ConfigOptions config;
  std::string scenario;
  std::string out;
  bool plot = false;
  std::string model = "modal";
};

/// The header of coefficients.csv: time, every c_k, every rate (names by direction t, n, b).
void WriteCoefficientHeader(std::ostream& out, const SimOutputs& first) {
  out << "time_s";
  const char* dirs[3] = {"t", "n", "b"};
  for (int d = 0; d < 3; ++d) {
    for (int k = 0; k < first.coefficients[static_cast<std::size_t>(d)].n; ++k) {
      out << ",c_" << dirs[d] << k + 1 << "_m";
    }
  }
  for (int d = 0; d < 3; ++d) {
    for (int k = 0; k < first.coefficients[static_cast<std::size_t>(d)].n; ++k) {
      out << ",c_dot_" << dirs[d] << k + 1 << "_mps";
    }
  }
  out << "\n";
}

/// One row of coefficients.csv.
void WriteCoefficientRow(std::ostream& out, const SimOutputs& o) {
  out << o.sim_time_s;
  for (const auto& c : o.coefficients) {
    for (int j = 0; j < c.n; ++j) out << ',' << c.c[static_cast<std::size_t>(j)];
  }
  for (const auto& c : o.coefficients) {
    for (int j = 0; j < c.n; ++j) out << ',' << c.c_dot[static_cast<std::size_t>(j)];
  }
  out << '\n';
}

/// The probe tip relative to the hose exit in A, as (trail, lateral, drop) [m]; NaN without a
/// receiver.
Vec3 ProbeTrailLateralDrop(const SimInputs& in, const SimOutputs& o,
                           const ScenarioGeometry& geometry) {
  if (!in.receiver_present) return Vec3::Constant(std::nan(""));
  const Vec3 tip_W = in.receiver.p_WB + in.receiver.q_WB * geometry.probe_tip_R;
  const Vec3 exit_W = in.tanker.p_WB + in.tanker.q_WB * geometry.exit_T;
  return TrailLateralDrop(o.q_WA.conjugate() * (tip_W - exit_W));
}

/// The running model's final state, fingerprinted (FNV-1a of its doubles) as 16 hex digits.
std::string FinalStateHash(const HoseSimulator& sim) {
  std::vector<double> final_y;
  const auto* relinearising = dynamic_cast<const RelinearisingSimulator*>(&sim);
  const HoseSimulator* running = relinearising ? &relinearising->active() : &sim;
  if (const auto* modal = dynamic_cast<const ModalSimulator*>(running)) {
    const ModalStateVector& y = modal->state().y;
    final_y.assign(y.data(), y.data() + y.size());
  } else if (const auto* reference = dynamic_cast<const ReferenceSimulator*>(running)) {
    final_y = reference->state();
  }
  char hash[32];
  std::snprintf(hash, sizeof(hash), "%016llx",
                static_cast<unsigned long long>(Fingerprint(final_y.data(), final_y.size())));
  return hash;
}

int RunRun(const RunOptions& options) {
  const Scenario scenario = LoadScenario(options.scenario);
  const Config config = LoadConfigForScenario(options.config.path, scenario, options.config.sets);
  const ScenarioGeometry geometry = ScenarioGeometryFromConfig(config);
  if (options.plot) {
    cli::RefuseControlCharacters("--out", options.out);
    cli::RefuseControlCharacters(scenario.source + ": description", scenario.description);
  }
  std::error_code ec;
  std::filesystem::create_directories(options.out, ec);
  if (ec) throw InputError(options.out + ": cannot create the folder: " + ec.message());
  std::ofstream history(options.out + "/history.csv");
  std::ofstream coefficients(options.out + "/coefficients.csv");
  if (!history || !coefficients) {
    throw InputError(options.out + ": cannot write the time histories");
  }
  std::fprintf(stderr, "aar_sim run: %s (%s), %.1f s at %.0f Hz\n", scenario.source.c_str(),
               scenario.description.c_str(), scenario.duration_s, config.node.rate_hz);
  const std::unique_ptr<HoseSimulator> sim_ptr = MakeHoseSimulator(
      HoseSimParamsFromConfig(config),
      options.model == "reference" ? HoseModelKind::kReference : HoseModelKind::kModal);
  HoseSimulator& sim = *sim_ptr;
  const SimOutputs& first = sim.outputs();
  const Vec3 steady_tld = TrailLateralDrop(first.p_AD);
  history.precision(10);
  coefficients.precision(12);
  history << "time_s,frame,trail_m,lateral_m,drop_m,p_WD_north_m,p_WD_east_m,"
             "p_WD_down_m,v_WD_north_mps,v_WD_east_mps,v_WD_down_mps,"
             "tension_root_N,status,receiver,probe_trail_m,probe_lateral_m,"
             "probe_drop_m\n";
  WriteCoefficientHeader(coefficients, first);
  Progress progress(ScenarioFrames(scenario, sim.dt()));
  double lateral_min = steady_tld.y(), lateral_max = steady_tld.y();
  double tension_max = first.tension_root_N;
  std::int64_t first_rejected = -1;  // frame of the first rejected step
  bool any_receiver = false;         // a receiver flew in some frame
  SimStatus first_status = SimStatus::kOk;
  const auto summary = RunScenario(
      sim, scenario, geometry, [&](std::int64_t k, const SimInputs& in, const SimOutputs& o) {
        any_receiver = any_receiver || in.receiver_present;
        const Vec3 tld = TrailLateralDrop(o.p_AD);
        const Vec3 probe_tld = ProbeTrailLateralDrop(in, o, geometry);
        lateral_min = std::min(lateral_min, tld.y());
        lateral_max = std::max(lateral_max, tld.y());
        tension_max = std::max(tension_max, o.tension_root_N);
        history << o.sim_time_s << ',' << o.frame << ',' << tld.x() << ',' << tld.y() << ','
                << tld.z() << ',' << o.p_WD.x() << ',' << o.p_WD.y() << ',' << o.p_WD.z() << ','
                << o.v_WD.x() << ',' << o.v_WD.y() << ',' << o.v_WD.z() << ',' << o.tension_root_N
                << ',' << SimStatusName(o.status) << ',' << (in.receiver_present ? 1 : 0) << ','
                << probe_tld.x() << ',' << probe_tld.y() << ',' << probe_tld.z() << '\n';
        WriteCoefficientRow(coefficients, o);
        progress.Update(k + 1, o.sim_time_s);
        if (o.status != SimStatus::kOk && first_rejected < 0) {
          first_rejected = k;
          first_status = o.status;
        }
      });
  history.close();
  coefficients.close();
  const auto* relinearising = dynamic_cast<const RelinearisingSimulator*>(&sim);
  // a rejected step ends the valid part of the run: the summary says so, and only that
  const bool complete = first_rejected < 0;
  const double simulated =
      static_cast<double>(complete ? summary.frames : first_rejected) * sim.dt();
  nlohmann::json j;
  j["scenario"] = scenario.source;
  j["description"] = scenario.description;
  j["model"] = sim.name();
  j["frames"] = summary.frames;
  j["rejected_steps"] = summary.rejected;
  j["complete"] = complete;
  j["simulated_s"] = simulated;
  if (!complete) {
    j["first_rejected_step_s"] = static_cast<double>(first_rejected) * sim.dt();
    j["first_rejected_status"] = SimStatusName(first_status);
  }
  j["step_cpu_s"] = summary.cpu_seconds;
  j["real_time_factor"] = summary.cpu_seconds > 0.0 ? simulated / summary.cpu_seconds : 0.0;
  j["us_per_step"] = 1e6 * summary.cpu_seconds / std::max(1.0, static_cast<double>(summary.frames));
  j["steady_trail_m"] = steady_tld.x();
  j["steady_drop_m"] = steady_tld.z();
  j["basket_lateral_min_m"] = lateral_min;
  j["basket_lateral_max_m"] = lateral_max;
  j["basket_lateral_peak_to_peak_m"] = lateral_max - lateral_min;
  j["tension_root_max_N"] = tension_max;
  j["relinearisations"] = relinearising ? relinearising->relinearisations() : 0;
  j["model_revision"] = sim.outputs().model_revision;
  j["final_state_hash"] = FinalStateHash(sim);
  std::ofstream(options.out + "/summary.json") << j.dump(2) << "\n";
  if (options.plot) WritePlot(options.out, scenario.description, any_receiver);
  std::fprintf(stderr,
               "aar_sim run: %lld frames, %.2f us/step, %.0fx real time, basket lateral %.3f .. "
               "%.3f m, %lld re-linearisations; wrote %s\n",
               static_cast<long long>(summary.frames), j["us_per_step"].get<double>(),
               j["real_time_factor"].get<double>(), lateral_min, lateral_max,
               static_cast<long long>(j["relinearisations"].get<std::int64_t>()),
               options.out.c_str());
  if (!complete) {
    std::fprintf(stderr,
                 "aar_sim run: %s: the simulator rejected %lld of %lld steps, the first at t = "
                 "%.3f s (%s); the run is valid up to there only\n",
                 scenario.source.c_str(), static_cast<long long>(summary.rejected),
                 static_cast<long long>(summary.frames),
                 static_cast<double>(first_rejected) * sim.dt(), SimStatusName(first_status));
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
  app->add_flag("--plot", options->plot, "also draw fig12.png (basket lateral, receiver)");
  app->add_option("--model", options->model,
                  "hose model: modal (real time) or reference (nonlinear lumped mass, adaptive)")
      ->check(CLI::IsMember({"modal", "reference"}))
      ->capture_default_str();
  return {app, [options] { return RunRun(*options); }};
}

}  // namespace aar::sim
