#include "core/config/config.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "core/common/quadrature.hpp"
#include "core/common/units.hpp"
#include "core/config/input_file.hpp"
#include "core/config/yaml_reader.hpp"
#include "core/sim/flight_envelope.hpp"
#include "core/sim/modal_held_step.hpp"
#include "core/solver/imex_integrator.hpp"

namespace aar {
namespace {

using schema::Closed;
using schema::FormatNumber;
using schema::NonNegative;
using schema::Origin;
using schema::Positive;
using schema::Reader;
using schema::Rule;

/// Writes the structs back out as YAML, every key present.
class Writer {
 public:
  explicit Writer(const YAML::Node& node) : node_(node) {}
  void Number(const char* key, double& field, const char*, Rule, double scale = 1.0) {
    node_[key] = field / scale;
  }
  void Integer(const char* key, int& field, int, int) { node_[key] = field; }
  void Integers(const char* key, std::vector<int>& field, int, int, std::size_t) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (int v : field) seq.push_back(v);
    seq.SetStyle(YAML::EmitterStyle::Flow);
    node_[key] = seq;
  }
  void Bool(const char* key, bool& field) { node_[key] = field; }
  void Text(const char* key, std::string& field, bool = false) { node_[key] = field; }
  template <class E>
  void Enum(const char* key, E& field, const std::vector<std::pair<const char*, E>>& words) {
    for (const auto& [word, value] : words) {
      if (value == field) node_[key] = word;
    }
  }
  template <std::size_t N>
  void Numbers(const char* key, std::array<double, N>& field, const char*, Rule) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (double v : field) seq.push_back(v);
    seq.SetStyle(YAML::EmitterStyle::Flow);
    node_[key] = seq;
  }
  template <class F>
  void Section(const char* key, F&& write) {
    Writer child{YAML::Node(YAML::NodeType::Map)};
    write(child);
    node_[key] = child.node_;
  }
  template <class T, class F>
  void List(const char* key, std::vector<T>& items, std::size_t, F&& write) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (T& item : items) {
      Writer child{YAML::Node(YAML::NodeType::Map)};
      write(child, item);
      seq.push_back(child.node_);
    }
    node_[key] = seq;
  }
  [[nodiscard]] const YAML::Node& node() const { return node_; }

 private:
  YAML::Node node_;
};

