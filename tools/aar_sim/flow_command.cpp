/// \file
/// `aar_sim flow`: the tanker's flow field at a point, or a slice of it as CSV and a PNG picture
/// drawn with gnuplot (pngcairo).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/app/cli.hpp"
#include "core/app/gnuplot.hpp"
#include "core/app/program.hpp"
#include "core/common/units.hpp"
#include "core/config/config.hpp"
#include "core/config/model_params.hpp"
#include "core/flow/flow_field.hpp"
#include "tools/aar_sim/commands.hpp"

namespace aar::sim {
namespace {

/// Parsed command line of `aar_sim flow`.
struct FlowOptions {
  cli::ConfigOptions config;
  std::vector<double> point;               // --point X Y Z [m]
  std::vector<double> receiver;            // --receiver X Y Z [m]
  std::string plane;                       // --plane yz|xz|xy
  double at = std::nan("");                // --at D [m]
  const CLI::Option* at_option = nullptr;  // given when its count() > 0
  std::vector<double> extent;              // --extent U0 U1 V0 V1 [m]
  int resolution = 121;                    // --resolution N
  std::string out;                         // --out DIR
  double alpha_deg = 0.0;                  // --alpha-deg
  bool json = false;                       // --json
};

/// The in-plane axes (indices into x, y, z of T) and the fixed axis of a slice.
struct PlaneAxes {
  int u = 1, v = 2, normal = 0;
  double at = -30.0;
  std::array<double, 4> extent = {-30.0, 30.0, -10.0, 20.0};
};

PlaneAxes AxesOf(const std::string& plane) {
  if (plane == "yz") return {1, 2, 0, -30.0, {-30.0, 30.0, -12.0, 18.0}};
  if (plane == "xz") return {0, 2, 1, 9.9, {-100.0, 10.0, -12.0, 18.0}};
  return {0, 1, 2, 0.6, {-100.0, 10.0, -30.0, 30.0}};
}

nlohmann::json VecJson(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

std::string Num(double v) {
  std::ostringstream os;
  os.precision(9);
  os << v;
  return os.str();
}

/// Largest coordinate of a point, a slice position or extent [m]: the flow field models the air
/// within a few hundred metres of the tanker, and far beyond it its formulas overflow.
constexpr double kMaxCoordinate_m = 1e4;

/// Throws InputError unless every value of `values` (of option `name`) is finite and within
/// kMaxCoordinate_m.
void CheckCoordinates(const char* name, const std::vector<double>& values) {
  for (const double c : values) {
    if (!std::isfinite(c) || std::abs(c) > kMaxCoordinate_m) {
      throw InputError(std::string("flow ") + name + ": " + Num(c) +
                       " m: coordinates must be finite and within +-" + Num(kMaxCoordinate_m) +
                       " m");
    }
  }
}

/// Evaluates the field at many points, in chunks of kMaxFlowPoints, in T axes.
void Evaluate(const FlowFieldParams& params, const FlowFieldInputs& inputs,
              const std::vector<Vec3>& points, std::vector<Vec3>& total,
              std::vector<FlowTermIncrements>& terms) {
  auto workspace = std::make_unique<FlowFieldWorkspace>();
  total.assign(points.size(), Vec3::Zero());
  terms.assign(points.size(), FlowTermIncrements{});
  for (std::size_t begin = 0; begin < points.size(); begin += kMaxFlowPoints) {
    const std::size_t n = std::min(points.size() - begin, static_cast<std::size_t>(kMaxFlowPoints));
    const FlowStatus status = EvaluateFlowField(
        params, *workspace, inputs, std::span<const Vec3>(points.data() + begin, n),
        std::span<Vec3>(total.data() + begin, n),
        std::span<FlowTermIncrements>(terms.data() + begin, n));
    if (status != FlowStatus::kOk) throw std::runtime_error("flow field evaluation failed");
  }
}

int RunPoint(const FlowOptions& o, const FlowFieldParams& params, const FlowFieldInputs& inputs) {
  const std::vector<Vec3> points = {Vec3(o.point[0], o.point[1], o.point[2])};
  std::vector<Vec3> total;
  std::vector<FlowTermIncrements> terms;
  Evaluate(params, inputs, points, total, terms);
  if (o.json) {
    nlohmann::json j;
    j["point_T_m"] = VecJson(points[0]);
    j["frame"] = "T";
    j["airspeed_mps"] = params.airspeed;
    j["density_kg_per_m3"] = params.density;
    if (inputs.receiver_present) {
      j["receiver_T_m"] = VecJson(inputs.p_TR);
    } else {
      j["receiver_T_m"] = nullptr;
    }
    for (int k = 0; k < kFlowTermCount; ++k) {
      const auto term = static_cast<FlowTerm>(k);
      j["increments_mps"][FlowTermName(term)] = VecJson(terms[0][static_cast<std::size_t>(k)]);
    }
    j["total_mps"] = VecJson(total[0]);
    std::cout << j.dump(2) << "\n";
  } else {
    std::cerr << "air velocity relative to the tanker at p_T = (" << Num(points[0].x()) << ", "
              << Num(points[0].y()) << ", " << Num(points[0].z()) << ") m, in T axes [m/s]\n";
    for (int k = 0; k < kFlowTermCount; ++k) {
      const Vec3& d = terms[0][static_cast<std::size_t>(k)];
      std::cerr << "  " << FlowTermName(static_cast<FlowTerm>(k)) << ": " << Num(d.x()) << " "
                << Num(d.y()) << " " << Num(d.z()) << "\n";
    }
    std::cerr << "  total: " << Num(total[0].x()) << " " << Num(total[0].y()) << " "
              << Num(total[0].z()) << "\n";
  }
  return kExitOk;
}

/// The gnuplot script of one slice: the program's own text only. The paths reach it as ARG1
/// (the PNG), ARG2 (the slice CSV), ARG3 (the arrows) and ARG4 (the centre lines), so that it
/// runs as `gnuplot -c flow_PLANE.gp PNG CSV ARROWS PATHS`.
std::string PlotScript(const std::string& plane, const PlaneAxes& a, double at) {
  const char* names = "xyz";
  std::ostringstream s;
  s << "# gnuplot -c flow_" << plane << ".gp PNG CSV ARROWS PATHS (written by aar_sim flow)\n";
  const double aspect = (a.extent[3] - a.extent[2]) / (a.extent[1] - a.extent[0]);
  const int height = static_cast<int>(std::lround(1250.0 * aspect)) + 260;
  s << "set terminal pngcairo size 1400," << height << " enhanced font 'DejaVu Sans,13'\n"
    << "set output ARG1\n"
    << "set datafile separator ','\n"
    << "set palette defined (0 '#000004', 1 '#3b0f70', 2 '#8c2981', 3 '#de4968', 4 '#fe9f6d', "
       "5 '#fcfdbf')\n"
    << "set size ratio -1\nset key outside bottom center horizontal maxrows 1 width 2 samplen "
       "2\nset grid front lc rgb '#808080'\n"
    << "set xrange [" << a.extent[0] << ":" << a.extent[1] << "]\n";
  // the slice seen as a pilot would: yz from behind looking forward (y right, z down); side
  // view with the nose to the right and z down; top view with the nose to the right, y down
  s << "set yrange [" << a.extent[3] << ":" << a.extent[2] << "]\n";
  s << "set xlabel '" << names[a.u] << "_T [m]'\nset ylabel '" << names[a.v] << "_T [m]'\n";
  const int cu = 1 + a.u, cv = 1 + a.v;
  // the increment over the free stream, total minus free stream (CSV columns 4-6 and the last 3)
  const int total = 4 + 3 * kFlowTermCount;
  std::ostringstream dvx, dvy, dvz;
  dvx << "($" << total << "-$4)";
  dvy << "($" << total + 1 << "-$5)";
  dvz << "($" << total + 2 << "-$6)";
  if (plane == "yz") {
    s << "set title 'Cross-flow velocity increment at x_T = " << at << " m (seen from behind)'\n"
      << "set cblabel 'cross-flow speed |(Δv_y, Δv_z)| [m/s]'\nset cbrange [0:*]\n"
      << "plot ARG2 skip 1 using " << cu << ":" << cv << ":(sqrt(" << dvy.str() << "**2+"
      << dvz.str() << "**2)) with image notitle, \\\n"
      << "     ARG3 using 1:2:3:4 with vectors head filled size screen 0.006,20 "
         "lc rgb '#e0f0ff' lw 1.2 title 'cross-flow direction (length ∝ √speed)', \\\n"
      << "     ARG4 index 2 using " << cu << ":" << cv
      << " with lines lw 2 dt 2 lc rgb '#a0ff80' title 'slipstream tubes', \\\n"
      << "     ARG4 index 3 using " << cu << ":" << cv
      << " with points pt 7 ps 1.6 lc rgb '#40c0ff' title 'hose exit, drogue 5 m and 10 m "
         "below'\n";
  } else {
    s << "set title 'Slipstream and wing-tip vortex paths, " << (plane == "xz" ? "side" : "top")
      << " view at " << names[a.normal] << "_T = " << at << " m'\n"
      << "set cblabel 'velocity increment |Δv| [m/s]'\nset cbrange [0:*]\n"
      << "plot ARG2 skip 1 using " << cu << ":" << cv << ":(sqrt(" << dvx.str() << "**2+"
      << dvy.str() << "**2+" << dvz.str() << "**2)) with image notitle, \\\n"
      << "     ARG4 index 0 using " << cu << ":" << cv
      << " with lines lw 2.5 lc rgb '#40c0ff' title 'vortex centre lines', \\\n"
      << "     ARG4 index 1 using " << cu << ":" << cv
      << " with lines lw 2 dt 2 lc rgb '#a0ff80' title 'slipstream centre lines', \\\n"
      << "     ARG4 index 3 using " << cu << ":" << cv
      << " with points pt 7 ps 1.6 lc rgb '#40c0ff' title 'hose exit, drogue 5 m and 10 m below'\n";
  }
  return s.str();
}

int RunPlane(const FlowOptions& o, const Config& config, const FlowFieldParams& params,
             const FlowFieldInputs& inputs) {
  PlaneAxes a = AxesOf(o.plane);
  if (o.at_option->count() > 0) a.at = o.at;
  if (!o.extent.empty()) std::copy(o.extent.begin(), o.extent.end(), a.extent.begin());
  if (!(a.extent[0] < a.extent[1]) || !(a.extent[2] < a.extent[3])) {
    throw InputError("--extent " + Num(a.extent[0]) + " " + Num(a.extent[1]) + " " +
                     Num(a.extent[2]) + " " + Num(a.extent[3]) +
                     ": expected U_MIN < U_MAX and V_MIN < V_MAX [m]");
  }
  cli::RefuseControlCharacters("--out", o.out);
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw InputError("--out " + o.out + ": cannot create the folder: " + ec.message());

  // the grid
  const int n = o.resolution;
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      Vec3 p = Vec3::Zero();
      p[a.normal] = a.at;
      p[a.u] = a.extent[0] + (a.extent[1] - a.extent[0]) * i / (n - 1);
      p[a.v] = a.extent[2] + (a.extent[3] - a.extent[2]) * j / (n - 1);
      points.push_back(p);
    }
  }
  std::vector<Vec3> total;
  std::vector<FlowTermIncrements> terms;
  Evaluate(params, inputs, points, total, terms);

