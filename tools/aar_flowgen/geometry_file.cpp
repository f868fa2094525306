#include "tools/aar_flowgen/geometry_file.hpp"

#include <cmath>
#include <filesystem>
#include <set>

#include <yaml-cpp/yaml.h>

#include "core/app/program.hpp"
#include "core/common/units.hpp"

namespace aar::flowgen {
namespace {

/// Reads one YAML mapping, remembering which keys were used so that unknown ones are errors.
class Map {
 public:
  Map(const YAML::Node& node, std::string path, std::string key)
      : node_(node), path_(std::move(path)), key_(std::move(key)) {
    if (!node_.IsMap()) throw Error("", "must be a mapping");
  }

  [[nodiscard]] InputError Error(const std::string& key, const std::string& problem) const {
    std::string name = key_.empty() ? key : (key.empty() ? key_ : key_ + "." + key);
    return InputError(path_ + ": " + name + ": " + problem);
  }

  [[nodiscard]] YAML::Node Get(const std::string& key, bool required = true) {
    used_.insert(key);
    const YAML::Node n = node_[key];
    if (!n && required) throw Error(key, "missing");
    return n;
  }

  double Number(const std::string& key, double lo, double hi, const std::string& unit) {
    return ToNumber(Get(key), key, lo, hi, unit);
  }

  double NumberOr(const std::string& key, double fallback, double lo, double hi,
                  const std::string& unit) {
    const YAML::Node n = Get(key, false);
    return n ? ToNumber(n, key, lo, hi, unit) : fallback;
  }

  std::vector<double> Numbers(const std::string& key, std::size_t min_count, std::size_t max_count,
                              double lo, double hi, const std::string& unit) {
    const YAML::Node n = Get(key);
    if (!n.IsSequence() || n.size() < min_count || n.size() > max_count) {
      throw Error(key, "must be a list of " + std::to_string(min_count) +
                           (max_count == min_count ? "" : " to " + std::to_string(max_count)) +
                           " numbers [" + unit + "]");
    }
    std::vector<double> v;
    for (std::size_t i = 0; i < n.size(); ++i) {
      v.push_back(ToNumber(n[i], key + "[" + std::to_string(i) + "]", lo, hi, unit));
    }
    return v;
  }

  std::string Text(const std::string& key) {
    const YAML::Node n = Get(key);
    if (!n.IsScalar()) throw Error(key, "must be text");
    return n.as<std::string>();
  }

  /// Throws on keys that were never asked for.
  void RejectUnknown() const {
    for (const auto& kv : node_) {
      const auto k = kv.first.as<std::string>();
      if (!used_.count(k)) throw Error(k, "unknown key");
    }
  }

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] std::string Child(const std::string& key) const {
    return key_.empty() ? key : key_ + "." + key;
  }