/// The schema: every key, its unit, its rule. Used by Reader (load) and Writer (dump) alike.
template <class V>
void Visit(V& v, Config& c) {
  v.Section("flight", [&](auto& s) {
    s.Number("altitude_m", c.flight.altitude_m, "m", Closed(kMinAltitude_m, kMaxAltitude_m));
    s.Number("true_airspeed_mps", c.flight.true_airspeed_mps, "m/s",
             Closed(kMinAirspeed_mps, kMaxAirspeed_mps));
    s.Number("sideslip_deg", c.flight.sideslip_rad, "deg", Closed(-30.0, 30.0), kDegToRad);
    s.Number("angle_of_attack_deg", c.flight.angle_of_attack_rad, "deg", Closed(-10.0, 20.0),
             kDegToRad);
  });
  v.Section("atmosphere", [&](auto& s) {
    s.Number("temperature_offset_K", c.atmosphere.temperature_offset_K, "K", Closed(-60.0, 60.0));
    s.Number("density_kg_per_m3", c.atmosphere.density_kg_per_m3, "kg/m^3", Closed(0.0, 2.0));
  });
  v.Section("hose", [&](auto& s) {
    HoseConfig& h = c.hose;
    s.Number("length_m", h.length_m, "m", {0.0, 200.0, true, false});
    s.Number("outer_diameter_m", h.outer_diameter_m, "m", {0.0, 0.5, true, false});
    s.Number("inner_diameter_m", h.inner_diameter_m, "m", {0.0, 0.5, false, false});
    s.Number("linear_density_kg_per_m", h.linear_density_kg_per_m, "kg/m", Positive());
    s.Number("axial_stiffness_N", h.axial_stiffness_N, "N", Positive());
    s.Number("bending_stiffness_N_m2", h.bending_stiffness_N_m2, "N m^2", NonNegative());
    s.Number("tangential_friction_coefficient", h.tangential_friction_coefficient, "(c_ft)",
             Closed(0.0, 1.0));
    s.Number("normal_drag_coefficient", h.normal_drag_coefficient, "(c_fn)", Closed(0.0, 5.0));
    s.Bool("reynolds_dependence", h.reynolds_dependence);
    s.Enum("root_condition", h.root_condition,
           {{"clamped", RootCondition::kClamped}, {"pinned", RootCondition::kPinned}});
    s.Section("modes", [&](auto& m) {
      m.Integer("axial", h.axial_modes, 1, kMaxModesPerDirection);
      m.Integer("lateral", h.lateral_modes, 1, kMaxModesPerDirection);
    });
    s.Enum("basis", h.normal_mode_basis, {{"eigenfunctions", false}, {"normal_modes", true}});
    s.Number("slack_tension_fraction", h.slack_tension_fraction, "(fraction)", Closed(0.0, 1.0));
    s.Section("integrator", [&](auto& m) {
      m.Text("implicit_table", h.implicit_table);
      m.Text("explicit_table", h.explicit_table);
      m.Enum("method", h.integrator_method,
             {{"arkode", ModalIntegratorMethod::kArkode},
              {"stages", ModalIntegratorMethod::kStages},
              {"held", ModalIntegratorMethod::kHeld}});
      m.Integer("remainder_points", h.remainder_points, 0, kMaxQuadraturePoints);
      m.Integer("mean_field_stations", h.mean_field_stations, 0, kMaxMeanFieldStations);
    });
    s.Section("relinearisation", [&](auto& m) {
      RelinearisationConfig& r = h.relinearisation;
      m.Bool("enabled", r.enabled);
      m.Number("airspeed_change_mps", r.airspeed_change_mps, "m/s", {0.0, 100.0, true, false});
      m.Number("gravity_direction_change_deg", r.gravity_direction_change_rad, "deg",
               {0.0, 90.0, true, false}, kDegToRad);
      m.Number("load_factor_change", r.load_factor_change, "(fraction)", {0.0, 1.0, true, false});
      m.Number("density_change", r.density_change, "(fraction)", {0.0, 1.0, true, false});
      m.Number("filter_time_s", r.filter_time_s, "s", Closed(0.0, 600.0));
      m.Number("filter_mode_periods", r.filter_mode_periods, "(periods)", Closed(0.0, 100.0));
      m.Number("release_fraction", r.release_fraction, "(fraction)", {0.0, 1.0, false, true});
      m.Number("hold_s", r.hold_s, "s", Closed(0.0, 600.0));
      m.Number("min_interval_s", r.min_interval_s, "s", Closed(0.0, 3600.0));
      m.Number("blend_s", r.blend_s, "s", Closed(0.0, 10.0));
    });
  });
  v.Section("drogue", [&](auto& s) {
    DrogueConfig& d = c.drogue;
    s.Number("mass_kg", d.mass_kg, "kg", Positive());
    s.Number("radius_m", d.radius_m, "m", {0.0, 2.0, true, false});
    s.Number("drag_coefficient", d.drag_coefficient, "(C_d)", Closed(0.0, 5.0));
    s.Number("lift_curve_slope_per_rad", d.lift_curve_slope_per_rad, "1/rad", Closed(0.0, 10.0));
    s.Number("moment_curve_slope_per_rad", d.moment_curve_slope_per_rad, "1/rad",
             Closed(-10.0, 10.0));
    s.Number("cg_offset_m", d.cg_offset_m, "m", Closed(-2.0, 2.0));
    s.Number("canopy_offset_m", d.canopy_offset_m, "m", Closed(0.0, 5.0));
    s.Numbers("inertia_kg_m2", d.inertia_kg_m2, "kg m^2", Positive());
  });
  v.Section("tanker", [&](auto& s) {
    TankerConfig& t = c.tanker;
    s.Text("type", t.type);
    s.Number("mass_kg", t.mass_kg, "kg", Positive());
    s.Number("wing_span_m", t.wing_span_m, "m", Positive());
    s.Number("mean_chord_m", t.mean_chord_m, "m", Positive());
    s.Numbers("hose_exit_m", t.hose_exit_m, "m", Closed(-100.0, 100.0));
    s.List("propellers", t.propellers, kMaxPropellers, [&](auto& p, PropellerConfig& prop) {
      p.Numbers("position_m", prop.position_m, "m", Closed(-100.0, 100.0));
      p.Number("diameter_m", prop.diameter_m, "m", {0.0, 10.0, true, false});
      p.Number("hub_radius_m", prop.hub_radius_m, "m", NonNegative());
      p.Enum("rotation", prop.rotation,
             {{"clockwise", RotationSense::kClockwise},
              {"counterclockwise", RotationSense::kCounterClockwise}});
      p.Number("shaft_power_W", prop.shaft_power_W, "W", NonNegative());
      p.Number("propulsive_efficiency", prop.propulsive_efficiency, "(eta)", Closed(0.0, 1.0));
      p.Number("thrust_N", prop.thrust_N, "N", NonNegative());
      p.Number("speed_rpm", prop.speed_rpm, "rpm", Positive());
    });
  });
  // a receiver type's probe keys, in the receiver section and in each of its other types
  const auto probe = [](auto& s, ProbeConfig& p) {
    s.Numbers("probe_tip_m", p.probe_tip_m, "m", Closed(-50.0, 50.0));
    s.Numbers("probe_axis", p.probe_axis, "(-)", Closed(-1e3, 1e3));
    s.Number("probe_tip_radius_m", p.probe_tip_radius_m, "m", {0.0, 0.5, true, false});
    s.Number("probe_shaft_radius_m", p.probe_shaft_radius_m, "m", {0.0, 0.5, true, false});
    s.Number("probe_shaft_length_m", p.probe_shaft_length_m, "m", Closed(0.0, 20.0));
  };
  v.Section("receiver", [&](auto& s) {
    ReceiverConfig& r = c.receiver;
    s.Text("type", r.type);
    probe(s, r);
    s.Text("flow_table", r.flow_table, true);
    s.List("other_types", r.other_types, kMaxOtherReceiverTypes,
           [&](auto& t, ReceiverTypeConfig& type) {
             t.Text("type", type.type);
             t.Integers("ids", type.ids, 0, std::numeric_limits<int>::max(), kMaxNodeReceivers);
             probe(t, type);
           });
  });
  v.Section("flow", [&](auto& s) {
    s.Section("tanker_wake", [&](auto& w) {
      TankerWakeConfig& tw = c.flow.tanker_wake;
      w.Bool("enabled", tw.enabled);
      w.Enum("core_model", tw.core_model,
             {{"burnham_hallock", VortexCoreModel::kBurnhamHallock},
              {"lamb_oseen", VortexCoreModel::kLambOseen}});
      w.Number("core_radius_m", tw.core_radius_m, "m", Positive());
      w.Number("spanwise_loading_factor", tw.spanwise_loading_factor, "(b0/b)",
               {0.0, 1.0, true, false});
      w.Number("lift_coefficient", tw.lift_coefficient, "(C_L)", Closed(0.0, 4.0));
      w.Number("eddy_viscosity_ratio", tw.eddy_viscosity_ratio, "(nu_t/Gamma0)", Closed(0.0, 0.01));
      w.Enum("descent", tw.descent,
             {{"mutual_induction", VortexDescentModel::kMutualInduction},
              {"fixed", VortexDescentModel::kFixed}});
      w.Number("descent_rate_mps", tw.descent_rate_mps, "m/s", Closed(-20.0, 20.0));
      w.Number("origin_x_m", tw.origin_x_m, "m", Closed(-100.0, 100.0));
      w.Number("origin_z_m", tw.origin_z_m, "m", Closed(-100.0, 100.0));
    });
    s.Section("slipstream", [&](auto& w) { w.Bool("enabled", c.flow.slipstream.enabled); });
    s.Section("receiver_bow_wave",
              [&](auto& w) { w.Bool("enabled", c.flow.receiver_bow_wave.enabled); });
    s.Section("turbulence", [&](auto& w) {
      w.Bool("enabled", c.flow.turbulence.enabled);
      w.Enum("severity", c.flow.turbulence.severity,
             {{"light", TurbulenceSeverity::kLight},
              {"moderate", TurbulenceSeverity::kModerate},
              {"severe", TurbulenceSeverity::kSevere}});
      w.Integer("seed", c.flow.turbulence.seed, 0, std::numeric_limits<int>::max());
    });
  });
  v.Section("reference", [&](auto& s) {
    ReferenceConfig& r = c.reference;
    s.Integer("segments", r.segments, 4, 255);  // kMaxReferenceSegments
    s.Number("rtol", r.rtol, "(-)", Closed(1e-12, 1e-2));
    s.Number("atol", r.atol, "m", Closed(1e-12, 1e-1));
    s.Number("internal_damping_s", r.internal_damping_s, "s", Closed(0.0, 0.1));
  });
  v.Section("docking", [&](auto& s) {
    DockingConfig& d = c.docking;
    s.Section("basket", [&](auto& b) {
      DockingBasketConfig& k = d.basket;
      b.Number("rim_radius_m", k.rim_radius_m, "m", {0.0, 5.0, true, false});
      b.Number("rim_tube_radius_m", k.rim_tube_radius_m, "m", {0.0, 0.5, true, false});
      b.Number("canopy_depth_m", k.canopy_depth_m, "m", {0.0, 5.0, true, false});
      b.Number("throat_radius_m", k.throat_radius_m, "m", {0.0, 1.0, true, false});
      b.Number("throat_depth_m", k.throat_depth_m, "m", {0.0, 2.0, true, false});
      b.Number("capture_radius_m", k.capture_radius_m, "m", Closed(0.0, 1.0));
    });
    s.Section("contact", [&](auto& b) {
      DockingContactConfig& k = d.contact;
      b.Number("rim_stiffness_N_per_m", k.rim_stiffness_N_per_m, "N/m", {0.0, 1e9, true, false});
      b.Number("canopy_stiffness_N_per_m", k.canopy_stiffness_N_per_m, "N/m",
               {0.0, 1e9, true, false});
      b.Number("coupling_stiffness_N_per_m", k.coupling_stiffness_N_per_m, "N/m",
               {0.0, 1e9, true, false});
      b.Number("restitution", k.restitution, "(-)", {0.0, 1.0, true, false});
      b.Number("restitution_speed_mps", k.restitution_speed_mps, "m/s", {0.0, 50.0, true, false});
      b.Number("friction_coefficient", k.friction_coefficient, "(mu)", Closed(0.0, 2.0));
    });
    s.Section("latch", [&](auto& b) {
      DockingLatchConfig& k = d.latch;
      b.Number("min_closure_speed_mps", k.min_closure_speed_mps, "m/s", Closed(0.0, 50.0));
      b.Number("max_closure_speed_mps", k.max_closure_speed_mps, "m/s", {0.0, 50.0, true, false});
      b.Number("disconnect_force_N", k.disconnect_force_N, "N", {0.0, 1e6, true, false});
      b.Number("breakaway_force_N", k.breakaway_force_N, "N", {0.0, 1e6, true, false});
      b.Number("breakaway_cone_deg", k.breakaway_cone_rad, "deg", {0.0, 90.0, true, true},
               kDegToRad);
    });
    s.Number("approach_radius_m", d.approach_radius_m, "m", {0.0, 100.0, true, false});
    s.Section("reel", [&](auto& b) {
      DockingReelConfig& k = d.reel;
      b.Number("set_tension_N", k.set_tension_N, "N", {0.0, 1e6, true, false});
      b.Number("response_time_s", k.response_time_s, "s", {0.0, 60.0, true, false});
      b.Number("design_stiffness_N_per_m", k.design_stiffness_N_per_m, "N/m",
               {0.0, 1e9, true, false});
      b.Number("max_take_up_rate_mps", k.max_take_up_rate_mps, "m/s", {0.0, 20.0, true, false});
      b.Number("max_pay_out_rate_mps", k.max_pay_out_rate_mps, "m/s", {0.0, 20.0, true, false});
      b.Number("travel_m", k.travel_m, "m", {0.0, 200.0, true, false});
      b.Number("slack_tension_N", k.slack_tension_N, "N", Closed(0.0, 1e6));
      b.Number("rearm_tension_N", k.rearm_tension_N, "N", {0.0, 1e6, true, false});
    });
  });
  v.Section("node", [&](auto& s) {
    NodeConfig& n = c.node;
    s.Number("rate_hz", n.rate_hz, "Hz", Closed(1.0, 10000.0));
    s.Number("publish_rate_hz", n.publish_rate_hz, "Hz", Closed(0.1, 10000.0));
    s.Enum("timing", n.timing, {{"free", TimingMode::kFree}, {"lockstep", TimingMode::kLockstep}});
    s.Section("realtime", [&](auto& r) {
      r.Bool("lock_memory", n.realtime.lock_memory);
      r.Integer("priority", n.realtime.priority, 0, 99);
      r.Integer("cpu", n.realtime.cpu, -1, 1023);
    });
    s.Integer("domain_id", n.domain_id, 0, 232);
    s.Integer("node_id", n.node_id, 0, std::numeric_limits<int>::max());
    s.Integer("hose_id", n.hose_id, 0, std::numeric_limits<int>::max());
    s.Text("qos_profile", n.qos_profile, true);
    s.Number("input_timeout_s", n.input_timeout_s, "s", Positive());
    s.Number("freeze_after_s", n.freeze_after_s, "s", Positive());
    s.Number("reel_speed_mps", n.reel_speed_mps, "m/s", Positive());
    s.Number("reel_step_m", n.reel_step_m, "m", Positive());
    s.Integer("tanker_id", n.tanker_id, 0, std::numeric_limits<int>::max());
    s.Integers("receiver_ids", n.receiver_ids, 0, std::numeric_limits<int>::max(),
               kMaxNodeReceivers);
    s.Section("security", [&](auto& d) {
      d.Bool("enabled", n.security.enabled);
      d.Text("directory", n.security.directory, true);
      d.Text("identity", n.security.identity);
    });
  });
}

