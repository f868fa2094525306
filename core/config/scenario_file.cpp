#include "core/config/scenario_file.hpp"

#include <array>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>

#include "core/common/units.hpp"
#include "core/config/yaml_reader.hpp"

namespace aar {
namespace {

using schema::Closed;
using schema::Origin;
using schema::Reader;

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
    t.List("segments", sc.segments, kMaxScenarioSegments, [&](Reader& s, TankerSegment& seg) {
      s.Require("kind", "straight|turn|speed_change|vertical_gust");
      s.Enum("kind", seg.kind,
             {{"straight", TankerSegment::Kind::kStraight},
              {"turn", TankerSegment::Kind::kTurn},
              {"speed_change", TankerSegment::Kind::kSpeedChange},
              {"vertical_gust", TankerSegment::Kind::kVerticalGust}});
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
        case TankerSegment::Kind::kStraight:
          break;
      }
    });
  });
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

}  // namespace

Scenario LoadScenarioFromString(const std::string& yaml_text, const std::string& origin_name) {
  Origin origin;
  origin.file = origin_name;
  origin.error = schema::ErrorKind::kInput;
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(origin_name + ":" + std::to_string(e.mark.line + 1) +
                     ": YAML syntax error: " + e.msg);
  }
  return Parse(root, origin);
}

Scenario LoadScenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open scenario file");
  std::stringstream text;
  text << in.rdbuf();
  return LoadScenarioFromString(text.str(), path);
}

ScenarioGeometry ScenarioGeometryFromConfig(const Config& config) {
  ScenarioGeometry g;
  g.exit_T = Vec3(config.tanker.hose_exit_m[0], config.tanker.hose_exit_m[1],
                  config.tanker.hose_exit_m[2]);
  g.probe_tip_R = Vec3(config.receiver.probe_tip_m[0], config.receiver.probe_tip_m[1],
                       config.receiver.probe_tip_m[2]);
  return g;
}

Config LoadConfigForScenario(const std::string& config_path, const Scenario& scenario,
                             const std::vector<std::string>& sets) {
  std::vector<std::string> all = scenario.config_overrides;
  all.insert(all.end(), sets.begin(), sets.end());
  return LoadConfig(config_path, all);
}

}  // namespace aar