  const std::string csv_path = o.out + "/flow_" + o.plane + ".csv";
  std::ofstream csv(csv_path);
  if (!csv) throw InputError("--out " + o.out + ": cannot write " + csv_path);
  csv << "x_m,y_m,z_m";
  for (int k = 0; k < kFlowTermCount; ++k) {
    const std::string name = FlowTermName(static_cast<FlowTerm>(k));
    csv << "," << name << "_x_mps," << name << "_y_mps," << name << "_z_mps";
  }
  csv << ",total_x_mps,total_y_mps,total_z_mps\n";
  csv.precision(9);
  for (std::size_t i = 0; i < points.size(); ++i) {
    csv << points[i].x() << "," << points[i].y() << "," << points[i].z();
    for (const Vec3& d : terms[i]) csv << "," << d.x() << "," << d.y() << "," << d.z();
    csv << "," << total[i].x() << "," << total[i].y() << "," << total[i].z() << "\n";
  }
  csv.close();

  // cross-flow arrows on a coarser grid (every `stride`-th point), scaled to the cell size
  const int stride = std::max(1, n / 24);
  double max_cross = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 d = total[i] - terms[i][kFlowFreeStream];
    max_cross = std::max(max_cross, std::hypot(d[a.u], d[a.v]));
  }
  const double cell = (a.extent[1] - a.extent[0]) / (n - 1) * stride;
  std::ofstream arrows(o.out + "/flow_" + o.plane + "_arrows.dat");
  for (int j = 0; j < n; j += stride) {
    for (int i = 0; i < n; i += stride) {
      const std::size_t k =
          static_cast<std::size_t>(j) * static_cast<std::size_t>(n) + static_cast<std::size_t>(i);
      const Vec3 d = total[k] - terms[k][kFlowFreeStream];
      // arrow length grows like the square root of the speed so that weak flow stays visible
      const double speed = std::hypot(d[a.u], d[a.v]);
      if (speed <= 1e-3 * max_cross || max_cross == 0.0) continue;
      const double scale = 0.9 * cell * std::sqrt(speed / max_cross) / speed;
      arrows << points[k][a.u] << "," << points[k][a.v] << "," << scale * d[a.u] << ","
             << scale * d[a.v] << "\n";
    }
  }
  arrows.close();