/// Sets one scalar key of the structs from text by the schema's rules (SetConfigValue).
class Setter {
 public:
  /// Visits the mapping `prefix` ("" at top level, else with a trailing '.').
  Setter(std::string prefix, const std::string& target, const std::string& value,
         const std::string& origin, bool& found)
      : prefix_(std::move(prefix)),
        target_(target),
        value_(value),
        origin_(origin),
        found_(found) {}

  void Number(const char* key, double& field, const char* unit, Rule rule, double scale = 1.0) {
    if (!Is(key)) return;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(value_.c_str(), &end);
    if (value_.empty() || end != value_.c_str() + value_.size() || errno == ERANGE) {
      Fail(target_ + " = '" + value_ + "': expected a number in " + unit);
    }
    if (!std::isfinite(v)) Fail(target_ + " = " + value_ + " " + unit + ": must be finite");
    if (!schema::Satisfies(rule, v)) {
      Fail(target_ + " = " + value_ + " " + unit + ": must be " + schema::Describe(rule, unit));
    }
    field = v * scale;
    found_ = true;
  }
  void Integer(const char* key, int& field, int lo, int hi) {
    if (!Is(key)) return;
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(value_.c_str(), &end, 10);
    if (value_.empty() || end != value_.c_str() + value_.size() || errno == ERANGE) {
      Fail(target_ + " = '" + value_ + "': expected an integer");
    }
    if (v < lo || v > hi) {
      Fail(target_ + " = " + value_ + ": must be in [" + std::to_string(lo) + ", " +
           std::to_string(hi) + "]");
    }
    field = static_cast<int>(v);
    found_ = true;
  }
  void Integers(const char* key, std::vector<int>&, int, int, std::size_t) { Refuse(key, "list"); }
  void Bool(const char* key, bool& field) {
    if (!Is(key)) return;
    if (value_ != "true" && value_ != "false") {
      Fail(target_ + " = '" + value_ + "': must be true or false");
    }
    field = value_ == "true";
    found_ = true;
  }
  void Text(const char* key, std::string&, bool is_path = false) {
    Refuse(key, is_path ? "file path" : "text");
  }
  template <class E>
  void Enum(const char* key, E& field, const std::vector<std::pair<const char*, E>>& words) {
    if (!Is(key)) return;
    std::string allowed;
    for (const auto& [word, value] : words) {
      if (value_ == word) {
        field = value;
        found_ = true;
        return;
      }
      allowed += (allowed.empty() ? "" : "|") + std::string(word);
    }
    Fail(target_ + " = '" + value_ + "': must be one of " + allowed);
  }
  template <std::size_t N>
  void Numbers(const char* key, std::array<double, N>&, const char*, Rule) {
    Refuse(key, "list");
  }
  template <class F>
  void Section(const char* key, F&& visit) {
    if (Is(key)) Fail(target_ + ": is a mapping, not a single value");
    const std::string inner = prefix_ + key + ".";
    if (target_.rfind(inner, 0) != 0) return;
    Setter child(inner, target_, value_, origin_, found_);
    visit(child);
  }
  template <class T, class F>
  void List(const char* key, std::vector<T>&, std::size_t, F&&) {
    const std::string whole = prefix_ + key;
    if (target_ == whole || target_.rfind(whole + ".", 0) == 0 ||
        target_.rfind(whole + "[", 0) == 0) {
      Fail(target_ + ": a list entry cannot be set on its own");
    }
  }

