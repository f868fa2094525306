#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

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

/// Hose samples along s in the shape comparison [-].
constexpr int kShapeSamples = 61;

/// What one model did through the scenario.
struct Track {
  std::vector<double> time_s;             ///< frame end times [s]
  std::vector<Vec3> tld;                  ///< basket (trail, lateral, drop) [m]
  std::vector<double> tension;            ///< root tension [N]
  std::vector<std::vector<Vec3>> shapes;  ///< hose in A at the shape times [m]
  std::vector<double> shape_times;        ///< when the shapes were taken [s]
  ScenarioRunSummary summary;             ///< frames, CPU
  double cpu_per_simulated_s = 0.0;       ///< CPU seconds per simulated second [-]
  bool complete = false;                  ///< every step ok
};

Track Run(HoseSimulator& sim, const Scenario& scenario, const ScenarioGeometry& geometry,
          const std::vector<double>& shape_times) {
  Track t;
  std::size_t next_shape = 0;
  t.summary = RunScenario(sim, scenario, geometry,
                          [&](std::int64_t, const SimInputs&, const SimOutputs& o) {
                            t.time_s.push_back(o.sim_time_s);
                            t.tld.push_back(TrailLateralDrop(o.p_AD));
                            t.tension.push_back(o.tension_root_N);
                            if (next_shape < shape_times.size() &&
                                o.sim_time_s + 0.5 * sim.dt() >= shape_times[next_shape]) {
                              std::vector<Vec3> shape(kShapeSamples);
                              sim.ShapeA(kShapeSamples, shape.data());
                              t.shapes.push_back(std::move(shape));
                              t.shape_times.push_back(o.sim_time_s);
                              ++next_shape;
                            }
                          });
  const double simulated = static_cast<double>(t.summary.frames) * sim.dt();
  t.cpu_per_simulated_s = simulated > 0.0 ? t.summary.cpu_seconds / simulated : 0.0;
  t.complete = t.summary.rejected == 0;
  return t;
}

/// RMS and largest basket-position and root-tension differences over the common frames.
struct Difference {
  double basket_rms_m = 0.0;
  double basket_max_m = 0.0;
  double tension_rms_N = 0.0;
  double tension_max_N = 0.0;
};

Difference Compare(const Track& a, const Track& b) {
  Difference d;
  const std::size_t n = std::min(a.tld.size(), b.tld.size());
  double sum_p = 0.0, sum_t = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dp = (a.tld[i] - b.tld[i]).norm();
    const double dt = std::abs(a.tension[i] - b.tension[i]);
    sum_p += dp * dp;
    sum_t += dt * dt;
    d.basket_max_m = std::max(d.basket_max_m, dp);
    d.tension_max_N = std::max(d.tension_max_N, dt);
  }
  if (n > 0) {
    d.basket_rms_m = std::sqrt(sum_p / static_cast<double>(n));
    d.tension_rms_N = std::sqrt(sum_t / static_cast<double>(n));
  }
  return d;
}

/// The numbers of a comma-separated option `option` (empty items skipped), each parsed by
/// `parse` (std::stoi, std::stod) and accepted when `ok`; anything else is bad input that names
/// the item and `what` (e.g. "a function count in [1, 32]").
template <class T, class Parse, class Ok>
std::vector<T> ParseNumberList(const std::string& text, const char* option, const std::string& what,
                               Parse parse, Ok ok) {
  std::vector<T> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    std::size_t used = 0;
    T v{};
    try {
      v = parse(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || !ok(v)) {
      throw InputError(std::string(option) + ": '" + item + "' is not " + what);
    }
    out.push_back(v);
  }
  return out;
}

/// Functions per direction of a mode-count sweep, each in [1, kMaxModesPerDirection].
std::vector<int> ParseModes(const std::string& text) {
  return ParseNumberList<int>(
      text, "--modes", "a function count in [1, " + std::to_string(kMaxModesPerDirection) + "]",
      [](const std::string& t, std::size_t* used) { return std::stoi(t, used); },
      [](int v) { return v >= 1 && v <= kMaxModesPerDirection; });
}

/// Relative tolerances of a reference convergence sweep, each in [1e-12, 1e-2] (the config rule).
std::vector<double> ParseTolerances(const std::string& text) {
  return ParseNumberList<double>(
      text, "--reference-rtol", "a tolerance in [1e-12, 1e-2]",
      [](const std::string& t, std::size_t* used) { return std::stod(t, used); },
      [](double v) { return v >= 1e-12 && v <= 1e-2; });
}

