#include <algorithm>
#include <complex>
#include <fstream>
#include <iostream>
#include <memory>
#include <vector>

#include <Eigen/Eigenvalues>

#include "core/app/cli.hpp"
#include "core/app/program.hpp"
#include "core/config/config.hpp"
#include "core/config/model_params.hpp"
#include "core/hose/modal_model.hpp"
#include "core/sim/modal_simulator.hpp"
#include "tools/aar_sim/commands.hpp"

namespace aar::sim {
namespace {

/// Mode shapes of the lowest `count` modes sampled along the hose, as CSV.
void WriteShapes(const std::string& path, const ModalSimulator& sim) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write the mode-shape file");
  const ModalModel& m = sim.model();
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(m.FirstOrderMatrix());
  const int n = m.size();
  out << "mode,frequency_Hz,s_m,dx_A_m,dy_A_m,dz_A_m\n";
  int written = 0;
  std::vector<std::pair<double, int>> order;
  for (int i = 0; i < 2 * n; ++i) {
    const auto lambda = solver.eigenvalues()(i);
    if (lambda.imag() >= 0.0 && std::abs(lambda) > 1e-9) order.emplace_back(std::abs(lambda), i);
  }
  std::sort(order.begin(), order.end());
  constexpr int kSamples = 61;
  std::vector<double> q(static_cast<std::size_t>(n));
  for (const auto& [omega, i] : order) {
    // real part of the eigenvector, scaled to a unit largest displacement coordinate
    const Eigen::VectorXcd v = solver.eigenvectors().col(i).head(n);
    Eigen::Index k = 0;
    v.cwiseAbs().maxCoeff(&k);
    const std::complex<double> scale = 1.0 / v(k);
    for (int j = 0; j < n; ++j) q[static_cast<std::size_t>(j)] = (v(j) * scale).real();
    const double length = m.params().steady.length;
    for (int p = 0; p < kSamples; ++p) {
      const double s = length * p / (kSamples - 1);
      const Vec3 d = m.PointAt(q.data(), s) - m.SteadyPoint(s);
      out << written + 1 << ',' << omega / (2.0 * M_PI) << ',' << s << ',' << d.x() << ',' << d.y()
          << ',' << d.z() << '\n';
    }
    if (++written == 10) break;
  }
  if (!out) throw InputError(path + ": writing the mode-shape file failed");
}

}  // namespace

Command AddModesCommand(CLI::App& root) {
  struct Options {
    cli::ConfigOptions config;
    bool json = false;
    std::string shapes;
  };
  auto options = std::make_shared<Options>();
  CLI::App* app = root.add_subcommand(
      "modes", "natural frequencies and damping ratios of the linearised hose-basket system");
  cli::AddConfigOptions(*app, options->config);
  app->add_flag("--json", options->json, "print JSON to stdout");
  app->add_option("--shapes", options->shapes, "write the 10 lowest mode shapes to a CSV file")
      ->type_name("FILE.csv");
  return {app, [options] {
            const Config config = cli::Load(options->config);
            const ModalSimulator sim(HoseSimParamsFromConfig(config));
            const std::vector<LinearMode> modes = sim.Modes();
            if (!options->shapes.empty()) WriteShapes(options->shapes, sim);
            if (options->json) {
              nlohmann::json j;
              j["modes"] = nlohmann::json::array();
              for (const LinearMode& m : modes) {
                j["modes"].push_back({{"frequency_Hz", m.frequency_hz},
                                      {"damping_ratio", m.damping_ratio},
                                      {"plane", m.in_plane ? "in" : "out"},
                                      {"tangential_share", m.tangent_share}});
              }
              std::cout << j.dump(2) << "\n";
            } else {
              std::fprintf(stderr, "%4s %14s %14s %6s %10s\n", "mode", "frequency [Hz]",
                           "damping ratio", "plane", "axial [%]");
              int i = 0;
              for (const LinearMode& m : modes) {
                std::fprintf(stderr, "%4d %14.5f %14.5f %6s %10.1f\n", ++i, m.frequency_hz,
                             m.damping_ratio, m.in_plane ? "in" : "out", 100.0 * m.tangent_share);
              }
            }
            return 0;
          }};
}

}  // namespace aar::sim