 private:
  [[nodiscard]] bool Is(const char* key) const { return target_ == prefix_ + key; }
  void Refuse(const char* key, const char* what) {
    if (Is(key)) Fail(target_ + ": holds a " + std::string(what) + " and cannot be set this way");
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw ConfigError(origin_ + ": " + what);
  }

  std::string prefix_;
  const std::string& target_;
  const std::string& value_;
  const std::string& origin_;
  bool& found_;
};

/// Applies one "dotted.key=value" override to the YAML tree.
void ApplyOverride(YAML::Node& root, const std::string& assignment, Origin& origin) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set " + assignment + ": expected dotted.key=value");
  }
  const std::string dotted = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set " + dotted + ": value '" + text + "' is not valid YAML: " + e.msg);
  }
  if (value.IsNull() && !text.empty() && text != "~" && text != "null") value = text;
  std::vector<std::string> parts;
  std::stringstream ss(dotted);
  for (std::string part; std::getline(ss, part, '.');) {
    if (part.empty()) throw ConfigError("--set " + dotted + ": empty key in dotted path");
    parts.push_back(part);
  }
  // descend with fresh handles (yaml-cpp node assignment would alias, not rebind)
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node parent = chain.back();
    if (!parent.IsMap() && !parent.IsNull()) {
      throw ConfigError("--set " + dotted + ": '" + parts[i - 1] + "' is not a mapping");
    }
    YAML::Node child = parent[parts[i]];
    if (!child.IsDefined() || child.IsNull()) {
      parent[parts[i]] = YAML::Node(YAML::NodeType::Map);
      child = parent[parts[i]];
    }
    chain.push_back(child);
  }
  YAML::Node leaf_parent = chain.back();
  if (!leaf_parent.IsMap() && !leaf_parent.IsNull()) {
    throw ConfigError("--set " + dotted + ": parent of '" + parts.back() + "' is not a mapping");
  }
  leaf_parent[parts.back()] = value;
  origin.overridden.insert(dotted);
}