/// Segment counts of a reference convergence sweep, each in [4, 255] (the config rule).
std::vector<int> ParseSegments(const std::string& text) {
  return ParseNumberList<int>(
      text, "--reference-segments", "a segment count in [4, 255]",
      [](const std::string& t, std::size_t* used) { return std::stoi(t, used); },
      [](int v) { return v >= 4 && v <= 255; });
}

/// One reference run of a convergence sweep.
struct SweepRun {
  int segments = 0;   ///< N [-]
  double rtol = 0.0;  ///< rtol = atol [-, m]
  Track track;        ///< what it did
};

/// Each run of `runs` (ordered coarse to fine) against the next finer one, as JSON rows, and a
/// table on stderr.
nlohmann::ordered_json ConvergenceRows(const char* what, const std::vector<SweepRun>& runs) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  std::fprintf(stderr, "  reference convergence in %s:\n", what);
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const SweepRun& r = runs[k];
    nlohmann::ordered_json row = {{"segments", r.segments},
                                  {"rtol", r.rtol},
                                  {"complete", r.track.complete},
                                  {"cpu_s_per_simulated_s", r.track.cpu_per_simulated_s}};
    if (k + 1 < runs.size()) {
      const Track& finer = runs[k + 1].track;
      const Difference d = Compare(r.track, finer);
      double mean = 0.0;
      for (double t : finer.tension) mean += t;
      if (!finer.tension.empty()) mean /= static_cast<double>(finer.tension.size());
      const double share = mean != 0.0 ? d.tension_rms_N / std::abs(mean) : 0.0;
      row["against"] = {{"segments", runs[k + 1].segments}, {"rtol", runs[k + 1].rtol}};
      row["basket_change_max_m"] = d.basket_max_m;
      row["basket_change_rms_m"] = d.basket_rms_m;
      row["tension_change_rms_N"] = d.tension_rms_N;
      row["tension_change_rms_share"] = share;
      std::fprintf(stderr,
                   "    N %3d rtol %.0e vs N %3d rtol %.0e: basket max %.2e rms %.2e m, root "
                   "tension rms %.2e N (%.3f %%); %.3e CPU s per s\n",
                   r.segments, r.rtol, runs[k + 1].segments, runs[k + 1].rtol, d.basket_max_m,
                   d.basket_rms_m, d.tension_rms_N, 100.0 * share, r.track.cpu_per_simulated_s);
    } else {
      std::fprintf(stderr, "    N %3d rtol %.0e (finest): %.3e CPU s per s\n", r.segments, r.rtol,
                   r.track.cpu_per_simulated_s);
    }
    rows.push_back(row);
  }
  return rows;
}

/// Trail, lateral and drop of both basket trajectories against time. The folder and the title
/// reach gnuplot as ARG1..ARG3.
void WritePlot(const std::string& dir, const std::string& title) {
  std::string script =
      "set terminal pngcairo size 1000,900 font 'sans,10'\nset output ARG1\n"
      "set datafile separator ','\nset grid\nset xlabel 'time [s]'\n"
      "set multiplot layout 3,1 title ARG3.': basket, modal and reference' noenhanced\n";
  const char* names[3] = {"trail", "lateral", "drop"};
  for (int k = 0; k < 3; ++k) {
    script += std::string("set ylabel '") + names[k] +
              " [m]'\n"
              "plot ARG2 every ::1 using 1:" +
              std::to_string(2 + k) +
              " with lines lw 2 lc rgb '#c0392b' title 'reference', ARG2 every ::1 using 1:" +
              std::to_string(5 + k) + " with lines lw 1 dt 2 lc rgb '#1f4e9c' title 'modal'\n";
  }
  script += "unset multiplot\nset output\n";
  cli::RunGnuplot(script, {{"--out", dir + "/trajectories.png"},
                           {"--out", dir + "/compare.csv"},
                           {"scenario description", title}});
}

/// The command line of `aar_sim compare`.
struct CompareOptions {
  cli::ConfigOptions config;
  std::string scenario;
  std::string out;
  std::string modes;
  std::vector<double> shape_times;
  std::string reference_segments;
  std::string reference_rtol;
  bool plot = true;
};

/// What every part of a comparison works from.
struct CompareSetup {
  Scenario scenario;
  Config config;
  HoseSimParams params;
  ScenarioGeometry geometry;
  std::vector<double> shape_times;
};

