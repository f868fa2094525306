#include "core/config/scenario_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "core/common/units.hpp"
#include "core/config/input_file.hpp"
#include "core/config/trajectory_file.hpp"
#include "core/config/yaml_reader.hpp"

namespace aar {
namespace {

using schema::Closed;
using schema::Origin;
using schema::Reader;

/// The keys a trajectory table replaces: the start state and the segments.
constexpr std::array<const char*, 5> kReplacedByTrajectory = {
    "start_position_m", "heading_deg", "true_airspeed_mps", "alpha_deg", "segments"};

/// tanker.trajectory_file: the table (a path relative to the scenario file), loaded and fitted;
/// the start state is taken from its first row. A table error names the table's own file and
/// line, then where the scenario refers to it.
void ReadTrajectoryKey(Reader& t, const Origin& origin, Scenario& sc) {
  for (const char* key : kReplacedByTrajectory) {
    if (t.Has(key)) {
      t.Fail(t.WhereIs(key), t.Key(key) +
                                 ": not allowed with tanker.trajectory_file (the table gives the "
                                 "tanker's whole path and attitude)");
    }
  }
  std::string path;
  t.Text("trajectory_file", path, true);
  try {
    sc.trajectory = LoadTrajectory(path);
  } catch (const InputError& e) {
    schema::Raise(origin, std::string(e.what()) + " (tanker.trajectory_file, " +
                              t.WhereIs("trajectory_file") + ")");
  }
  const TrajectoryPose start = TrajectoryPoseAt(sc.trajectory, 0.0);
  sc.tanker_start_W = start.p_W;
  sc.tanker_heading_rad = std::atan2(start.v_W.y(), start.v_W.x());
  sc.tanker_airspeed_mps = start.v_W.norm();
  const Vec3 v_T = start.q_WT.conjugate() * start.v_W;
  sc.tanker_alpha_rad = std::atan2(v_T.z(), v_T.x());
}

Scenario Parse(const YAML::Node& root_in, Origin origin) {
  YAML::Node root = root_in;
  if (root.IsNull() || !root.IsDefined()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) {
    schema::Raise(origin, origin.file + ": expected a mapping of keys at top level");
  }
  Scenario sc;
  sc.source = origin.file;
  Reader top(root, "", &origin);
  top.Text("description", sc.description);
  top.Number("duration_s", sc.duration_s, "s", {0.0, kMaxScenarioDuration_s, true, false});
  top.Texts("config_overrides", sc.config_overrides);
  top.Section("tanker", [&](Reader& t) {
    int id = static_cast<int>(sc.tanker_id);
    t.Integer("id", id, 1, std::numeric_limits<int>::max());
    sc.tanker_id = static_cast<std::uint32_t>(id);
    std::array<double, 3> start = {sc.tanker_start_W.x(), sc.tanker_start_W.y(),
                                   sc.tanker_start_W.z()};
    t.Numbers("start_position_m", start, "m", Closed(-1.0e6, 1.0e6));
    sc.tanker_start_W = Vec3(start[0], start[1], start[2]);
    t.Number("heading_deg", sc.tanker_heading_rad, "deg", Closed(-360.0, 360.0), kDegToRad);
    t.Number("true_airspeed_mps", sc.tanker_airspeed_mps, "m/s", Closed(20.0, 340.0));
    t.Number("alpha_deg", sc.tanker_alpha_rad, "deg", Closed(-10.0, 20.0), kDegToRad);
    if (t.Has("trajectory_file")) ReadTrajectoryKey(t, origin, sc);
    t.List("segments", sc.segments, kMaxScenarioSegments, [&](Reader& s, TankerSegment& seg) {
      s.Require("kind", "straight|turn|speed_change|vertical_gust|heave|sway|lateral_offset");
      s.Enum("kind", seg.kind,
             {{"straight", TankerSegment::Kind::kStraight},
              {"turn", TankerSegment::Kind::kTurn},
              {"speed_change", TankerSegment::Kind::kSpeedChange},
              {"vertical_gust", TankerSegment::Kind::kVerticalGust},
              {"heave", TankerSegment::Kind::kHeave},
              {"sway", TankerSegment::Kind::kSway},
              {"lateral_offset", TankerSegment::Kind::kLateralOffset}});
      s.Require("duration_s", "a number in s");
      s.Number("duration_s", seg.duration_s, "s", {0.0, kMaxScenarioDuration_s, true, false});
      switch (seg.kind) {
        case TankerSegment::Kind::kTurn:
          s.Require("bank_deg", "a number in deg");
          s.Number("bank_deg", seg.bank_rad, "deg", Closed(-60.0, 60.0), kDegToRad);
          s.Require("roll_rate_deg_per_s", "a number in deg/s");
          s.Number("roll_rate_deg_per_s", seg.roll_rate_radps, "deg/s", {0.0, 90.0, true, false},
                   kDegToRad);
          s.Number("roll_acceleration_deg_per_s2", seg.roll_accel_radps2, "deg/s^2",
                   schema::Positive(), kDegToRad);
          break;
        case TankerSegment::Kind::kSpeedChange:
          s.Require("target_airspeed_mps", "a number in m/s");
          s.Number("target_airspeed_mps", seg.target_airspeed_mps, "m/s", Closed(20.0, 340.0));
          break;
        case TankerSegment::Kind::kVerticalGust:
          s.Require("gust_amplitude_m", "a number in m");
          s.Number("gust_amplitude_m", seg.gust_amplitude_m, "m", Closed(-50.0, 50.0));
          s.Require("gust_period_s", "a number in s");
          s.Number("gust_period_s", seg.gust_period_s, "s", {0.0, 600.0, true, false});
          break;
        case TankerSegment::Kind::kHeave:
        case TankerSegment::Kind::kSway:
          s.Require("amplitude_m", "a number in m");
          s.Number("amplitude_m", seg.amplitude_m, "m", Closed(-50.0, 50.0));
          s.Require("frequency_hz", "a number in Hz");
          s.Number("frequency_hz", seg.frequency_hz, "Hz", {0.0, 10.0, true, false});
          s.Require("cycles", "a whole number");
          s.Integer("cycles", seg.cycles, 1, 1000000);
          s.Number("ramp_cycles", seg.ramp_cycles, "cycles", schema::Positive());
          break;
        case TankerSegment::Kind::kLateralOffset:
          s.Require("offset_m", "a number in m");
          s.Number("offset_m", seg.offset_m, "m", Closed(-50.0, 50.0));
          s.Require("ramp_s", "a number in s");
          s.Number("ramp_s", seg.ramp_s, "s", {0.0, kMaxScenarioDuration_s, true, false});
          break;
        case TankerSegment::Kind::kStraight:
          break;
      }
    });
  });
  // a trajectory without duration_s runs for the table's span
  if (!sc.trajectory.empty() && !top.Has("duration_s")) {
    sc.duration_s = std::min(sc.trajectory.span_s(), kMaxScenarioDuration_s);
  }
  sc.receiver.present = top.Has("receiver");
  top.Section("receiver", [&](Reader& r) {
    int id = static_cast<int>(sc.receiver.id);
    r.Integer("id", id, 1, std::numeric_limits<int>::max());
    sc.receiver.id = static_cast<std::uint32_t>(id);
    if (sc.receiver.present) r.Require("waypoints", "a list of {time_s, probe_tld_m}");
    struct Waypoint {
      double time_s = 0.0;
      std::array<double, 3> tld{};
    };
    std::vector<Waypoint> points;
    r.List("waypoints", points, kMaxScenarioWaypoints, [&](Reader& w, Waypoint& p) {
      w.Require("time_s", "a number in s");
      w.Number("time_s", p.time_s, "s", Closed(0.0, kMaxScenarioDuration_s));
      w.Require("probe_tld_m", "a list of 3 numbers in m: trail, lateral, drop");
      w.Numbers("probe_tld_m", p.tld, "m", Closed(-200.0, 200.0));
    });
    for (const Waypoint& p : points) {
      sc.receiver.time_s.push_back(p.time_s);
      sc.receiver.probe_tld_m.emplace_back(p.tld[0], p.tld[1], p.tld[2]);
    }
  });
  top.Finish();
  try {
    CheckScenario(sc);
  } catch (const ScenarioError& e) {
    schema::Raise(origin, schema::WhereKey(origin, e.key()) + ": " + e.what());
  }
  PrepareScenario(sc);
  return sc;
}

/// Parses, validates and prepares scenario text; a file (`require_keys`) must have keys.
Scenario LoadText(const std::string& yaml_text, const std::string& origin_name, bool require_keys) {
  Origin origin;
  origin.file = origin_name;
  origin.error = schema::ErrorKind::kInput;
  const YAML::Node root = schema::LoadYaml(yaml_text, origin, require_keys);
  try {
    return Parse(root, origin);
  } catch (const YAML::Exception& e) {
    throw InputError(origin_name + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

}  // namespace

Scenario LoadScenarioFromString(const std::string& yaml_text, const std::string& origin_name) {
  return LoadText(yaml_text, origin_name, false);
}

Scenario LoadScenario(const std::string& path) {
  return LoadText(ReadInputFile(path, "scenario file", kMaxYamlFileBytes), path, true);
}

ScenarioGeometry ScenarioGeometryFromConfig(const Config& config) {
  ScenarioGeometry g;
  g.exit_T = Vec3(config.tanker.hose_exit_m[0], config.tanker.hose_exit_m[1],
                  config.tanker.hose_exit_m[2]);
  const auto tip = [](const ProbeConfig& p) {
    return Vec3(p.probe_tip_m[0], p.probe_tip_m[1], p.probe_tip_m[2]);
  };
  g.probe_tip_R = tip(config.receiver);
  std::size_t typed = 0;
  for (const ReceiverTypeConfig& type : config.receiver.other_types) {
    for (const int id : type.ids) {
      if (typed == g.typed_ids.size()) break;  // at most node.receiver_ids: validated
      g.typed_ids[typed] = static_cast<std::uint32_t>(id);
      g.typed_tips_R[typed] = tip(type);
      ++typed;
    }
  }
  return g;
}

Config LoadConfigForScenario(const std::string& config_path, const Scenario& scenario,
                             const std::vector<std::string>& sets) {
  std::vector<std::string> all = scenario.config_overrides;
  all.insert(all.end(), sets.begin(), sets.end());
  return LoadConfig(config_path, all);
}

}  // namespace aar