/// Cross-field rules of the probe and the docking section.
void ValidateDocking(const Config& c, const Origin& origin) {
  auto where = [&](const std::string& key) { return schema::WhereKey(origin, key); };
  auto fail = [&](const std::string& key, double value, const char* unit, const std::string& rule) {
    throw ConfigError(where(key) + ": " + key + " = " + FormatNumber(value) + " " + unit +
                      ": must be " + rule);
  };
  const DockingBasketConfig& b = c.docking.basket;
  // each probe against itself and against the basket; `at` is its keys' prefix
  const auto check_probe = [&](const ProbeConfig& r, const std::string& at) {
    const auto& a = r.probe_axis;
    if (!(std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]) > 1e-9)) {
      throw ConfigError(where(at + "probe_axis") + ": " + at + "probe_axis = [" +
                        FormatNumber(a[0]) + ", " + FormatNumber(a[1]) + ", " + FormatNumber(a[2]) +
                        "]: must not be the zero vector");
    }
    if (!(r.probe_shaft_radius_m <= r.probe_tip_radius_m)) {
      fail(at + "probe_shaft_radius_m", r.probe_shaft_radius_m, "m",
           "<= " + at + "probe_tip_radius_m = " + FormatNumber(r.probe_tip_radius_m) + " m");
    }
    if (!(b.throat_radius_m > r.probe_tip_radius_m)) {
      fail("docking.basket.throat_radius_m", b.throat_radius_m, "m",
           "> " + at + "probe_tip_radius_m = " + FormatNumber(r.probe_tip_radius_m) + " m");
    }
    if (!(b.capture_radius_m <= b.throat_radius_m - r.probe_tip_radius_m)) {
      fail("docking.basket.capture_radius_m", b.capture_radius_m, "m",
           "<= docking.basket.throat_radius_m - " + at + "probe_tip_radius_m = " +
               FormatNumber(b.throat_radius_m - r.probe_tip_radius_m) + " m");
    }
  };
  check_probe(c.receiver, "receiver.");
  // the other types' receivers: tracked ones, each of one type only; `at` the type's prefix, k
  // the id's index
  const auto fail_id = [&](const std::string& at, std::size_t k, int id, const std::string& rule) {
    throw ConfigError(where(at + "ids") + ": " + at + "ids[" + std::to_string(k) +
                      "] = " + std::to_string(id) + ": " + rule);
  };
  const auto fail_empty = [&](const std::string& at) {
    throw ConfigError(where(at + "ids") + ": " + at +
                      "ids is empty: must name at least one receiver");
  };
  const std::vector<ReceiverTypeConfig>& types = c.receiver.other_types;
  for (std::size_t i = 0; i < types.size(); ++i) {
    const std::string at = "receiver.other_types[" + std::to_string(i) + "].";
    check_probe(types[i], at);
    if (types[i].ids.empty()) {
      fail_empty(at);
    }
    for (std::size_t k = 0; k < types[i].ids.size(); ++k) {
      const int id = types[i].ids[k];
      const std::vector<int>& tracked = c.node.receiver_ids;
      if (std::find(tracked.begin(), tracked.end(), id) == tracked.end()) {
        fail_id(at, k, id, "must be one of node.receiver_ids");
      }
      for (std::size_t j = 0; j <= i; ++j) {
        const std::vector<int>& before = types[j].ids;
        const auto end = j == i ? before.begin() + static_cast<std::ptrdiff_t>(k) : before.end();
        if (std::find(before.begin(), end, id) != end) {
          fail_id(at, k, id,
                  "already has a type (receiver.other_types[" + std::to_string(j) + "])");
        }
      }
    }
  }
  if (!(b.throat_radius_m + b.rim_tube_radius_m < b.rim_radius_m)) {
    fail("docking.basket.rim_radius_m", b.rim_radius_m, "m",
         "> docking.basket.throat_radius_m + docking.basket.rim_tube_radius_m = " +
             FormatNumber(b.throat_radius_m + b.rim_tube_radius_m) + " m");
  }
  const DockingLatchConfig& l = c.docking.latch;
  if (!(l.max_closure_speed_mps > l.min_closure_speed_mps)) {
    fail("docking.latch.max_closure_speed_mps", l.max_closure_speed_mps, "m/s",
         "> docking.latch.min_closure_speed_mps = " + FormatNumber(l.min_closure_speed_mps) +
             " m/s");
  }
  if (!(l.breakaway_force_N > l.disconnect_force_N)) {
    fail("docking.latch.breakaway_force_N", l.breakaway_force_N, "N",
         "> docking.latch.disconnect_force_N = " + FormatNumber(l.disconnect_force_N) + " N");
  }
  if (!(c.docking.approach_radius_m > b.rim_radius_m)) {
    fail("docking.approach_radius_m", c.docking.approach_radius_m, "m",
         "> docking.basket.rim_radius_m = " + FormatNumber(b.rim_radius_m) + " m");
  }
  const DockingReelConfig& k = c.docking.reel;
  if (!(k.travel_m < c.hose.length_m)) {
    fail("docking.reel.travel_m", k.travel_m, "m",
         "< hose.length_m = " + FormatNumber(c.hose.length_m) + " m");
  }
  if (!(k.slack_tension_N < k.rearm_tension_N)) {
    fail("docking.reel.slack_tension_N", k.slack_tension_N, "N",
         "< docking.reel.rearm_tension_N = " + FormatNumber(k.rearm_tension_N) + " N");
  }
  if (!(k.rearm_tension_N <= k.set_tension_N)) {
    fail("docking.reel.rearm_tension_N", k.rearm_tension_N, "N",
         "<= docking.reel.set_tension_N = " + FormatNumber(k.set_tension_N) + " N");
  }
}