CompareSetup LoadSetup(const CompareOptions& options) {
  CompareSetup s;
  s.scenario = LoadScenario(options.scenario);
  s.config = LoadConfigForScenario(options.config.path, s.scenario, options.config.sets);
  s.params = HoseSimParamsFromConfig(s.config);
  s.geometry = ScenarioGeometryFromConfig(s.config);
  s.shape_times = options.shape_times;
  if (s.shape_times.empty()) {
    for (double f : {0.25, 0.5, 0.75, 1.0}) s.shape_times.push_back(f * s.scenario.duration_s);
  }
  std::sort(s.shape_times.begin(), s.shape_times.end());
  return s;
}

/// compare.csv: both basket trajectories and root tensions, frame by frame.
void WriteTrajectories(const std::string& path, const Track& ref, const Track& mod) {
  std::ofstream csv(path);
  if (!csv) throw InputError(path + ": cannot write");
  csv.precision(10);
  csv << "time_s,ref_trail_m,ref_lateral_m,ref_drop_m,modal_trail_m,modal_lateral_m,"
         "modal_drop_m,basket_difference_m,ref_tension_root_N,modal_tension_root_N\n";
  const std::size_t n = std::min(ref.tld.size(), mod.tld.size());
  for (std::size_t i = 0; i < n; ++i) {
    csv << ref.time_s[i] << ',' << ref.tld[i].x() << ',' << ref.tld[i].y() << ',' << ref.tld[i].z()
        << ',' << mod.tld[i].x() << ',' << mod.tld[i].y() << ',' << mod.tld[i].z() << ','
        << (ref.tld[i] - mod.tld[i]).norm() << ',' << ref.tension[i] << ',' << mod.tension[i]
        << '\n';
  }
}

/// shapes.csv: both hose shapes at the shape times; returns the largest and RMS difference of
/// each as JSON rows.
nlohmann::ordered_json WriteShapes(const std::string& path, double length_m, const Track& ref,
                                   const Track& mod) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  std::ofstream shapes(path);
  if (!shapes) throw InputError(path + ": cannot write");
  shapes.precision(10);
  shapes << "time_s,s_m,ref_x_A_m,ref_y_A_m,ref_z_A_m,modal_x_A_m,modal_y_A_m,modal_z_A_m,"
            "difference_m\n";
  const std::size_t n_shapes = std::min(ref.shapes.size(), mod.shapes.size());
  for (std::size_t k = 0; k < n_shapes; ++k) {
    double worst = 0.0, sum2 = 0.0;
    for (int i = 0; i < kShapeSamples; ++i) {
      const auto ii = static_cast<std::size_t>(i);
      const Vec3& a = ref.shapes[k][ii];
      const Vec3& b = mod.shapes[k][ii];
      const double s = length_m * i / (kShapeSamples - 1);
      const double d = (a - b).norm();
      worst = std::max(worst, d);
      sum2 += d * d;
      shapes << ref.shape_times[k] << ',' << s << ',' << a.x() << ',' << a.y() << ',' << a.z()
             << ',' << b.x() << ',' << b.y() << ',' << b.z() << ',' << d << '\n';
    }
    rows.push_back({{"time_s", ref.shape_times[k]},
                    {"max_m", worst},
                    {"rms_m", std::sqrt(sum2 / kShapeSamples)}});
  }
  return rows;
}

/// The modal model at each function count of `sweep` (all directions) against the reference.
nlohmann::ordered_json ModeSweep(const CompareSetup& setup, const std::vector<int>& sweep,
                                 const Track& ref) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int functions : sweep) {
    HoseSimParams p = setup.params;
    p.modal.axial_functions = functions;
    p.modal.lateral_functions = functions;
    const std::unique_ptr<HoseSimulator> m = MakeHoseSimulator(p, HoseModelKind::kModal);
    const Track t = Run(*m, setup.scenario, setup.geometry, {});
    const Difference d = Compare(ref, t);
    std::fprintf(stderr,
                 "  modal %2d functions/direction: basket rms %.4f max %.4f m, %.2e CPU s per s\n",
                 functions, d.basket_rms_m, d.basket_max_m, t.cpu_per_simulated_s);
    rows.push_back({{"functions_per_direction", functions},
                    {"complete", t.complete},
                    {"basket_rms_m", d.basket_rms_m},
                    {"basket_max_m", d.basket_max_m},
                    {"tension_rms_N", d.tension_rms_N},
                    {"cpu_s_per_simulated_s", t.cpu_per_simulated_s}});
  }
  return rows;
}