  // the vortex and slipstream centre lines (two gnuplot data blocks)
  const FreeStreamAxes axes = MakeFreeStreamAxes(inputs.alpha, inputs.beta, inputs.q_WT);
  std::ofstream paths(o.out + "/flow_paths.dat");
  const double length = 200.0;
  if (params.tanker_wake_enabled) {
    for (const double side : {1.0, -1.0}) {
      for (double d = 0.0; d <= length; d += 1.0) {
        const Vec3 c = WakeVortexCentre(params.tanker_wake, side, d, axes.x_S_T, axes.z_S_T);
        paths << c.x() << "," << c.y() << "," << c.z() << "\n";
      }
      paths << "\n";
    }
  } else {
    paths << "nan,nan,nan\n";
  }
  paths << "\n\n";
  if (params.slipstream_enabled) {
    for (int i = 0; i < params.slipstream.count; ++i) {
      const PropellerSlipstream& prop = params.slipstream.propeller[static_cast<std::size_t>(i)];
      for (double xi = 0.0; xi <= length; xi += 0.5) {
        const Vec3 c = SlipstreamCentreLine(prop, axes, xi);
        paths << c.x() << "," << c.y() << "," << c.z() << "\n";
      }
      paths << "\n";
    }
  } else {
    paths << "nan,nan,nan\n";
  }
  paths << "\n\n";
  // the slipstream tubes' outlines where the cross-flow slice cuts them
  bool outlined = false;
  if (params.slipstream_enabled && o.plane == "yz") {
    for (int i = 0; i < params.slipstream.count; ++i) {
      const PropellerSlipstream& prop = params.slipstream.propeller[static_cast<std::size_t>(i)];
      const double xi = (Vec3(a.at, 0.0, 0.0) - prop.p_T_hub).dot(axes.x_S_T) /
                        std::max(1e-9, std::abs(axes.x_S_T.x()));
      const Vec3 c = SlipstreamCentreLine(prop, axes, xi);
      const double r_t = SlipstreamTubeRadius(prop, xi);
      for (int k = 0; k <= 72; ++k) {
        const double th = 2.0 * 3.14159265358979323846 * k / 72.0;
        const Vec3 q = c + r_t * (std::cos(th) * axes.y_S_T + std::sin(th) * axes.z_S_T);
        paths << q.x() << "," << q.y() << "," << q.z() << "\n";
      }
      paths << "\n";
      outlined = true;
    }
  }
  if (!outlined) paths << "nan,nan,nan\n";
  paths << "\n\n";
  // the hose exit and the drogue 5 m and 10 m below it on a straight hose of the configured length
  const Vec3 exit(config.tanker.hose_exit_m[0], config.tanker.hose_exit_m[1],
                  config.tanker.hose_exit_m[2]);
  paths << exit.x() << "," << exit.y() << "," << exit.z() << "\n";
  for (const double drop : {5.0, 10.0}) {
    const double L = config.hose.length_m;
    const double trail = std::sqrt(std::max(0.0, L * L - drop * drop));
    const Vec3 d = exit + trail * axes.x_S_T + drop * axes.z_S_T;
    paths << d.x() << "," << d.y() << "," << d.z() << "\n";
  }
  paths.close();