/// An identity names files in the security folder: a short lower-case word, no path.
bool IsIdentityName(const std::string& name) {
  constexpr std::size_t kMaxIdentityChars = 32;
  if (name.empty() || name.size() > kMaxIdentityChars) return false;
  if (!(name[0] >= 'a' && name[0] <= 'z')) return false;
  for (const char ch : name) {
    if (!((ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_')) return false;
  }
  return true;
}

/// Rules of node.security: a folder when enabled, an identity that is a plain word.
void ValidateSecurity(const SecurityConfig& s, const Origin& origin) {
  if (!s.identity.empty() && !IsIdentityName(s.identity)) {
    throw ConfigError(schema::WhereKey(origin, "node.security.identity") +
                      ": node.security.identity = '" + s.identity +
                      "': must be a word of a-z, 0-9 and _ starting with a letter, at most 32 "
                      "characters (it names <identity>_cert.pem in node.security.directory)");
  }
  if (s.enabled && s.directory.empty()) {
    throw ConfigError(schema::WhereKey(origin, "node.security.directory") +
                      ": node.security.enabled is true but node.security.directory is empty");
  }
}

/// Cross-field rules, run after every key has been read.
void ValidateCrossFields(const Config& c, const Origin& origin) {
  auto where = [&](const std::string& key) { return schema::WhereKey(origin, key); };
  const HoseConfig& h = c.hose;
  if (!(h.inner_diameter_m < h.outer_diameter_m)) {
    throw ConfigError(where("hose.inner_diameter_m") +
                      ": hose.inner_diameter_m = " + FormatNumber(h.inner_diameter_m) +
                      " m: must be < hose.outer_diameter_m = " + FormatNumber(h.outer_diameter_m) +
                      " m");
  }
  if (!(h.outer_diameter_m < h.length_m)) {
    throw ConfigError(where("hose.outer_diameter_m") +
                      ": hose.outer_diameter_m = " + FormatNumber(h.outer_diameter_m) +
                      " m: must be < hose.length_m = " + FormatNumber(h.length_m) +
                      " m (a slender hose, seed §2.3)");
  }
  // the basket trims only against a restoring moment: its aerodynamic pitch stiffness
  // -1/2 rho V^2 pi R^3 C_Malpha must be positive (core/drogue/drogue_aero.hpp)
  if (!(c.drogue.moment_curve_slope_per_rad < 0.0)) {
    throw ConfigError(where("drogue.moment_curve_slope_per_rad") +
                      ": drogue.moment_curve_slope_per_rad = " +
                      FormatNumber(c.drogue.moment_curve_slope_per_rad) +
                      " 1/rad: must be < 0: without a restoring moment about the coupling point "
                      "the basket has no trim attitude (seed §2.3: -0.174 1/rad)");
  }
  const NodeConfig& n = c.node;
  const double ratio = n.rate_hz / n.publish_rate_hz;
  if (n.publish_rate_hz > n.rate_hz || std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
    throw ConfigError(where("node.publish_rate_hz") +
                      ": node.publish_rate_hz = " + FormatNumber(n.publish_rate_hz) +
                      " Hz: must divide node.rate_hz = " + FormatNumber(n.rate_hz) +
                      " Hz by a whole number");
  }
  if (!(n.freeze_after_s >= n.input_timeout_s)) {
    throw ConfigError(
        where("node.freeze_after_s") + ": node.freeze_after_s = " + FormatNumber(n.freeze_after_s) +
        " s: must be >= node.input_timeout_s = " + FormatNumber(n.input_timeout_s) + " s");
  }
  for (std::size_t i = 0; i < n.receiver_ids.size(); ++i) {
    const std::string key = "node.receiver_ids[" + std::to_string(i) + "]";
    if (n.receiver_ids[i] == n.tanker_id) {
      throw ConfigError(where("node.receiver_ids") + ": " + key + " = " +
                        std::to_string(n.receiver_ids[i]) + ": must differ from node.tanker_id");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (n.receiver_ids[j] == n.receiver_ids[i]) {
        throw ConfigError(where("node.receiver_ids") + ": " + key + " = " +
                          std::to_string(n.receiver_ids[i]) + ": appears twice");
      }
    }
  }
  for (std::size_t i = 0; i < c.tanker.propellers.size(); ++i) {
    const PropellerConfig& p = c.tanker.propellers[i];
    const std::string key = "tanker.propellers[" + std::to_string(i) + "].hub_radius_m";
    if (!(p.hub_radius_m < 0.5 * p.diameter_m)) {
      throw ConfigError(where(key) + ": " + key + " = " + FormatNumber(p.hub_radius_m) +
                        " m: must be < half the diameter = " + FormatNumber(0.5 * p.diameter_m) +
                        " m");
    }
    if (p.thrust_N == 0.0 && (p.shaft_power_W == 0.0 || p.propulsive_efficiency == 0.0) &&
        c.flow.slipstream.enabled) {
      const std::string k = "tanker.propellers[" + std::to_string(i) + "].shaft_power_W";
      throw ConfigError(where(k) + ": propeller " + std::to_string(i) +
                        " has neither thrust_N nor shaft_power_W with propulsive_efficiency > 0,"
                        " and flow.slipstream.enabled is true");
    }
  }
  if (const std::string why = CheckTableNames(h.implicit_table, h.explicit_table); !why.empty()) {
    throw ConfigError(where("hose.integrator.implicit_table") + ": hose.integrator: " + why);
  }
  // the smallest rule the modal model accepts (core/hose/modal_model.cpp clamps to it)
  constexpr int kMinRemainderPoints = 8;
  if (h.remainder_points != 0 && h.remainder_points < kMinRemainderPoints) {
    throw ConfigError(
        where("hose.integrator.remainder_points") +
        ": hose.integrator.remainder_points = " + std::to_string(h.remainder_points) +
        ": must be 0 (the model's rule) or >= " + std::to_string(kMinRemainderPoints));
  }
  // a polynomial through fewer than 3 stations cannot follow the field's curvature
  constexpr int kMinMeanFieldStations = 3;
  if (h.mean_field_stations != 0 && h.mean_field_stations < kMinMeanFieldStations) {
    throw ConfigError(
        where("hose.integrator.mean_field_stations") +
        ": hose.integrator.mean_field_stations = " + std::to_string(h.mean_field_stations) +
        ": must be 0 (every point) or >= " + std::to_string(kMinMeanFieldStations));
  }
  ValidateDocking(c, origin);
  ValidateSecurity(n.security, origin);
  if (c.flow.receiver_bow_wave.enabled && c.receiver.flow_table.empty()) {
    throw ConfigError(where("flow.receiver_bow_wave.enabled") +
                      ": flow.receiver_bow_wave.enabled is true but receiver.flow_table is empty");
  }
}

Config Parse(YAML::Node root, Origin origin, const std::vector<std::string>& overrides) {
  if (root.IsNull() || !root.IsDefined()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap())
    throw ConfigError(origin.file + ": expected a mapping of sections at top level");
  for (const std::string& o : overrides) ApplyOverride(root, o, origin);
  Config config;
  config.source = origin.file;
  Reader top(root, "", &origin);
  Visit(top, config);
  top.Finish();
  ValidateCrossFields(config, origin);
  return config;
}

}  // namespace

namespace {

/// Parses and validates configuration text; a file (`require_keys`) must have keys.
Config LoadText(const std::string& yaml_text, const std::string& origin_name,
                const std::vector<std::string>& overrides, bool require_keys) {
  Origin origin;
  origin.file = origin_name;
  const YAML::Node root = schema::LoadYaml(yaml_text, origin, require_keys);
  try {
    return Parse(root, origin, overrides);
  } catch (const YAML::Exception& e) {
    throw ConfigError(origin_name + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

}  // namespace

Config LoadConfigFromString(const std::string& yaml_text, const std::string& origin_name,
                            const std::vector<std::string>& overrides) {
  return LoadText(yaml_text, origin_name, overrides, false);
}

Config LoadConfig(const std::string& path, const std::vector<std::string>& overrides) {
  std::string text;
  try {
    text = ReadInputFile(path, "configuration file", kMaxYamlFileBytes);
  } catch (const InputError& e) {
    throw ConfigError(e.what());
  }
  return LoadText(text, path, overrides, true);
}

void SetConfigValue(Config& config, const std::string& dotted, const std::string& value,
                    const std::string& origin) {
  Config changed = config;
  bool found = false;
  Setter setter("", dotted, value, origin, found);
  Visit(setter, changed);
  if (!found) throw ConfigError(origin + ": " + dotted + ": no such key");
  Origin where;
  where.file = origin;
  where.overridden.insert(dotted);
  ValidateCrossFields(changed, where);
  config = std::move(changed);
}

std::string ConfigToYaml(const Config& config) {
  Config copy = config;
  Writer w{YAML::Node(YAML::NodeType::Map)};
  Visit(w, copy);
  YAML::Emitter out;
  out.SetDoublePrecision(15);
  out << w.node();
  return std::string(out.c_str()) + "\n";
}

}  // namespace aar