/// The reference's own convergence in N and in tolerance; `ref` (the run at the configured
/// setting) is reused where that setting recurs.
nlohmann::ordered_json ReferenceConvergence(const CompareSetup& setup,
                                            const std::vector<int>& segment_sweep,
                                            const std::vector<double>& rtol_sweep,
                                            const Track& ref) {
  const int base_segments = setup.params.reference.segments;
  const ReferenceIntegratorParams& base_tol = setup.params.reference_integrator;
  auto run_reference = [&](int segments, double rtol) {
    SweepRun r{segments, rtol, {}};
    if (segments == base_segments && rtol == base_tol.rtol && rtol == base_tol.atol) {
      r.track = ref;
      return r;
    }
    HoseSimParams p = setup.params;
    p.reference.segments = segments;
    p.reference_integrator.rtol = rtol;
    p.reference_integrator.atol = rtol;
    ReferenceSimulator sim(p);
    r.track = Run(sim, setup.scenario, setup.geometry, {});
    return r;
  };
  nlohmann::ordered_json convergence;
  if (!segment_sweep.empty()) {
    std::vector<SweepRun> runs;
    for (int segments : segment_sweep) runs.push_back(run_reference(segments, base_tol.rtol));
    convergence["segments"] = ConvergenceRows("N", runs);
  }
  if (!rtol_sweep.empty()) {
    std::vector<SweepRun> runs;
    for (double rtol : rtol_sweep) runs.push_back(run_reference(base_segments, rtol));
    convergence["tolerance"] = ConvergenceRows("rtol = atol", runs);
  }
  return convergence;
}

