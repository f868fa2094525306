/// \file
/// `aar_sim response`: the linear transfer functions G(i omega) = C (i omega - A)^-1 B (+ D) of
/// both hose models (core/hose/linear_plant.hpp) from the exit's sway and heave relative to the
/// air to the basket's position relative to the exit (trail, lateral, drop) and the root tension,
/// as JSON, CSV and a Bode plot.

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "core/app/cli.hpp"
#include "core/app/gnuplot.hpp"
#include "core/app/program.hpp"
#include "core/config/config.hpp"
#include "core/config/model_params.hpp"
#include "core/hose/linear_plant.hpp"
#include "core/sim/modal_simulator.hpp"
#include "core/sim/reference_simulator.hpp"
#include "tools/aar_sim/commands.hpp"

namespace aar::sim {
namespace {

using Complex = std::complex<double>;

/// Largest number of frequencies of one run [-].
constexpr int kMaxFrequencies = 2000;

/// The inputs and outputs by name, in the plant's order, and the sign that turns the plant's
/// A-frame output into the DESIGN §3 convention (trail is aft: -x_A).
constexpr std::array<const char*, kPlantInputs> kInputNames = {"sway", "heave"};
constexpr std::array<const char*, kPlantOutputs> kOutputNames = {"trail", "lateral", "drop",
                                                                 "tension"};
constexpr std::array<double, kPlantOutputs> kOutputSign = {-1.0, 1.0, 1.0, 1.0};
constexpr std::array<const char*, kPlantOutputs> kOutputUnits = {"m/m", "m/m", "m/m", "N/m"};

/// The responses of one model: G[f][output][input].
struct ModelResponse {
  std::string name;
  std::vector<Eigen::Matrix<Complex, kPlantOutputs, kPlantInputs>> g;
};

/// Phase [deg] of a response; 0 where the path has no response (a planar hose's cross paths).
double PhaseDeg(Complex c) { return std::abs(c) > 0.0 ? std::arg(c) * 180.0 / M_PI : 0.0; }

/// The responses as CSV, one row per frequency: every input/output pair as amplitude and phase.
void WriteCsv(const std::string& path, const std::vector<double>& f, const ModelResponse& r) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write the response file");
  out << "frequency_Hz";
  for (std::size_t i = 0; i < kPlantInputs; ++i) {
    for (std::size_t o = 0; o < kPlantOutputs; ++o) {
      const std::string unit = o + 1 == kPlantOutputs ? "N_per_m" : "m_per_m";
      out << ',' << kInputNames[i] << '_' << kOutputNames[o] << '_' << unit << ',' << kInputNames[i]
          << '_' << kOutputNames[o] << "_phase_deg";
    }
  }
  out << '\n';
  out.precision(9);
  for (std::size_t k = 0; k < f.size(); ++k) {
    out << f[k];
    for (std::size_t i = 0; i < kPlantInputs; ++i) {
      for (std::size_t o = 0; o < kPlantOutputs; ++o) {
        const Complex g =
            kOutputSign[o] * r.g[k](static_cast<Eigen::Index>(o), static_cast<Eigen::Index>(i));
        out << ',' << std::abs(g) << ',' << PhaseDeg(g);
      }
    }
    out << '\n';
  }
  if (!out) throw InputError(path + ": writing the response file failed");
}

/// The Bode plot of the four main paths (heave to drop, trail and root tension, sway to
/// lateral): amplitude left, phase right, the modal model solid, the reference dashed. The image
/// and the CSV files reach gnuplot as ARG1..ARG3, the frequency range as ARG4 and ARG5.
void WritePlot(const std::string& dir, const std::vector<std::string>& models, double from_hz,
               double to_hz) {
  std::string script =
      "set terminal pngcairo size 1100,1200 font 'sans,10'\nset output ARG1\n"
      "set datafile separator ','\nset grid\nset logscale x\n"
      "set xrange [real(ARG4):real(ARG5)]\nset key top left\n"
      "set multiplot layout 4,2 title 'exit motion relative to the air: transfer "
      "functions of the linearised hose models'\n";
  // columns of the CSV: 1 frequency, then per input (sway, heave) and output (trail, lateral,
  // drop, tension) an amplitude and a phase
  struct Path {
    int input;
    int output;
    const char* title;
    const char* unit;
  };
  const std::array<Path, 4> paths = {{{1, 2, "heave to basket drop", "m/m"},
                                      {1, 0, "heave to basket trail", "m/m"},
                                      {1, 3, "heave to root tension", "N/m"},
                                      {0, 1, "sway to basket lateral", "m/m"}}};
  std::vector<cli::GnuplotArgument> arguments = {{"--out", dir + "/bode.png"}};
  std::vector<std::string> files;  // "ARG2", "ARG3" in the order of `models`
  for (const std::string& m : models) {
    arguments.push_back({"--out", dir + "/response_" + m + ".csv"});
    files.push_back("ARG" + std::to_string(arguments.size()));
  }
  char range[80];
  std::snprintf(range, sizeof(range), "%.17g", from_hz);
  arguments.push_back({"--from-hz", range});
  std::snprintf(range, sizeof(range), "%.17g", to_hz);
  arguments.push_back({"--to-hz", range});
  // the frequency range is always ARG4/ARG5: one model leaves ARG3 empty
  if (models.size() == 1) arguments.insert(arguments.begin() + 2, {"--out", ""});
  for (const Path& p : paths) {
    const int amplitude_column = 2 + 2 * (p.input * kPlantOutputs + p.output);
    for (const bool phase : {false, true}) {
      script += std::string("set title '") + p.title + (phase ? ", phase" : "") +
                "'\nset xlabel 'frequency [Hz]'\nset ylabel '" + (phase ? "phase [deg]" : p.unit) +
                "'\n" +
                (phase ? "unset logscale y\nset yrange [-180:180]\nset ytics 90\n"
                       : "set logscale y\nset autoscale y\nset ytics autofreq\n") +
                "plot ";
      for (std::size_t m = 0; m < models.size(); ++m) {
        const bool modal = models[m] == "modal";
        script += std::string(m == 0 ? "" : ", ") + files[m] +
                  " every ::1 using 1:" + std::to_string(amplitude_column + (phase ? 1 : 0)) +
                  " with lines lw 2 dt " + (m == 0 ? "1" : "2") + " lc rgb '" +
                  (modal ? "#1f4e9c" : "#c0392b") + "' title '" + (modal ? "modal" : "reference") +
                  "'";
      }
      script += "\n";
    }
  }
  script += "unset multiplot\nset output\n";
  cli::RunGnuplot(script, arguments);
}

}  // namespace