 private:
  double ToNumber(const YAML::Node& n, const std::string& key, double lo, double hi,
                  const std::string& unit) const {
    double v = 0.0;
    try {
      if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "");
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      throw Error(key, "'" + (n.IsScalar() ? n.as<std::string>() : std::string("(not a scalar)")) +
                           "' is not a number [" + unit + "]");
    }
    if (!std::isfinite(v) || v < lo || v > hi) {
      throw Error(key, "value " + n.as<std::string>() + " " + unit + " outside [" +
                           std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return v;
  }

  YAML::Node node_;
  std::string path_;
  std::string key_;
  std::set<std::string> used_;
};

}  // namespace

GeometryFile LoadGeometryFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path + (std::filesystem::exists(path, ec)
                                 ? ": not a regular file (a folder, a device or a pipe)"
                                 : ": cannot open geometry file"));
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path + ": cannot open geometry file");
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  GeometryFile out;
  Map top(root, path, "");

  // receiver
  {
    Map r(top.Get("receiver"), path, "receiver");
    ReceiverGeometry& g = out.geometry;
    g.name = r.Text("name");
    g.nose_x_m = r.Number("nose_x_m", -50.0, 50.0, "m");
    g.axis_z_m = r.Number("axis_z_m", -10.0, 10.0, "m");
    const YAML::Node stations = r.Get("fuselage_m");
    if (!stations.IsSequence()) {
      throw r.Error("fuselage_m", "must be a list of [distance_aft_m, radius_m] pairs");
    }
    for (std::size_t i = 0; i < stations.size(); ++i) {
      const YAML::Node s = stations[i];
      const std::string key = "fuselage_m[" + std::to_string(i) + "]";
      if (!s.IsSequence() || s.size() != 2) {
        throw r.Error(key, "must be a pair [distance_aft_m, radius_m]");
      }
      FuselageStation st;
      try {
        st.distance_aft_m = s[0].as<double>();
        st.radius_m = s[1].as<double>();
      } catch (const YAML::Exception&) {
        throw r.Error(key, "must be two numbers [m]");
      }
      if (!std::isfinite(st.distance_aft_m) || !std::isfinite(st.radius_m) || st.radius_m < 0.0 ||
          st.radius_m > 10.0 || st.distance_aft_m < 0.0 || st.distance_aft_m > 100.0) {
        throw r.Error(key, "distance must be in [0, 100] m and radius in [0, 10] m");
      }
      g.fuselage.push_back(st);
    }
    if (const YAML::Node surfaces = r.Get("lifting_surfaces", false)) {
      if (!surfaces.IsSequence()) throw r.Error("lifting_surfaces", "must be a list");
      for (std::size_t i = 0; i < surfaces.size(); ++i) {
        Map w(surfaces[i], path, "receiver.lifting_surfaces[" + std::to_string(i) + "]");
        LiftingSurfaceGeometry s;
        s.name = w.Text("name");
        s.span_m = w.Number("span_m", 0.1, 100.0, "m");
        s.area_m2 = w.Number("area_m2", 0.01, 1000.0, "m^2");
        s.root_quarter_chord_x_m = w.Number("root_quarter_chord_x_m", -50.0, 50.0, "m");
        s.z_m = w.Number("z_m", -10.0, 10.0, "m");
        s.quarter_chord_sweep_rad =
            w.Number("quarter_chord_sweep_deg", -70.0, 70.0, "deg") * kDegToRad;
        s.half_chord_sweep_rad = w.Number("half_chord_sweep_deg", -70.0, 70.0, "deg") * kDegToRad;
        s.zero_lift_alpha_rad = w.Number("zero_lift_alpha_deg", -15.0, 15.0, "deg") * kDegToRad;
        s.section_lift_slope_per_rad = w.NumberOr("section_lift_slope_per_rad",
                                                  s.section_lift_slope_per_rad, 0.1, 9.0, "1/rad");
        s.horseshoes = static_cast<int>(w.NumberOr("horseshoes", 20, 1, 400, "-"));
        w.RejectUnknown();
        g.surfaces.push_back(s);
      }
    }
    r.RejectUnknown();
    g.Validate(path);
  }

  // table
  {
    Map t(top.Get("table"), path, "table");
    ReceiverFlowTableData& d = out.grid;
    const auto box = t.Numbers("box_min_m", 3, 3, -100.0, 100.0, "m");
    const auto spacing = t.Numbers("spacing_m", 3, 3, 1e-3, 100.0, "m");
    const auto points = t.Numbers("points", 3, 3, 2.0, 1000.0, "-");
    for (int k = 0; k < 3; ++k) {
      const auto i = static_cast<std::size_t>(k);
      d.box_min_R[k] = box[i];
      d.spacing_R[k] = spacing[i];
      if (points[i] != std::floor(points[i])) throw t.Error("points", "must be integers >= 2");
      d.points[i] = static_cast<int>(points[i]);
    }
    d.airspeeds = t.Numbers("airspeeds_mps", 1, 100, 1.0, 400.0, "m/s");
    d.alphas = t.Numbers("alphas_deg", 1, 100, -15.0, 15.0, "deg");
    d.betas = t.Numbers("betas_deg", 1, 100, -15.0, 15.0, "deg");
    for (double& a : d.alphas) a *= kDegToRad;
    for (double& b : d.betas) b *= kDegToRad;
    for (const auto* axis : {&d.airspeeds, &d.alphas, &d.betas}) {
      for (std::size_t i = 1; i < axis->size(); ++i) {
        if (!((*axis)[i] > (*axis)[i - 1])) {
          throw t.Error(axis == &d.airspeeds ? "airspeeds_mps"
                        : axis == &d.alphas  ? "alphas_deg"
                                             : "betas_deg",
                        "values must be strictly increasing");
        }
      }
    }
    out.altitude_m = t.Number("altitude_m", -500.0, 20000.0, "m");
    out.segments = static_cast<int>(t.NumberOr("segments", 80, 4, 1000, "-"));
    t.RejectUnknown();
  }
  top.RejectUnknown();
  return out;
}

}  // namespace aar::flowgen