int RunCompare(const CompareOptions& options) {
  const CompareSetup setup = LoadSetup(options);
  const Config& config = setup.config;
  const Scenario& scenario = setup.scenario;
  if (options.plot) {
    cli::RefuseControlCharacters("--out", options.out);
    cli::RefuseControlCharacters(scenario.source + ": description", scenario.description);
  }
  const std::vector<int> sweep = ParseModes(options.modes);
  std::vector<int> segment_sweep = ParseSegments(options.reference_segments);
  std::vector<double> rtol_sweep = ParseTolerances(options.reference_rtol);
  std::sort(segment_sweep.begin(), segment_sweep.end());
  std::sort(rtol_sweep.begin(), rtol_sweep.end(), [](double a, double b) { return a > b; });
  std::error_code ec;
  std::filesystem::create_directories(options.out, ec);
  if (ec) throw InputError(options.out + ": cannot create the folder: " + ec.message());
  std::fprintf(stderr, "aar_sim compare: %s, %.1f s; reference N = %d, rtol %.0e, atol %.0e\n",
               scenario.source.c_str(), scenario.duration_s, config.reference.segments,
               config.reference.rtol, config.reference.atol);

  ReferenceSimulator reference(setup.params);
  // the modal model as aar_sim run has it: re-linearising when hose.relinearisation.enabled
  const std::unique_ptr<HoseSimulator> modal =
      MakeHoseSimulator(setup.params, HoseModelKind::kModal);
  const Track ref = Run(reference, scenario, setup.geometry, setup.shape_times);
  const Track mod = Run(*modal, scenario, setup.geometry, setup.shape_times);
  const auto* relinearising = dynamic_cast<const RelinearisingSimulator*>(modal.get());
  const Difference diff = Compare(ref, mod);

  WriteTrajectories(options.out + "/compare.csv", ref, mod);
  const nlohmann::ordered_json shapes_json =
      WriteShapes(options.out + "/shapes.csv", config.hose.length_m, ref, mod);
  const nlohmann::ordered_json sweep_json = ModeSweep(setup, sweep, ref);
  const nlohmann::ordered_json convergence =
      ReferenceConvergence(setup, segment_sweep, rtol_sweep, ref);

  const ReferenceIntegratorStats stats = reference.stats();
  nlohmann::ordered_json j;
  j["scenario"] = scenario.source;
  j["description"] = scenario.description;
  j["simulated_s"] = static_cast<double>(ref.summary.frames) * reference.dt();
  j["reference_segments"] = config.reference.segments;
  j["reference_rtol"] = config.reference.rtol;
  j["reference_atol"] = config.reference.atol;
  j["reference_steps"] = stats.steps;
  j["reference_rhs_evaluations"] = stats.rhs_evaluations;
  j["reference_jacobian_updates"] = stats.jacobian_updates;
  j["reference_complete"] = ref.complete;
  j["modal_complete"] = mod.complete;
  j["modal_functions"] = {config.hose.axial_modes, config.hose.lateral_modes,
                          config.hose.lateral_modes};
  j["basket_difference_rms_m"] = diff.basket_rms_m;
  j["basket_difference_max_m"] = diff.basket_max_m;
  j["tension_root_difference_rms_N"] = diff.tension_rms_N;
  j["tension_root_difference_max_N"] = diff.tension_max_N;
  j["shape_difference"] = shapes_json;
  j["reference_cpu_s_per_simulated_s"] = ref.cpu_per_simulated_s;
  j["modal_cpu_s_per_simulated_s"] = mod.cpu_per_simulated_s;
  // included in the line above; aar_node rebuilds off its real-time thread
  j["modal_relinearisations"] = relinearising ? relinearising->relinearisations() : 0;
  j["modal_rebuild_cpu_s"] = relinearising ? relinearising->rebuild_cpu_s() : 0.0;
  j["cpu_ratio_reference_over_modal"] =
      mod.cpu_per_simulated_s > 0.0 ? ref.cpu_per_simulated_s / mod.cpu_per_simulated_s : 0.0;
  // the steps alone, the model builds counted apart (aar_node builds them off its loop thread)
  const double modal_simulated = static_cast<double>(mod.summary.frames) * modal->dt();
  const double rebuild_s = relinearising ? relinearising->rebuild_cpu_s() : 0.0;
  const double modal_steps =
      modal_simulated > 0.0 ? std::max(0.0, mod.summary.cpu_seconds - rebuild_s) / modal_simulated
                            : 0.0;
  j["modal_step_cpu_s_per_simulated_s"] = modal_steps;
  j["cpu_ratio_reference_over_modal_steps"] =
      modal_steps > 0.0 ? ref.cpu_per_simulated_s / modal_steps : 0.0;
  j["modes_sweep"] = sweep_json;
  if (!convergence.empty()) j["reference_convergence"] = convergence;
  std::ofstream(options.out + "/summary.json") << j.dump(2) << "\n";
  if (options.plot) WritePlot(options.out, scenario.description);
  std::fprintf(stderr,
               "aar_sim compare: basket difference rms %.4f max %.4f m, root tension rms %.1f N; "
               "CPU per simulated s: reference %.3e, modal %.3e (ratio %.0f; steps alone %.3e, "
               "ratio %.0f, without %lld model builds); wrote %s\n",
               diff.basket_rms_m, diff.basket_max_m, diff.tension_rms_N, ref.cpu_per_simulated_s,
               mod.cpu_per_simulated_s, j["cpu_ratio_reference_over_modal"].get<double>(),
               modal_steps, j["cpu_ratio_reference_over_modal_steps"].get<double>(),
               static_cast<long long>(relinearising ? relinearising->relinearisations() : 0),
               options.out.c_str());
  return ref.complete && mod.complete ? 0 : 1;
}

}  // namespace

Command AddCompareCommand(CLI::App& root) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* app = root.add_subcommand(
      "compare", "the modal and the nonlinear reference model on the same scenario, side by side");
  cli::AddConfigOptions(*app, options->config);
  app->add_option("--scenario", options->scenario, "scenario file (config/scenarios/)")
      ->required()
      ->type_name("FILE");
  app->add_option("--out", options->out,
                  "output folder (created): compare.csv, shapes.csv, summary.json, "
                  "trajectories.png")
      ->required()
      ->type_name("DIR");
  app->add_option("--shape-times", options->shape_times,
                  "times of the hose-shape comparison [s] (default: a quarter, half, three "
                  "quarters and the end of the run)")
      ->check(cli::FiniteNumber())
      ->check(CLI::NonNegativeNumber);
  app->add_option("--modes", options->modes,
                  "also run the modal model with these functions per direction, e.g. "
                  "4,8,12,16,24 (error table against the reference)");
  app->add_option("--reference-segments", options->reference_segments,
                  "also run the reference with these segment counts (at the configured "
                  "tolerances), e.g. 20,40,80; each is compared with the next finer one");
  app->add_option("--reference-rtol", options->reference_rtol,
                  "also run the reference with these tolerances, rtol = atol (at the configured "
                  "N), e.g. 1e-5,1e-6,1e-7,1e-8; each is compared with the next finer one");
  app->add_flag("!--no-plot", options->plot, "do not draw trajectories.png");
  return {app, [options] { return RunCompare(*options); }};
}

}  // namespace aar::sim
