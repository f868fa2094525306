#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/app/cli.hpp"
#include "core/app/gnuplot.hpp"
#include "core/app/program.hpp"
#include "core/common/units.hpp"
#include "core/config/config.hpp"
#include "core/config/model_params.hpp"
#include "core/hose/steady_state.hpp"
#include "tools/aar_sim/commands.hpp"

namespace aar::sim {
namespace {

/// The DESIGN §8 keys (and a few more) of a solved steady state.
nlohmann::ordered_json ToJson(const SteadyStateResult& r, const SteadyStateParams& p, bool held) {
  nlohmann::ordered_json j;
  j["drogue_trail_m"] = r.trail();
  j["drogue_drop_m"] = r.drop();
  j["drogue_lateral_m"] = r.lateral();
  j["tension_root_N"] = r.tension_root;
  j["tension_drogue_N"] = r.tension_drogue;
  j["root_angle_deg"] = r.root_angle * kRadToDeg;
  j["drogue_pitch_deg"] = r.drogue.pitch * kRadToDeg;
  j["drogue_angle_of_attack_deg"] = r.drogue.alpha * kRadToDeg;
  j["drogue_drag_N"] = r.drogue.aero.drag;
  j["drogue_lift_N"] = r.drogue.aero.lift;
  j["hose_stretched_length_m"] = r.stretched_length;
  j["air_density_kg_per_m3"] = p.air.density;
  j["held"] = held;
  if (held) {
    const Vec3 f = TrailLateralDrop(r.probe_force_A);  // aft, right, down
    j["probe_force_trail_lateral_drop_N"] = {f.x(), f.y(), f.z()};
  }
  return j;
}

void WriteShape(const std::string& path, const SteadyStateResult& r) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write the shape file");
  out.precision(12);
  out << "s_m,x_A_m,y_A_m,z_A_m,tension_N\n";
  for (const SteadySample& s : r.samples) {
    out << s.s << ',' << s.p_A.x() << ',' << s.p_A.y() << ',' << s.p_A.z() << ',' << s.tension
        << '\n';
  }
  if (!out) throw InputError(path + ": writing the shape file failed");
}

/// printf into the end of `out`.
[[gnu::format(printf, 2, 3)]] void Appendf(std::string& out, const char* format, ...) {
  va_list args;
  va_start(args, format);
  va_list again;
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  if (n > 0) {
    const std::size_t at = out.size();
    out.resize(at + static_cast<std::size_t>(n) + 1);
    std::vsnprintf(out.data() + at, static_cast<std::size_t>(n) + 1, format, again);
    out.resize(at + static_cast<std::size_t>(n));
  }
  va_end(again);
}

/// Side (trail-drop) and top (trail-lateral) views of the hose and the basket, drawn by gnuplot;
/// the numbers are the program's, the output path reaches gnuplot as ARG1.
void WritePlot(const std::string& path, const SteadyStateResult& r, const SteadyStateParams& p) {
  std::string gp;
  auto block = [&](const char* name, int a, int b) {
    Appendf(gp, "$%s << EOD\n", name);
    for (const SteadySample& s : r.samples) {
      const Vec3 tld = TrailLateralDrop(s.p_A);
      Appendf(gp, "%.6f %.6f\n", tld(a), tld(b));
    }
    Appendf(gp, "EOD\n");
  };
  // the basket as a cone outline: from the coupling point aft along its axis to the rim
  // plotted in (trail, lateral, drop) coordinates
  const Vec3 x0 = TrailLateralDrop(r.p_drogue_A);
  const Vec3 aft = TrailLateralDrop(-r.drogue.axis_forward);
  const double depth = 2.0 * p.drogue.radius;
  auto cone = [&](const char* name, int a, int b) {
    Vec3 n = Vec3::Zero();
    n(a) = -aft(b);
    n(b) = aft(a);
    if (n.norm() > 0.0) n.normalize();
    const Vec3 rim = x0 + depth * aft;
    const Vec3 r1 = rim + p.drogue.radius * n;
    const Vec3 r2 = rim - p.drogue.radius * n;
    Appendf(gp, "$%s << EOD\n%.6f %.6f\n%.6f %.6f\n%.6f %.6f\n%.6f %.6f\nEOD\n", name, r1(a), r1(b),
            x0(a), x0(b), r2(a), r2(b), r1(a), r1(b));
  };
  block("side", 0, 2);
  block("top", 0, 1);
  cone("side_basket", 0, 2);
  cone("top_basket", 0, 1);
  Appendf(gp, "set terminal pngcairo size 1000,800 font 'sans,10'\n");
  Appendf(gp, "set output ARG1\n");
  Appendf(gp,
          "set multiplot layout 2,1 title 'steady hose and basket: V = %.1f m/s, L = %.1f m,"
          " trail %.2f m, drop %.2f m, lateral %.2f m'\n",
          p.airspeed, p.length, r.trail(), r.drop(), r.lateral());
  // equal scales, z and y growing downwards on the page (views from the right and from above);
  // the ranges cover hose and basket with a margin and at least +-3 m sideways
  double x_max = 0.0, z_min = 0.0, z_max = 0.0, y_abs = 3.0;
  for (const SteadySample& s : r.samples) {
    x_max = std::max(x_max, -s.p_A.x());
    z_min = std::min(z_min, s.p_A.z());
    z_max = std::max(z_max, s.p_A.z());
    y_abs = std::max(y_abs, std::abs(s.p_A.y()) + 1.0);
  }
  const double x_hi = x_max + depth + 1.0;
  Appendf(gp, "set grid\nset size ratio -1\nunset key\nset xrange [-1:%.3f]\n", x_hi);
  Appendf(gp,
          "set title 'side view (from the right)'\nset xlabel 'trail [m]'\n"
          "set ylabel 'drop [m]'\nset yrange [%.3f:%.3f]\n"
          "plot $side with lines lw 2 lc rgb '#1f4e9c', $side_basket with lines lw 2 "
          "lc rgb '#c0392b', '-' with points pt 7 ps 1.2 lc rgb 'black'\n0 0\ne\n",
          z_max + depth + 1.0, z_min - 1.0);
  Appendf(gp,
          "set title 'top view (from above)'\nset ylabel 'lateral [m]'\n"
          "set yrange [%.3f:%.3f]\n"
          "plot $top with lines lw 2 lc rgb '#1f4e9c', $top_basket with lines lw 2 "
          "lc rgb '#c0392b', '-' with points pt 7 ps 1.2 lc rgb 'black'\n0 0\ne\n",
          y_abs, -y_abs);
  Appendf(gp, "unset multiplot\nset output\n");
  cli::RunGnuplot(gp, {{"--plot", path}});
}

}  // namespace