  // the picture
  const std::string script = PlotScript(o.plane, a, a.at);
  std::ofstream(o.out + "/flow_" + o.plane + ".gp") << script;
  cli::RunGnuplot(script, {{"--out", o.out + "/flow_" + o.plane + ".png"},
                           {"--out", csv_path},
                           {"--out", o.out + "/flow_" + o.plane + "_arrows.dat"},
                           {"--out", o.out + "/flow_paths.dat"}});

  std::cerr << "wrote " << csv_path << " and " << o.out << "/flow_" << o.plane << ".png ("
            << points.size() << " points)\n";
  if (o.json) {
    nlohmann::json j;
    j["csv"] = csv_path;
    j["png"] = o.out + "/flow_" + o.plane + ".png";
    j["points"] = points.size();
    std::cout << j.dump(2) << "\n";
  }
  return kExitOk;
}

}  // namespace

Command AddFlowCommand(CLI::App& root) {
  auto o = std::make_shared<FlowOptions>();
  CLI::App* app = root.add_subcommand(
      "flow",
      "tanker flow field: each contribution and the total at a point (tanker body axes T, from "
      "the reference point), or a slice written as CSV and PNG. Turbulence is a time series "
      "and is not part of this steady picture: its term is always zero here");
  cli::AddConfigOptions(*app, o->config);
  app->add_option("--point", o->point, "point in T from the tanker reference point [m]")
      ->expected(3)
      ->type_name("X Y Z");
  app->add_option("--receiver", o->receiver,
                  "receiver reference point in T [m]; the receiver flies with the tanker's "
                  "attitude, airspeed, angle of attack and sideslip (the bow_wave term)")
      ->expected(3)
      ->type_name("X Y Z");
  app->add_option("--plane", o->plane, "slice: yz (cross-flow), xz (side view) or xy (top view)")
      ->check(CLI::IsMember({"yz", "xz", "xy"}));
  o->at_option =
      app->add_option("--at", o->at, "position of the slice along its normal axis in T [m]")
          ->check(cli::FiniteNumber());
  app->add_option("--extent", o->extent, "slice extent U_MIN U_MAX V_MIN V_MAX [m]")
      ->expected(4)
      ->type_name("U0 U1 V0 V1");
  app->add_option("--resolution", o->resolution, "grid points along each side of the slice")
      ->check(CLI::Range(2, 1000));
  app->add_option("--out", o->out, "folder for the CSV and the PNG")->type_name("DIR");
  app->add_option("--alpha-deg", o->alpha_deg, "tanker angle of attack [deg]")
      ->check(CLI::Range(-20.0, 20.0));
  app->add_flag("--json", o->json, "print JSON to stdout");
  return {app, [o] {
            const bool has_point = !o->point.empty();
            const bool has_plane = !o->plane.empty();
            if (has_point == has_plane) {
              throw InputError("flow: give exactly one of --point X Y Z or --plane yz|xz|xy");
            }
            if (has_plane && o->out.empty()) throw InputError("flow --plane: --out DIR is needed");
            if (has_point && (!o->extent.empty() || !o->out.empty() || o->at_option->count() > 0)) {
              throw InputError("flow --point: --at, --extent and --out belong to --plane");
            }
            CheckCoordinates("--point", o->point);
            CheckCoordinates("--receiver", o->receiver);
            CheckCoordinates("--extent", o->extent);
            if (o->at_option->count() > 0) CheckCoordinates("--at", {o->at});
            const Config config = cli::Load(o->config);
            const FlowFieldParams params = FlowFieldParamsFromConfig(config);
            FlowFieldInputs inputs;
            inputs.alpha = o->alpha_deg * kDegToRad;
            inputs.beta = config.flight.sideslip_rad;
            inputs.q_WT = QuatFromEuler(0.0, inputs.alpha, 0.0);  // wings level, path level
            inputs.frame = FlowFrame::kTanker;
            if (!o->receiver.empty()) {
              inputs.receiver_present = true;
              inputs.p_TR = Vec3(o->receiver[0], o->receiver[1], o->receiver[2]);
              inputs.q_TR = Quat::Identity();  // the tanker's attitude
              inputs.receiver_airspeed_mps = params.airspeed;
              inputs.receiver_alpha_rad = inputs.alpha;
              inputs.receiver_beta_rad = inputs.beta;
            }
            return has_point ? RunPoint(*o, params, inputs) : RunPlane(*o, config, params, inputs);
          }};
}

}  // namespace aar::sim