Command AddResponseCommand(CLI::App& root) {
  struct Options {
    cli::ConfigOptions config;
    bool json = false;
    std::string out;
    bool plot = false;
    double from_hz = 0.05;
    double to_hz = 2.0;
    int points = 61;
    std::string model = "both";
    std::string air = "still";
  };
  auto options = std::make_shared<Options>();
  CLI::App* app = root.add_subcommand(
      "response",
      "linear transfer functions from exit sway and heave to basket position and root tension");
  cli::AddConfigOptions(*app, options->config);
  app->add_flag("--json", options->json, "print JSON to stdout");
  app->add_option("--out", options->out,
                  "output folder (created): response_modal.csv, response_reference.csv")
      ->type_name("DIR");
  app->add_flag("--plot", options->plot, "also draw bode.png into the --out folder");
  app->add_option("--from-hz", options->from_hz, "lowest frequency [Hz]")->capture_default_str();
  app->add_option("--to-hz", options->to_hz, "highest frequency [Hz]")->capture_default_str();
  app->add_option("--points", options->points, "frequencies, log-spaced")->capture_default_str();
  app->add_option("--model", options->model, "modal, reference or both")
      ->check(CLI::IsMember({"modal", "reference", "both"}))
      ->capture_default_str();
  app->add_option("--air", options->air,
                  "still: the exit moves through still air (its velocity changes the relative "
                  "wind); carried: the air moves with the exit (a scenario's gust), inertia only")
      ->check(CLI::IsMember({"still", "carried"}))
      ->capture_default_str();
  return {
      app, [options] {
        const Options& o = *options;
        if (!(o.from_hz > 0.0 && std::isfinite(o.to_hz) && o.to_hz > o.from_hz)) {
          char line[160];
          std::snprintf(line, sizeof(line), "--from-hz %g Hz, --to-hz %g Hz: need 0 < from < to",
                        o.from_hz, o.to_hz);
          throw InputError(line);
        }
        if (o.points < 2 || o.points > kMaxFrequencies) {
          throw InputError("--points " + std::to_string(o.points) + ": must be in [2, " +
                           std::to_string(kMaxFrequencies) + "]");
        }
        if (o.plot && o.out.empty()) throw InputError("--plot: needs --out DIR");
        const Config config = cli::Load(o.config);
        const RelativeWind wind =
            o.air == "carried" ? RelativeWind::kNone : RelativeWind::kHoseAndBasket;
        std::vector<std::pair<std::string, LinearPlant>> plants;
        if (o.model != "reference") {
          const ModalSimulator modal(HoseSimParamsFromConfig(config));
          plants.emplace_back("modal", ModalPlant(modal.model(), wind));
        }
        if (o.model != "modal") {
          const ReferenceSimulator ref(HoseSimParamsFromConfig(config));
          plants.emplace_back(
              "reference", ReferencePlant(ref.model(), ref.equilibrium(), ref.SteadyLoads(), wind));
        }
        std::vector<double> f(static_cast<std::size_t>(o.points));
        for (int k = 0; k < o.points; ++k) {
          f[static_cast<std::size_t>(k)] =
              o.from_hz * std::pow(o.to_hz / o.from_hz, static_cast<double>(k) / (o.points - 1));
        }
        std::vector<ModelResponse> responses;
        for (const auto& [name, plant] : plants) {
          ModelResponse r{name, {}};
          for (const double fk : f) r.g.push_back(FrequencyResponse(plant, 2.0 * M_PI * fk));
          responses.push_back(std::move(r));
        }
        if (!o.out.empty()) {
          std::error_code ec;
          std::filesystem::create_directories(o.out, ec);
          if (ec) throw InputError(o.out + ": cannot create the folder: " + ec.message());
          std::vector<std::string> names;
          for (const ModelResponse& r : responses) {
            WriteCsv(o.out + "/response_" + r.name + ".csv", f, r);
            names.push_back(r.name);
          }
          if (o.plot) WritePlot(o.out, names, o.from_hz, o.to_hz);
        }
        if (o.json) {
          nlohmann::json j;
          j["input"] = o.air == "carried" ? "exit displacement, the air moving with the exit"
                                          : "exit displacement relative to still air";
          j["frame"] = "A (air-relative hose frame; trail aft, lateral right, drop down)";
          j["frequencies_Hz"] = f;
          for (const ModelResponse& r : responses) {
            nlohmann::json& m = j["models"][r.name];
            for (std::size_t i = 0; i < kPlantInputs; ++i) {
              for (std::size_t out = 0; out < kPlantOutputs; ++out) {
                std::vector<double> amplitude, phase;
                for (const auto& g : r.g) {
                  const Complex c = kOutputSign[out] *
                                    g(static_cast<Eigen::Index>(out), static_cast<Eigen::Index>(i));
                  amplitude.push_back(std::abs(c));
                  phase.push_back(PhaseDeg(c));
                }
                m[kInputNames[i]][kOutputNames[out]] = {
                    {"amplitude", amplitude}, {"phase_deg", phase}, {"unit", kOutputUnits[out]}};
              }
            }
          }
          std::cout << j.dump(2) << "\n";
        } else {
          std::fprintf(stderr, "%-10s %9s %22s %22s %22s\n", "model", "f [Hz]", "heave->drop [m/m]",
                       "heave->tension [N/m]", "sway->lateral [m/m]");
          for (const ModelResponse& r : responses) {
            for (std::size_t k = 0; k < f.size(); k += std::max<std::size_t>(1, f.size() / 10)) {
              const auto& g = r.g[k];
              std::fprintf(stderr,
                           "%-10s %9.4f %12.4f %7.1f deg %12.2f %7.1f deg %12.4f %7.1f deg\n",
                           r.name.c_str(), f[k], std::abs(g(2, 1)), PhaseDeg(g(2, 1)),
                           std::abs(g(kPlantTension, 1)), PhaseDeg(g(kPlantTension, 1)),
                           std::abs(g(1, 0)), PhaseDeg(g(1, 0)));
            }
          }
        }
        return 0;
      }};
}

}  // namespace aar::sim