Command AddSteadyCommand(CLI::App& root) {
  struct Options {
    cli::ConfigOptions config;
    bool json = false;
    std::string shape;
    std::string plot;
    std::vector<double> hold;
    int steps = SteadyStateParams{}.steps;
  };
  auto options = std::make_shared<Options>();
  CLI::App* app = root.add_subcommand(
      "steady", "nonlinear steady state of hose and basket in the free stream (DESIGN §4.8)");
  cli::AddConfigOptions(*app, options->config);
  app->add_flag("--json", options->json, "print the result as JSON to stdout");
  app->add_option("--shape", options->shape, "write the shape along s as CSV (s, x, y, z, tension)")
      ->type_name("FILE.csv");
  app->add_option("--plot", options->plot, "draw side and top views of the hose (PNG, gnuplot)")
      ->type_name("FILE.png");
  app->add_option("--hold", options->hold,
                  "hold the coupling point at X (trail) Y (lateral) Z (drop) [m] from the exit, "
                  "frame A")
      ->expected(3)
      ->type_name("X Y Z");
  app->add_option("--steps", options->steps, "Runge-Kutta steps along the hose")
      ->check(CLI::Range(1, kMaxSteadySteps));
  return {app, [options] {
            if (!options->plot.empty()) cli::RefuseControlCharacters("--plot", options->plot);
            const Config config = cli::Load(options->config);
            SteadyStateParams params = SteadyStateParamsFromConfig(config);
            params.steps = options->steps;
            const bool held = !options->hold.empty();
            const SteadyStateResult r =
                held ? SolveHeldSteadyState(
                           params, FromTrailLateralDrop(
                                       Vec3(options->hold[0], options->hold[1], options->hold[2])))
                     : SolveFreeSteadyState(params);
            if (!r.ok()) {
              if (r.status == SteadyStatus::kUnreachable) throw InputError(r.message);
              throw std::runtime_error("steady state failed (" +
                                       std::string(SteadyStatusName(r.status)) + "): " + r.message);
            }
            if (!options->shape.empty()) WriteShape(options->shape, r);
            if (!options->plot.empty()) WritePlot(options->plot, r, params);
            const nlohmann::ordered_json j = ToJson(r, params, held);
            if (options->json) {
              std::cout << j.dump(2) << "\n";
            } else {
              std::cerr << "# steady state of " << config.source << (held ? " (held end)" : "")
                        << "\n";
              for (const auto& [key, value] : j.items()) {
                std::cerr << key << ": " << value.dump() << "\n";
              }
            }
            return 0;
          }};
}

}  // namespace aar::sim
