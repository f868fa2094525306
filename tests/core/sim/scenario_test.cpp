#include "core/sim/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/app/program.hpp"
#include "core/common/units.hpp"
#include "core/config/scenario_file.hpp"
#include "tests/support/alloc_counter.hpp"
#include "tests/support/test_config.hpp"

namespace aar {
namespace {

const std::string kScenarioDir = std::string(AAR_SOURCE_DIR) + "/config/scenarios";
const std::string kDefaultConfig = test::TestConfigPath();
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kG = kStandardGravity;

/// Expects LoadScenarioFromString to throw an InputError of one line containing every fragment.
void ExpectRejected(const std::string& yaml, const std::vector<std::string>& fragments) {
  try {
    LoadScenarioFromString(yaml, "s.yaml");
    ADD_FAILURE() << "accepted:\n" << yaml;
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
    for (const auto& f : fragments) {
      EXPECT_NE(message.find(f), std::string::npos) << "'" << f << "' not in: " << message;
    }
  }
}

/// A scenario with one segment after a straight second, as YAML.
std::string WithSegment(const std::string& segment) {
  return "duration_s: 30\ntanker:\n  segments:\n    - {kind: straight, duration_s: 1}\n    - " +
         segment + "\n";
}

/// A scenario with the given receiver waypoints (YAML flow list items), as YAML.
std::string WithWaypoints(const std::string& items) { return "receiver:\n  waypoints:\n" + items; }

/// Heading of the horizontal velocity [rad].
double TrackHeading(const AircraftKinematics& k) { return std::atan2(k.v_WB.y(), k.v_WB.x()); }

/// Angular velocity in B from the attitude at t -/+ h: 2 vec(q(t-h)^* q(t+h)) / (2h), second
/// order in h [rad/s].
Vec3 RateFromAttitude(const Quat& before, const Quat& after, double h) {
  const Quat dq = before.conjugate() * after;
  const Eigen::AngleAxisd aa(dq);
  return aa.axis() * aa.angle() / (2.0 * h);
}

/// The hose exit and frame A of a straight-flying tanker with no bank (A = R_z(psi_body)).
struct ExitFrame {
  Vec3 p_WH;
  Mat3 R_WA;
};
ExitFrame ExitAndFrameA(const AircraftKinematics& tanker, const Config& config) {
  const Mat3 R = tanker.q_WB.toRotationMatrix();
  const Vec3 e(config.tanker.hose_exit_m[0], config.tanker.hose_exit_m[1],
               config.tanker.hose_exit_m[2]);
  const Vec3 x_body = R.col(0);
  const double heading = std::atan2(x_body.y(), x_body.x());
  return {tanker.p_WB + R * e, Eigen::AngleAxisd(heading, Vec3::UnitZ()).toRotationMatrix()};
}

/// Probe tip of the receiver in (trail, lateral, drop) from the hose exit [m].
Vec3 ProbeTld(const SimInputs& in, const Config& config) {
  const Vec3 b(config.receiver.probe_tip_m[0], config.receiver.probe_tip_m[1],
               config.receiver.probe_tip_m[2]);
  const Vec3 p_WP = in.receiver.p_WB + in.receiver.q_WB.toRotationMatrix() * b;
  const ExitFrame f = ExitAndFrameA(in.tanker, config);
  return TrailLateralDrop(f.R_WA.transpose() * (p_WP - f.p_WH));
}

// ---------------------------------------------------------------------------------------------
// rejection rules: each names the file and line, the key, the value and its unit

TEST(ScenarioRejects, BadYamlSyntax) { ExpectRejected("tanker: [1, 2", {"s.yaml", "YAML syntax"}); }

TEST(ScenarioRejects, TopLevelNotAMapping) { ExpectRejected("- 1\n- 2", {"s.yaml", "mapping"}); }

TEST(ScenarioRejects, UnknownTopLevelKey) {
  ExpectRejected("duration_s: 10\nspeed: 3", {"s.yaml:2", "unknown key 'speed'"});
}

TEST(ScenarioRejects, UnknownTankerKey) {
  ExpectRejected("tanker:\n  mach: 0.3", {"s.yaml:2", "unknown key 'tanker.mach'"});
}

TEST(ScenarioRejects, KeyOfAnotherSegmentKind) {
  ExpectRejected(WithSegment("{kind: straight, duration_s: 2, bank_deg: 10}"),
                 {"s.yaml:5", "unknown key 'tanker.segments[1].bank_deg'"});
}

TEST(ScenarioRejects, SegmentWithoutKind) {
  ExpectRejected(WithSegment("{duration_s: 2}"),
                 {"s.yaml:5", "missing key 'tanker.segments[1].kind'", "straight|turn"});
}

TEST(ScenarioRejects, UnknownSegmentKind) {
  ExpectRejected(WithSegment("{kind: loop, duration_s: 2}"),
                 {"s.yaml:5", "tanker.segments[1].kind = 'loop'", "must be one of"});
}

TEST(ScenarioRejects, SegmentWithoutDuration) {
  ExpectRejected(WithSegment("{kind: straight}"),
                 {"s.yaml:5", "missing key 'tanker.segments[1].duration_s'", "in s"});
}

TEST(ScenarioRejects, SegmentDurationNotPositive) {
  ExpectRejected(WithSegment("{kind: straight, duration_s: 0}"),
                 {"s.yaml:5", "tanker.segments[1].duration_s = 0 s", "must be in (0, 86400] s"});
}

TEST(ScenarioRejects, ScenarioDurationNotPositive) {
  ExpectRejected("duration_s: -1", {"s.yaml:1", "duration_s = -1 s", "must be in (0, 86400] s"});
}

TEST(ScenarioRejects, NotFinite) {
  ExpectRejected("tanker: {true_airspeed_mps: .inf}",
                 {"s.yaml:1", "tanker.true_airspeed_mps = .inf m/s", "must be finite"});
}

TEST(ScenarioRejects, NotANumber) {
  ExpectRejected("tanker: {heading_deg: north}",
                 {"s.yaml:1", "tanker.heading_deg", "expected a number in deg", "'north'"});
}

TEST(ScenarioRejects, AirspeedOutOfRange) {
  ExpectRejected("tanker: {true_airspeed_mps: 10}",
                 {"s.yaml:1", "tanker.true_airspeed_mps = 10 m/s", "must be in [20, 340] m/s"});
}

TEST(ScenarioRejects, AlphaOutOfRange) {
  ExpectRejected("tanker: {alpha_deg: 30}",
                 {"s.yaml:1", "tanker.alpha_deg = 30 deg", "must be in [-10, 20] deg"});
}

TEST(ScenarioRejects, StartAltitudeOutOfRange) {
  ExpectRejected("tanker:\n  start_position_m: [0, 0, -30000]",
                 {"s.yaml:2", "tanker.start_position_m[2] = -30000 m", "[-20000, 500] m"});
}

TEST(ScenarioRejects, StartPositionOfWrongLength) {
  ExpectRejected("tanker: {start_position_m: [0, 0]}",
                 {"s.yaml:1", "tanker.start_position_m", "a list of 3 numbers in m"});
}

TEST(ScenarioRejects, TurnWithoutRollRate) {
  ExpectRejected(WithSegment("{kind: turn, duration_s: 20, bank_deg: 15}"),
                 {"s.yaml:5", "missing key 'tanker.segments[1].roll_rate_deg_per_s'", "deg/s"});
}

TEST(ScenarioRejects, TurnRollRateNotPositive) {
  ExpectRejected(
      WithSegment("{kind: turn, duration_s: 20, bank_deg: 15, roll_rate_deg_per_s: 0}"),
      {"s.yaml:5", "tanker.segments[1].roll_rate_deg_per_s = 0 deg/s", "must be in (0, 90] deg/s"});
}

TEST(ScenarioRejects, TurnBankZero) {
  ExpectRejected(WithSegment("{kind: turn, duration_s: 20, bank_deg: 0, roll_rate_deg_per_s: 5}"),
                 {"s.yaml:5", "tanker.segments[1].bank_deg = 0 deg", "must be non-zero"});
}

TEST(ScenarioRejects, TurnBankTooSteep) {
  ExpectRejected(WithSegment("{kind: turn, duration_s: 20, bank_deg: 70, roll_rate_deg_per_s: 5}"),
                 {"s.yaml:5", "tanker.segments[1].bank_deg = 70 deg", "must be in [-60, 60] deg"});
}

TEST(ScenarioRejects, TurnTooShortToRollInAndOut) {
  ExpectRejected(
      WithSegment("{kind: turn, duration_s: 5, bank_deg: 15, roll_rate_deg_per_s: 5}"),
      {"s.yaml:5", "tanker.segments[1].duration_s = 5 s", "roll-in and roll-out time", "= 6 s"});
}

TEST(ScenarioRejects, TurnRollAccelerationNotPositive) {
  ExpectRejected(WithSegment("{kind: turn, duration_s: 20, bank_deg: 15, roll_rate_deg_per_s: 5, "
                             "roll_acceleration_deg_per_s2: 0}"),
                 {"s.yaml:5", "tanker.segments[1].roll_acceleration_deg_per_s2 = 0 deg/s^2",
                  "must be > 0 deg/s^2"});
  ExpectRejected(WithSegment("{kind: turn, duration_s: 20, bank_deg: 15, roll_rate_deg_per_s: 5, "
                             "roll_acceleration_deg_per_s2: -3}"),
                 {"s.yaml:5", "roll_acceleration_deg_per_s2 = -3 deg/s^2", "must be > 0 deg/s^2"});
}

TEST(ScenarioRejects, TurnRollAccelerationNotFinite) {
  ExpectRejected(WithSegment("{kind: turn, duration_s: 20, bank_deg: 15, roll_rate_deg_per_s: 5, "
                             "roll_acceleration_deg_per_s2: .inf}"),
                 {"s.yaml:5", "roll_acceleration_deg_per_s2 = .inf deg/s^2", "must be finite"});
}

TEST(ScenarioRejects, RampedTurnTooShortToRollInAndOut) {
  // trapezoid: 2 (15 / 5 + 5 / 10) = 7 s
  ExpectRejected(WithSegment("{kind: turn, duration_s: 6.5, bank_deg: 15, roll_rate_deg_per_s: 5, "
                             "roll_acceleration_deg_per_s2: 10}"),
                 {"s.yaml:5", "tanker.segments[1].duration_s = 6.5 s",
                  "2 (|bank_deg| / roll_rate_deg_per_s + roll_rate_deg_per_s / "
                  "roll_acceleration_deg_per_s2) = 7 s"});
  // triangle (5^2 / 10 = 2.5 deg > 1 deg): 4 sqrt(1 / 10) = 1.265 s
  ExpectRejected(WithSegment("{kind: turn, duration_s: 1.2, bank_deg: 1, roll_rate_deg_per_s: 5, "
                             "roll_acceleration_deg_per_s2: 10}"),
                 {"s.yaml:5", "tanker.segments[1].duration_s = 1.2 s",
                  "4 sqrt(|bank_deg| / roll_acceleration_deg_per_s2) = 1.264911064 s"});
}

TEST(ScenarioRejects, EditedRollAccelerationIsCheckedByPrepare) {
  Scenario sc = LoadScenario(kScenarioDir + "/turn15.yaml");
  sc.segments[1].roll_accel_radps2 = -1.0;
  EXPECT_THROW(PrepareScenario(sc), InputError);
  sc.segments[1].roll_accel_radps2 = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(PrepareScenario(sc), InputError);
}

TEST(ScenarioRejects, SpeedChangeTargetOutOfRange) {
  ExpectRejected(WithSegment("{kind: speed_change, duration_s: 20, target_airspeed_mps: 400}"),
                 {"s.yaml:5", "tanker.segments[1].target_airspeed_mps = 400 m/s", "[20, 340] m/s"});
}

TEST(ScenarioRejects, SpeedChangeTooFast) {
  ExpectRejected(
      WithSegment("{kind: speed_change, duration_s: 2, target_airspeed_mps: 120}"),
      {"s.yaml:5", "tanker.segments[1].duration_s = 2 s", "takes 5 m/s^2", "must be <= 3 m/s^2"});
}

TEST(ScenarioRejects, GustPeriodLongerThanSegment) {
  ExpectRejected(
      WithSegment("{kind: vertical_gust, duration_s: 2, gust_amplitude_m: 0.1, gust_period_s: 3}"),
      {"s.yaml:5", "tanker.segments[1].gust_period_s = 3 s", "<= duration_s = 2 s"});
}

TEST(ScenarioRejects, GustPeriodNotPositive) {
  ExpectRejected(
      WithSegment("{kind: vertical_gust, duration_s: 2, gust_amplitude_m: 0.1, gust_period_s: 0}"),
      {"s.yaml:5", "tanker.segments[1].gust_period_s = 0 s", "must be in (0, 600] s"});
}

TEST(ScenarioRejects, GustTooViolent) {
  ExpectRejected(
      WithSegment("{kind: vertical_gust, duration_s: 5, gust_amplitude_m: 2, gust_period_s: 1}"),
      {"s.yaml:5", "tanker.segments[1].gust_period_s = 1 s", "m/s^2", "(1 g)"});
}

TEST(ScenarioRejects, HeaveWithoutFrequency) {
  ExpectRejected(WithSegment("{kind: heave, duration_s: 10, amplitude_m: 0.5, cycles: 3}"),
                 {"s.yaml:5", "missing key 'tanker.segments[1].frequency_hz'"});
}

TEST(ScenarioRejects, HeaveFrequencyOutOfRange) {
  ExpectRejected(
      WithSegment("{kind: heave, duration_s: 10, amplitude_m: 0.01, frequency_hz: 20, cycles: 3}"),
      {"s.yaml:5", "frequency_hz", "20", "Hz"});
}

TEST(ScenarioRejects, SwayCyclesLongerThanTheSegment) {
  ExpectRejected(
      WithSegment("{kind: sway, duration_s: 10, amplitude_m: 0.5, frequency_hz: 0.3, cycles: 6}"),
      {"s.yaml:5", "tanker.segments[1].duration_s = 10 s", "cycles / frequency_hz = 20 s"});
}

TEST(ScenarioRejects, SwayRampOverlappingItsFall) {
  ExpectRejected(WithSegment("{kind: sway, duration_s: 10, amplitude_m: 0.5, frequency_hz: 1, "
                             "cycles: 4, ramp_cycles: 3}"),
                 {"s.yaml:5", "tanker.segments[1].ramp_cycles = 3", "<= cycles / 2 = 2"});
}

TEST(ScenarioRejects, HeaveTooViolent) {
  // 0.5 m at 1 Hz: A w^2 = 19.7 m/s^2 above 1.5 g
  ExpectRejected(
      WithSegment("{kind: heave, duration_s: 10, amplitude_m: 0.5, frequency_hz: 1, cycles: 5}"),
      {"s.yaml:5", "tanker.segments[1].amplitude_m = 0.5 m", "m/s^2", "(1.5 g)"});
}

TEST(ScenarioRejects, LateralOffsetRampLongerThanTheSegment) {
  ExpectRejected(WithSegment("{kind: lateral_offset, duration_s: 5, offset_m: 2, ramp_s: 6}"),
                 {"s.yaml:5", "tanker.segments[1].ramp_s = 6 s", "<= duration_s = 5 s"});
}

TEST(ScenarioRejects, LateralOffsetTooFast) {
  // 10 |d| / (sqrt(3) T^2) = 10 x 20 / (1.73 x 1) = 115 m/s^2
  ExpectRejected(WithSegment("{kind: lateral_offset, duration_s: 5, offset_m: 20, ramp_s: 1}"),
                 {"s.yaml:5", "tanker.segments[1].ramp_s = 1 s", "m/s^2", "(1.5 g)"});
}

TEST(ScenarioRejects, LateralOffsetWithoutOffset) {
  ExpectRejected(WithSegment("{kind: lateral_offset, duration_s: 5, ramp_s: 2}"),
                 {"s.yaml:5", "missing key 'tanker.segments[1].offset_m'"});
}

TEST(ScenarioRejects, ReceiverWithoutWaypoints) {
  ExpectRejected("receiver:\n  id: 3", {"s.yaml:2", "missing key 'receiver.waypoints'"});
}

TEST(ScenarioRejects, WaypointTimesNotIncreasing) {
  ExpectRejected(WithWaypoints("    - {time_s: 0, probe_tld_m: [30, 0, 9]}\n"
                               "    - {time_s: 5, probe_tld_m: [29, 0, 9]}\n"
                               "    - {time_s: 5, probe_tld_m: [28, 0, 9]}\n"),
                 {"s.yaml:5", "receiver.waypoints[2].time_s = 5 s",
                  "must be > the previous waypoint's time 5 s"});
}

TEST(ScenarioRejects, WaypointNotBehindTheExit) {
  ExpectRejected(WithWaypoints("    - {time_s: 0, probe_tld_m: [-1, 0, 9]}\n"),
                 {"s.yaml:3", "receiver.waypoints[0].probe_tld_m[0] = -1 m", "trail must be > 0"});
}

TEST(ScenarioRejects, WaypointWithoutPosition) {
  ExpectRejected(WithWaypoints("    - {time_s: 0}\n"),
                 {"s.yaml:3", "missing key 'receiver.waypoints[0].probe_tld_m'"});
}

TEST(ScenarioRejects, ReceiverIdOfTheTanker) {
  ExpectRejected(
      "tanker: {id: 4}\nreceiver:\n  id: 4\n  waypoints:\n"
      "    - {time_s: 0, probe_tld_m: [30, 0, 9]}\n",
      {"s.yaml:3", "receiver.id = 4", "must differ from tanker.id = 4"});
}

TEST(ScenarioRejects, ConfigOverrideWithoutEquals) {
  ExpectRejected(
      "config_overrides: [flow.turbulence.enabled]",
      {"s.yaml:1", "config_overrides[0] = 'flow.turbulence.enabled'", "expected dotted.key=value"});
}

TEST(ScenarioRejects, ConfigOverrideOfTheNodesOwnSettings) {
  for (const char* key : {"node.domain_id=7", "node.qos_profile=/tmp/x.xml",
                          "node.realtime.priority=99", "node={domain_id: 7}"}) {
    ExpectRejected(
        "config_overrides: ['" + std::string(key) + "']",
        {"s.yaml:1", "config_overrides[0] = '" + std::string(key) + "'", "may not set node.*"});
  }
}

TEST(ScenarioRejects, MissingFile) {
  EXPECT_THROW(LoadScenario(kScenarioDir + "/no_such_scenario.yaml"), InputError);
}

/// Slow turns a day long each (a 30 deg bank rolled in at 0.0013889 deg/s takes 6 h) in a 10 s
/// run: the plan follows the run, not the segments.
Scenario SlowTurns(std::size_t segments, double duration_s) {
  Scenario sc;
  sc.duration_s = duration_s;
  TankerSegment turn;
  turn.kind = TankerSegment::Kind::kTurn;
  turn.duration_s = kMaxScenarioDuration_s;
  turn.bank_rad = 30.0 * kDegToRad;
  turn.roll_rate_radps = 0.0013889 * kDegToRad;
  sc.segments.assign(segments, turn);
  PrepareScenario(sc);
  return sc;
}

TEST(ScenarioPlan, FollowsTheRunNotTheSegmentsNominalLength) {
  constexpr double kRun_s = 10.0;
  constexpr double kTableStep_s = 0.01;  // the roll tables' node spacing
  const Scenario sc = SlowTurns(kMaxScenarioSegments, kRun_s);
  // the first roll-in covers the run; every later segment starts at its end and has no table
  EXPECT_EQ(sc.plan.roll_in[0].p_NE.size(), static_cast<std::size_t>(kRun_s / kTableStep_s) + 1);
  std::size_t nodes = 0;
  for (std::size_t i = 0; i < sc.segments.size(); ++i) {
    nodes += sc.plan.roll_in[i].p_NE.size() + sc.plan.roll_out[i].p_NE.size();
    EXPECT_DOUBLE_EQ(sc.plan.starts[i + 1].t_s, kRun_s);
  }
  // roll-in over the run, plus the shortest roll-out table (16 intervals)
  EXPECT_EQ(nodes, sc.plan.roll_in[0].p_NE.size() + 17);
}

TEST(ScenarioPlan, ATruncatedTurnFliesAsTheFullOneInsideTheRun) {
  // the same first segment planned over 10 s and over 20 s: identical tables up to 10 s, so the
  // inputs agree to round-off (a few ulps of the ~1e3 m position)
  constexpr double kPositionTolerance_m = 1e-9;
  const Scenario short_run = SlowTurns(1, 10.0);
  const Scenario long_run = SlowTurns(1, 20.0);
  const ScenarioGeometry g;
  for (double t : {0.0, 3.3, 7.7, 9.99}) {
    const SimInputs a = ScenarioInputsAt(short_run, g, t);
    const SimInputs b = ScenarioInputsAt(long_run, g, t);
    EXPECT_LT((a.tanker.p_WB - b.tanker.p_WB).norm(), kPositionTolerance_m) << "t = " << t;
    EXPECT_LT((a.tanker.v_WB - b.tanker.v_WB).norm(), kPositionTolerance_m) << "t = " << t;
  }
}

TEST(ScenarioRejects, EditedScenarioIsCheckedByPrepare) {
  Scenario sc = LoadScenario(kScenarioDir + "/turn15.yaml");
  sc.segments[1].roll_rate_radps = 0.0;
  try {
    PrepareScenario(sc);
    ADD_FAILURE() << "accepted a zero roll rate";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tanker.segments[1].roll_rate_deg_per_s = 0 deg/s"),
              std::string::npos)
        << e.what();
  }
}

// ---------------------------------------------------------------------------------------------
// shipped scenarios

TEST(Scenario, EveryShippedScenarioLoadsAndItsOverridesApply) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kScenarioDir)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const Scenario sc = LoadScenario(entry.path().string());
    EXPECT_FALSE(sc.description.empty());
    EXPECT_EQ(sc.source, entry.path().string());
    const Config config = LoadConfig(kDefaultConfig, sc.config_overrides);
    const SimInputs in =
        ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), 0.5 * sc.duration_s);
    EXPECT_TRUE(in.tanker.p_WB.allFinite());
    ++count;
  }
  // straight, approach, gust, turn15, speed_change, turbulence, dock, rim_hit, miss,
  // fast_closure, breakaway, trajectory
  EXPECT_EQ(count, 12);
}

TEST(Scenario, TurbulenceAndSpeedChangeCarryTheirConfigOverrides) {
  const Scenario turb = LoadScenario(kScenarioDir + "/turbulence.yaml");
  const Config c = LoadConfig(kDefaultConfig, turb.config_overrides);
  EXPECT_TRUE(c.flow.turbulence.enabled);
  EXPECT_EQ(c.flow.turbulence.severity, TurbulenceSeverity::kModerate);
  const Scenario speed = LoadScenario(kScenarioDir + "/speed_change.yaml");
  EXPECT_EQ(LoadConfig(kDefaultConfig, speed.config_overrides).flight.true_airspeed_mps,
            speed.tanker_airspeed_mps);
}

// ---------------------------------------------------------------------------------------------
// tanker

TEST(ScenarioTanker, StraightFlightIsExact) {
  const Scenario sc = LoadScenarioFromString(
      "tanker: {start_position_m: [100, -50, -3000], heading_deg: 30, true_airspeed_mps: 110,"
      " alpha_deg: 3}",
      "s.yaml");
  const Config config;
  const double psi = 30.0 * kDegToRad;
  const Vec3 d(std::cos(psi), std::sin(psi), 0.0);
  const Quat q_expected = QuatFromEuler(0.0, 3.0 * kDegToRad, psi);
  for (double t : {0.0, 1.0, 17.25, 59.99}) {
    SCOPED_TRACE(t);
    const SimInputs in = ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), t);
    const Vec3 p = Vec3(100.0, -50.0, -3000.0) + 110.0 * t * d;
    // one product and one sum per component: 2 eps relative to |p|
    const double tol_p = 2.0 * kEps * p.norm();
    EXPECT_LE((in.tanker.p_WB - p).norm(), tol_p);
    EXPECT_LE((in.tanker.v_WB - 110.0 * d).norm(), 2.0 * kEps * 110.0);
    EXPECT_EQ(in.tanker.a_WB, Vec3::Zero());
    EXPECT_EQ(in.tanker.w_WB_B, Vec3::Zero());
    // quaternion product of three rotations against Euler: a few eps
    constexpr double kTolQ = 8.0 * kEps;
    EXPECT_LE(in.tanker.q_WB.angularDistance(q_expected), kTolQ);
    EXPECT_EQ(in.tanker.true_airspeed_mps, 110.0);
    EXPECT_EQ(in.tanker.alpha_rad, 3.0 * kDegToRad);
    EXPECT_EQ(in.tanker.beta_rad, 0.0);
    EXPECT_EQ(in.tanker.pressure_altitude_m, -in.tanker.p_WB.z());
    EXPECT_FALSE(in.receiver_present);
  }
}

/// A 15 deg right turn at 110 m/s after 5 s straight, 45 s long (config/scenarios/turn15.yaml).
constexpr const char* kTurn15Start =
    "tanker:\n  alpha_deg: 3\n  segments:\n    - {kind: straight, duration_s: 5}\n";

/// The 15 deg turn without a roll acceleration: the roll rate jumps to 5 deg/s and back.
class TurnTest : public ::testing::Test {
 protected:
  Scenario sc_ = LoadScenarioFromString(
      std::string(kTurn15Start) +
          "    - {kind: turn, duration_s: 45, bank_deg: 15, roll_rate_deg_per_s: 5}\n",
      "turn_jump.yaml");
  Config config_;
  static constexpr double kV = 110.0;
  static constexpr double kBank = 15.0 * kDegToRad;
  static constexpr double kRollRate = 5.0 * kDegToRad;
  static constexpr double kStart = 5.0;               // turn starts [s]
  static constexpr double kRoll = kBank / kRollRate;  // 3 s
  static constexpr double kEnd = kStart + 45.0;       // wings level [s]
  // central difference step [s]
  static constexpr double kH = 1.0e-3;
};

TEST_F(TurnTest, SteadyHeadingRateAccelerationAndRadius) {
  const double psi_dot = kG * std::tan(kBank) / kV;
  for (double t : {kStart + kRoll + 0.5, 25.0, kEnd - kRoll - 0.5}) {
    SCOPED_TRACE(t);
    const SimInputs in = ScenarioInputsAt(sc_, ScenarioGeometryFromConfig(config_), t);
    const double rate =
        (TrackHeading(ScenarioInputsAt(sc_, ScenarioGeometryFromConfig(config_), t + kH).tanker) -
         TrackHeading(ScenarioInputsAt(sc_, ScenarioGeometryFromConfig(config_), t - kH).tanker)) /
        (2.0 * kH);
    // psi is linear in the hold: only rounding, eps |psi| / h with |psi| < 2 rad
    constexpr double kTolRate = 4.0 * kEps * 2.0 / kH;
    EXPECT_NEAR(rate, psi_dot, kTolRate);
    // a = V psi_dot toward the centre (right of the track), exact formulas: a few eps
    const Vec3 normal(-std::sin(TrackHeading(in.tanker)), std::cos(TrackHeading(in.tanker)), 0.0);
    constexpr double kTolA = 16.0 * kEps * 3.0;  // |a| = 2.6 m/s^2
    EXPECT_LE((in.tanker.a_WB - kV * psi_dot * normal).norm(), kTolA);
    // radius V^2/|a| = V^2/(g tan phi) = 4.6 km from exact v and a: a few eps relative
    constexpr double kTolR = 16.0 * kEps * 4600.0;
    EXPECT_NEAR(in.tanker.v_WB.squaredNorm() / in.tanker.a_WB.norm(),
                kV * kV / (kG * std::tan(kBank)), kTolR);
  }
  // the geometric radius: three points of the hold lie on a circle of radius V^2/(g tan phi)
  const Vec3 a = ScenarioInputsAt(sc_, ScenarioGeometryFromConfig(config_), 10.0).tanker.p_WB;
  const Vec3 b = ScenarioInputsAt(sc_, ScenarioGeometryFromConfig(config_), 20.0).tanker.p_WB;
  const Vec3 c = ScenarioInputsAt(sc_, ScenarioGeometryFromConfig(config_), 30.0).tanker.p_WB;
  const double circumradius =
      (a - b).norm() * (b - c).norm() * (c - a).norm() / (2.0 * ((b - a).cross(c - a)).norm());
  // closed-form arcs; the triangle formula loses ~|p|/|chord| digits: 1e-9 relative
  constexpr double kTolRadius = 1.0e-9 * 4600.0;
  EXPECT_NEAR(circumradius, kV * kV / (kG * std::tan(kBank)), kTolRadius);
}

TEST_F(TurnTest, HeadingAfterTheTurnIsTheClosedForm) {
  // two roll phases of -g/(V r) ln cos(phi) each and the hold at g tan(phi)/V
  const double hold = 45.0 - 2.0 * kRoll;
  const double expected =
      2.0 * (-kG / (kV * kRollRate) * std::log(std::cos(kBank))) + kG * std::tan(kBank) / kV * hold;
  const SimInputs in = ScenarioInputsAt(sc_, ScenarioGeometryFromConfig(config_), kEnd + 1.0);
  constexpr double kTol = 8.0 * kEps;  // a few roundings of an O(1) angle
  EXPECT_NEAR(TrackHeading(in.tanker), expected, kTol);
  EXPECT_LE(in.tanker.a_WB.norm(), kEps);  // wings level: straight again
  EXPECT_EQ(in.tanker.w_WB_B, Vec3::Zero());
}

TEST_F(TurnTest, PositionVelocityAndAccelerationAreConsistent) {
  // central differences: error h^2/6 |p'''| with |p'''| <= V psi_ddot + V psi_dot^2 = 0.98 m/s^3
  // (V psi_ddot = g sec^2(phi) r while rolling; bounded by 2 m/s^3), plus rounding eps |p| / h
  // with |p| < 8 km; |v'''| = |a''| < 0.2 m/s^3 is bounded the same way
  constexpr double kJerk = 2.0;
  constexpr double kTolV = kH * kH / 6.0 * kJerk + 4.0 * kEps * 8000.0 / kH;
  constexpr double kTolA = kH * kH / 6.0 * kJerk + 4.0 * kEps * 110.0 / kH;
  for (double t : {2.0, kStart + 0.5 * kRoll, kStart + kRoll + 10.0, kEnd - 0.5 * kRoll, 55.0}) {
    SCOPED_TRACE(t);
    const AircraftKinematics now =
        ScenarioInputsAt(sc_, ScenarioGeometryFromConfig(config_), t).tanker;
    const AircraftKinematics after =
        ScenarioInputsAt(sc_, ScenarioGeometryFromConfig(config_), t + kH).tanker;
    const AircraftKinematics before =
        ScenarioInputsAt(sc_, ScenarioGeometryFromConfig(config_), t - kH).tanker;
    EXPECT_LE(((after.p_WB - before.p_WB) / (2.0 * kH) - now.v_WB).norm(), kTolV);
    EXPECT_LE(((after.v_WB - before.v_WB) / (2.0 * kH) - now.a_WB).norm(), kTolA);
    constexpr double kTolSpeed = 4.0 * kEps * kV;  // |V (cos, sin)|: a few roundings
    EXPECT_NEAR(now.v_WB.norm(), kV, kTolSpeed);
  }
}

TEST_F(TurnTest, BodyRatesMatchTheAttitudeHistory) {
  // second-order difference of q: error h^2/6 |w''| + cross terms |w||w'| h^2, all below
  // 1e-2 rad/s^3 here, so < 2e-9 rad/s; rounding eps / h = 2e-13 rad/s
  constexpr double kTol = 2.0e-9;
  for (double t : {kStart + 0.5 * kRoll, kStart + kRoll + 10.0, kEnd - 0.5 * kRoll}) {
    SCOPED_TRACE(t);
    const SimInputs in = ScenarioInputsAt(sc_, ScenarioGeometryFromConfig(config_), t);
    const Vec3 w = RateFromAttitude(
        ScenarioInputsAt(sc_, ScenarioGeometryFromConfig(config_), t - kH).tanker.q_WB,
        ScenarioInputsAt(sc_, ScenarioGeometryFromConfig(config_), t + kH).tanker.q_WB, kH);
    EXPECT_LE((w - in.tanker.w_WB_B).norm(), kTol);
  }
  // while rolling the body rolls at 5 deg/s about the velocity: |w_x_wind| = r
  const SimInputs rolling =
      ScenarioInputsAt(sc_, ScenarioGeometryFromConfig(config_), kStart + 1.0);
  const Mat3 R = rolling.tanker.q_WB.toRotationMatrix();
  const Vec3 w_W = R * rolling.tanker.w_WB_B;
  const Vec3 track = rolling.tanker.v_WB.normalized();
  constexpr double kTolRoll = 8.0 * kEps;  // rotations there and back: a few roundings
  EXPECT_NEAR(w_W.dot(track), kRollRate, kTolRoll);
}

TEST_F(TurnTest, AttitudeHasTheScenariosAlphaAndNoSideslip) {
  for (double t : {kStart + 1.0, 25.0}) {
    const SimInputs in = ScenarioInputsAt(sc_, ScenarioGeometryFromConfig(config_), t);
    // the velocity in T: (V cos(alpha), 0, V sin(alpha)) exactly
    const Vec3 v_T = in.tanker.q_WB.conjugate() * in.tanker.v_WB;
    constexpr double kTol = 16.0 * kEps * kV;  // three rotations of a 110 m/s vector
    constexpr double kTolAngle = 16.0 * kEps;  // the same, relative
    EXPECT_NEAR(v_T.y(), 0.0, kTol);
    EXPECT_NEAR(std::atan2(v_T.z(), v_T.x()), sc_.tanker_alpha_rad, kTolAngle);
  }
  // bank in the hold: the lift axis (-z_T) is tilted by phi about the velocity
  const SimInputs hold = ScenarioInputsAt(sc_, ScenarioGeometryFromConfig(config_), 25.0);
  const Vec3 y_T = hold.tanker.q_WB * Vec3::UnitY();
  constexpr double kTolBank = 16.0 * kEps;  // three rotations of a unit vector
  EXPECT_NEAR(std::asin(y_T.z()), kBank, kTolBank);
}

/// Wind-axis bank phi of the tanker from its attitude: y_T = R_z(psi) (0, cos phi, sin phi) [rad].
double Bank(const AircraftKinematics& k) { return std::asin((k.q_WB * Vec3::UnitY()).z()); }

/// Roll rate phi_dot: the tanker's angular velocity along its (horizontal) track [rad/s].
double BankRate(const AircraftKinematics& k) {
  return (k.q_WB * k.w_WB_B).dot(k.v_WB.normalized());
}

/// Rounding of Bank() and BankRate(): three rotations of unit vectors, |phi| < 0.3 rad.
constexpr double kTolBankRound = 16.0 * kEps;

/// The 15 deg turn of config/scenarios/turn15.yaml, rolled in and out with a trapezoidal rate
/// profile: 0.5 s at 10 deg/s^2 up to 5 deg/s, 2.5 s at 5 deg/s, 0.5 s down to 15 deg of bank.
class RampedTurnTest : public ::testing::Test {
 protected:
  Scenario sc_ = LoadScenario(kScenarioDir + "/turn15.yaml");
  Config config_;
  static constexpr double kV = 110.0;
  static constexpr double kBank = 15.0 * kDegToRad;
  static constexpr double kRollRate = 5.0 * kDegToRad;
  static constexpr double kRollAccel = 10.0 * kDegToRad;
  static constexpr double kRamp = 0.5;                      // r / a [s]
  static constexpr double kRoll = 15.0 / 5.0 + 5.0 / 10.0;  // |bank| / r + r / a = 3.5 s
  static constexpr double kStart = 5.0;                     // turn starts [s]
  static constexpr double kEnd = kStart + 45.0;             // wings level [s]
  static constexpr double kH = 1.0e-3;                      // difference step [s]

  /// The eight breakpoints of the two roll phases, ramps between entries 2i and 2i+1 [s].
  static std::vector<double> Boundaries() {
    return {kStart,       kStart + kRamp,       kStart + kRoll - kRamp, kStart + kRoll,
            kEnd - kRoll, kEnd - kRoll + kRamp, kEnd - kRamp,           kEnd};
  }
  AircraftKinematics At(double t) const {
    return ScenarioInputsAt(sc_, ScenarioGeometryFromConfig(config_), t).tanker;
  }
};

TEST_F(RampedTurnTest, FileCarriesTheRollAcceleration) {
  ASSERT_EQ(sc_.segments.size(), 3u);
  EXPECT_NEAR(sc_.segments[1].roll_accel_radps2, kRollAccel, kEps * kRollAccel);
}

TEST_F(RampedTurnTest, BankAndRollRateAreContinuousAtEveryPhaseBoundary) {
  // across 2 delta phi moves by at most r 2 delta and phi_dot by a 2 delta; plus rounding. A
  // rate jump (the profile without acceleration) would show as 0.087 rad/s.
  constexpr double kDelta = 1.0e-9;
  constexpr double kTolPhi = kRollRate * 2.0 * kDelta + 2.0 * kTolBankRound;
  constexpr double kTolRate = kRollAccel * 2.0 * kDelta + 2.0 * kTolBankRound;
  for (double t : Boundaries()) {
    SCOPED_TRACE(t);
    const AircraftKinematics a = At(t - kDelta);
    const AircraftKinematics b = At(t + kDelta);
    EXPECT_NEAR(Bank(a), Bank(b), kTolPhi);
    EXPECT_NEAR(BankRate(a), BankRate(b), kTolRate);
  }
  // the rate is zero where the roll phases start and end, r in between
  for (double t : {kStart, kStart + kRoll, kEnd - kRoll, kEnd}) {
    EXPECT_NEAR(BankRate(At(t)), 0.0, kTolRate) << t;
  }
  EXPECT_NEAR(BankRate(At(kStart + 0.5 * kRoll)), kRollRate, kTolBankRound);
  EXPECT_NEAR(BankRate(At(kEnd - 0.5 * kRoll)), -kRollRate, kTolBankRound);
}

TEST_F(RampedTurnTest, BankArrivesExactlyAtTheSegmentsBank) {
  // at the end of the roll-in and throughout the hold: bank_deg to the rounding of Bank()
  for (double t : {kStart + kRoll, 25.0, kEnd - kRoll}) {
    EXPECT_NEAR(Bank(At(t)), kBank, kTolBankRound) << t;
  }
  // wings level after the roll-out, exactly: the straight segment has no bank and no rates
  EXPECT_NEAR(Bank(At(kEnd)), 0.0, kTolBankRound);
  EXPECT_EQ(At(kEnd + 1.0).w_WB_B, Vec3::Zero());
}

TEST_F(RampedTurnTest, PeakRollAccelerationIsTheConfiguredOne) {
  // phi_dot is linear in the ramps, so a forward difference there is a itself up to the rounding
  // of two BankRate() values over h; across a breakpoint it is smaller
  constexpr double kTolAccel = 2.0 * kTolBankRound * kRollRate / kH;
  double peak = 0.0;
  for (double t0 : {kStart - 0.1, kEnd - kRoll - 0.1}) {
    for (int k = 0; k < static_cast<int>((kRoll + 0.2) / kH); ++k) {
      const double t = t0 + k * kH;
      peak = std::max(peak, std::abs(BankRate(At(t + kH)) - BankRate(At(t))) / kH);
    }
  }
  EXPECT_NEAR(peak, kRollAccel, kTolAccel);
  // the second difference of phi in the middle of each ramp: +a, -a, -a, +a (phi quadratic there;
  // rounding 4 kTolBankRound / h^2)
  constexpr double kTolSecond = 4.0 * kTolBankRound / (kH * kH);
  const std::vector<double> b = Boundaries();
  const std::vector<double> sign = {1.0, -1.0, -1.0, 1.0};
  for (std::size_t i = 0; i < sign.size(); ++i) {
    const double t = 0.5 * (b[2 * i] + b[2 * i + 1]);
    SCOPED_TRACE(t);
    const double second = (Bank(At(t + kH)) - 2.0 * Bank(At(t)) + Bank(At(t - kH))) / (kH * kH);
    EXPECT_NEAR(second, sign[i] * kRollAccel, kTolSecond);
  }
}

TEST_F(RampedTurnTest, HeadingIsTheIntegralOfTheBank) {
  // psi_dot = g tan(phi) / V integrated here independently: composite Simpson on each piece of
  // the profile (phi polynomial there), error L h^4/180 max|f^(4)| < 1e-18 rad at h <= 2.5e-3 s
  auto phi = [](double u) {
    if (u < kRamp) return 0.5 * kRollAccel * u * u;
    if (u < kRoll - kRamp) return 0.5 * kRollAccel * kRamp * kRamp + kRollRate * (u - kRamp);
    const double w = kRoll - u;
    return kBank - 0.5 * kRollAccel * w * w;
  };
  double roll_in = 0.0;
  const std::vector<double> cuts = {0.0, kRamp, kRoll - kRamp, kRoll};
  for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
    const int n = 1000;
    const double h = (cuts[c + 1] - cuts[c]) / n;
    double sum = 0.0;
    for (int k = 0; k <= n; ++k) {
      const double weight = (k == 0 || k == n) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
      sum += weight * std::tan(phi(cuts[c] + k * h));
    }
    roll_in += kG / kV * sum * h / 3.0;
  }
  // the roll-out mirrors the roll-in: the same heading change
  const double expected = 2.0 * roll_in + kG * std::tan(kBank) / kV * (45.0 - 2.0 * kRoll);
  // sums of ~700 table increments of < 1e-3 rad and the hold: 64 eps of the O(1) result (phi is
  // continuous, so evaluating a piece's end with the next piece's formula costs a rounding)
  constexpr double kTol = 64.0 * kEps;
  EXPECT_NEAR(TrackHeading(At(kEnd + 1.0)), expected, kTol);
  // the heading rate is g tan(phi) / V while rolling: central differences, error
  // h^2/6 |psi'''| with |psi'''| <= g/V (sec^2 phi |phi_ddot| + 2 sec^2 phi tan phi phi_dot^2)
  // = 0.017 rad/s^3 (bounded by 0.02), rounding 4 eps 2 rad / h and of tan(Bank()) g/V
  constexpr double kTolRate =
      kH * kH / 6.0 * 0.02 + 4.0 * kEps * 2.0 / kH + kG / kV * 2.0 * kTolBankRound;
  for (double t :
       {kStart + 0.25, kStart + 2.0, kStart + kRoll - 0.25, kEnd - kRoll + 0.25, kEnd - 0.25}) {
    SCOPED_TRACE(t);
    const double rate = (TrackHeading(At(t + kH)) - TrackHeading(At(t - kH))) / (2.0 * kH);
    EXPECT_NEAR(rate, kG * std::tan(Bank(At(t))) / kV, kTolRate);
  }
}

TEST_F(RampedTurnTest, PositionVelocityAndAccelerationAreConsistent) {
  // central differences: error h^2/6 |p'''| with |p'''| <= V psi_ddot + V psi_dot^2 < 1 m/s^3 as
  // without ramps (psi_ddot = g sec^2(phi) phi_dot / V, |phi_dot| <= r), and |v'''| = |a''| <=
  // g sec^2(phi) |phi_ddot| + V psi_dot^3 + ... = 1.84 m/s^3 in the ramps: both below 2 m/s^3;
  // rounding eps |p| / h with |p| < 8 km
  constexpr double kJerk = 2.0;
  constexpr double kTolV = kH * kH / 6.0 * kJerk + 4.0 * kEps * 8000.0 / kH;
  constexpr double kTolA = kH * kH / 6.0 * kJerk + 4.0 * kEps * 110.0 / kH;
  for (double t : {kStart + 0.25, kStart + 2.0, kStart + kRoll - 0.25, 25.0, kEnd - kRoll + 0.25,
                   kEnd - 0.25, 55.0}) {
    SCOPED_TRACE(t);
    const AircraftKinematics now = At(t);
    const AircraftKinematics after = At(t + kH);
    const AircraftKinematics before = At(t - kH);
    EXPECT_LE(((after.p_WB - before.p_WB) / (2.0 * kH) - now.v_WB).norm(), kTolV);
    EXPECT_LE(((after.v_WB - before.v_WB) / (2.0 * kH) - now.a_WB).norm(), kTolA);
    constexpr double kTolSpeed = 4.0 * kEps * kV;  // |V (cos, sin)|: a few roundings
    EXPECT_NEAR(now.v_WB.norm(), kV, kTolSpeed);
    // a = V psi_dot toward the centre with psi_dot = g tan(phi) / V from the attitude's bank
    const double psi = TrackHeading(now);
    const Vec3 normal(-std::sin(psi), std::cos(psi), 0.0);
    constexpr double kTolNormal = 16.0 * kEps * 3.0 + kG * 2.0 * kTolBankRound;
    EXPECT_LE((now.a_WB - kG * std::tan(Bank(now)) * normal).norm(), kTolNormal);
  }
}

TEST_F(RampedTurnTest, BodyRatesMatchTheAttitudeHistory) {
  // second-order difference of q: error h^2 (|w''|/6 + |w||w'|/12) with |w'| <= |phi_ddot| +
  // |psi_ddot| = 0.19 rad/s^2, |w| < 0.12 rad/s, |w''| < 0.01 rad/s^3 in the ramps: 4e-9 rad/s,
  // bounded by 1e-8; rounding eps / h = 2e-13 rad/s
  constexpr double kTol = 1.0e-8;
  for (double t : {kStart + 0.25, kStart + 2.0, kStart + kRoll - 0.25, kEnd - 0.25}) {
    SCOPED_TRACE(t);
    const Vec3 w = RateFromAttitude(At(t - kH).q_WB, At(t + kH).q_WB, kH);
    EXPECT_LE((w - At(t).w_WB_B).norm(), kTol);
  }
}

TEST(ScenarioTanker, TriangularRollProfileWhenTheBankIsSmall) {
  // r^2 / a = 2.5 deg > 2 deg: no constant-rate part; ramps of sqrt(|bank| / a) = 0.447 s to a
  // peak rate of sqrt(a |bank|) = 4.47 deg/s; a left turn
  const Scenario sc = LoadScenarioFromString(
      WithSegment("{kind: turn, duration_s: 10, bank_deg: -2, roll_rate_deg_per_s: 5, "
                  "roll_acceleration_deg_per_s2: 10}"),
      "s.yaml");
  const Config config;
  const double accel = 10.0 * kDegToRad;
  const double bank = 2.0 * kDegToRad;
  const double ramp = std::sqrt(bank / accel);
  auto at = [&](double t) {
    return ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), t).tanker;
  };
  constexpr double kDelta = 1.0e-9;
  const double tol_phi = 0.1 * 2.0 * kDelta + 2.0 * kTolBankRound;     // |phi_dot| < 0.1 rad/s
  const double tol_rate = accel * 2.0 * kDelta + 2.0 * kTolBankRound;  // |phi_ddot| = a
  for (double t : {1.0, 1.0 + ramp, 1.0 + 2.0 * ramp, 11.0 - 2.0 * ramp, 11.0 - ramp, 11.0}) {
    SCOPED_TRACE(t);
    EXPECT_NEAR(Bank(at(t - kDelta)), Bank(at(t + kDelta)), tol_phi);
    EXPECT_NEAR(BankRate(at(t - kDelta)), BankRate(at(t + kDelta)), tol_rate);
  }
  EXPECT_NEAR(BankRate(at(1.0 + ramp)), -std::sqrt(accel * bank), kTolBankRound);
  EXPECT_NEAR(Bank(at(1.0 + 2.0 * ramp)), -bank, kTolBankRound);
  EXPECT_NEAR(Bank(at(6.0)), -bank, kTolBankRound);
  EXPECT_NEAR(BankRate(at(11.0 - ramp)), std::sqrt(accel * bank), kTolBankRound);
  EXPECT_LT(TrackHeading(at(11.0)), 0.0);
}

TEST(ScenarioTanker, WithoutRollAccelerationTheRollRateStillJumps) {
  // the key absent: phi_dot steps from 0 to r at the start of the roll-in, as before the key
  const Scenario jump = LoadScenarioFromString(
      WithSegment("{kind: turn, duration_s: 20, bank_deg: 15, roll_rate_deg_per_s: 5}"), "s.yaml");
  EXPECT_EQ(jump.segments[1].roll_accel_radps2, 0.0);
  EXPECT_TRUE(jump.plan.roll_in[1].psi.empty());  // the closed-form heading, no heading table
  const Config config;
  constexpr double kDelta = 1.0e-9;
  EXPECT_NEAR(
      BankRate(ScenarioInputsAt(jump, ScenarioGeometryFromConfig(config), 1.0 - kDelta).tanker),
      0.0, kTolBankRound);
  EXPECT_NEAR(
      BankRate(ScenarioInputsAt(jump, ScenarioGeometryFromConfig(config), 1.0 + kDelta).tanker),
      5.0 * kDegToRad, kTolBankRound);
  // the same turn with a roll acceleration has only reached a delta by then
  const Scenario ramped = LoadScenarioFromString(
      WithSegment("{kind: turn, duration_s: 20, bank_deg: 15, roll_rate_deg_per_s: 5, "
                  "roll_acceleration_deg_per_s2: 10}"),
      "s.yaml");
  EXPECT_NEAR(
      BankRate(ScenarioInputsAt(ramped, ScenarioGeometryFromConfig(config), 1.0 + kDelta).tanker),
      10.0 * kDegToRad * kDelta, kTolBankRound);
}

TEST(ScenarioTanker, SegmentBoundariesAreContinuous) {
  const Scenario sc = LoadScenarioFromString(
      "tanker:\n  segments:\n"
      "    - {kind: turn, duration_s: 20, bank_deg: -20, roll_rate_deg_per_s: 4}\n"
      "    - {kind: speed_change, duration_s: 10, target_airspeed_mps: 115}\n"
      "    - {kind: vertical_gust, duration_s: 10, gust_amplitude_m: 0.5, gust_period_s: 4}\n",
      "s.yaml");
  const Config config;
  // across a boundary p moves by |v| 2 delta and v by |a| 2 delta (|a| <= 3.6 m/s^2), plus
  // rounding of |p| < 5 km and |v| < 120 m/s
  constexpr double kDelta = 1.0e-9;
  constexpr double kTolP = 120.0 * 2.0 * kDelta + 4.0 * kEps * 5000.0;
  constexpr double kTolV = 3.6 * 2.0 * kDelta + 4.0 * kEps * 120.0;
  for (double t : {20.0, 30.0, 40.0}) {
    SCOPED_TRACE(t);
    const AircraftKinematics a =
        ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), t - kDelta).tanker;
    const AircraftKinematics b =
        ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), t + kDelta).tanker;
    EXPECT_LE((a.p_WB - b.p_WB).norm(), kTolP);
    EXPECT_LE((a.v_WB - b.v_WB).norm(), kTolV);
  }
  // a left turn (bank < 0) turns left
  EXPECT_LT(TrackHeading(ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), 20.0).tanker),
            0.0);
}

TEST(ScenarioTanker, TurnThatOnlyRollsInAndOutIsAccepted) {
  // 2 x 15 / 5 = 6 s exactly in degrees, not necessarily after the conversion to radians
  const Scenario sc = LoadScenarioFromString(
      WithSegment("{kind: turn, duration_s: 6, bank_deg: 15, roll_rate_deg_per_s: 5}"), "s.yaml");
  const Config config;
  // at the middle the bank is at its peak: the acceleration is V g tan(15 deg) / V
  const SimInputs in = ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), 1.0 + 3.0);
  constexpr double kTol = 64.0 * kEps * 3.0;  // the peak is reached within a rounding of 3 s
  EXPECT_NEAR(in.tanker.a_WB.norm(), kG * std::tan(15.0 * kDegToRad), kTol);
}

TEST(ScenarioTanker, SpeedChangeIsConstantAcceleration) {
  const Scenario sc = LoadScenario(kScenarioDir + "/speed_change.yaml");
  const Config config;
  const double accel = (115.0 - 105.0) / 20.0;
  constexpr double kH = 1.0e-3;
  // p is quadratic and v linear in t: central differences are exact up to rounding eps |p| / h
  constexpr double kTolV = 4.0 * kEps * 7000.0 / kH;
  constexpr double kTolA = 4.0 * kEps * 115.0 / kH;
  constexpr double kTolSpeed = 4.0 * kEps * 115.0;      // V0 + a t: two roundings
  constexpr double kTolAccel = 4.0 * kEps;              // (V1 - V0) / T: one rounding
  constexpr double kTolDistance = 8.0 * kEps * 5000.0;  // sums of products, |p| < 5 km
  for (double t : {12.0, 20.0, 29.0}) {
    SCOPED_TRACE(t);
    const AircraftKinematics now =
        ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), t).tanker;
    const AircraftKinematics after =
        ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), t + kH).tanker;
    const AircraftKinematics before =
        ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), t - kH).tanker;
    EXPECT_NEAR(now.true_airspeed_mps, 105.0 + accel * (t - 10.0), kTolSpeed);
    EXPECT_NEAR(now.v_WB.norm(), now.true_airspeed_mps, kTolSpeed);
    EXPECT_LE(((after.p_WB - before.p_WB) / (2.0 * kH) - now.v_WB).norm(), kTolV);
    EXPECT_LE(((after.v_WB - before.v_WB) / (2.0 * kH) - now.a_WB).norm(), kTolA);
    EXPECT_NEAR(now.a_WB.x(), accel, kTolAccel);
  }
  // distance flown: 105 x 10 + (105 x 20 + a 20^2 / 2) + 115 x 10 at t = 40 s
  const double expected = 105.0 * 10.0 + (105.0 * 20.0 + 0.5 * accel * 400.0) + 115.0 * 10.0;
  EXPECT_NEAR(ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), 40.0).tanker.p_WB.x(),
              expected, kTolDistance);
  EXPECT_EQ(ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), 45.0).tanker.true_airspeed_mps,
            115.0);
}

TEST(ScenarioTanker, GustPulseIsConsistent) {
  const Scenario sc = LoadScenario(kScenarioDir + "/gust.yaml");
  const Config config;
  const double amplitude = 0.3;
  const double period = 2.0;
  const double start = 5.0;
  constexpr double kH = 1.0e-4;
  // central differences of A/2 (1 - cos w t): h^2/6 |z'''| with |z'''| = A/2 w^3 = 4.7 m/s^3,
  // plus rounding eps |p_z| / h with |p_z| = 3048 m
  constexpr double kTolV = kH * kH / 6.0 * 4.7 + 4.0 * kEps * 3048.0 / kH;
  constexpr double kTolA = kH * kH / 6.0 * 14.7 + 4.0 * kEps * 110.0 / kH;  // |z''''| = A/2 w^4
  constexpr double kTolPeak = 4.0 * kEps * 3048.0;  // z0 + A: one rounding at |z| = 3048 m
  for (double tau : {0.3, 0.9, 1.0, 1.7}) {
    SCOPED_TRACE(tau);
    const double t = start + tau;
    const AircraftKinematics now =
        ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), t).tanker;
    const AircraftKinematics after =
        ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), t + kH).tanker;
    const AircraftKinematics before =
        ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), t - kH).tanker;
    EXPECT_LE(((after.p_WB - before.p_WB) / (2.0 * kH) - now.v_WB).norm(), kTolV);
    EXPECT_LE(((after.v_WB - before.v_WB) / (2.0 * kH) - now.a_WB).norm(), kTolA);
  }
  // peak heave A (down) at half the period, back at the start height afterwards
  const double z0 = sc.tanker_start_W.z();
  EXPECT_NEAR(ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), start + 0.5 * period)
                      .tanker.p_WB.z() -
                  z0,
              amplitude, kTolPeak);
  const AircraftKinematics after =
      ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), start + period + 1.0).tanker;
  EXPECT_EQ(after.p_WB.z(), z0);
  EXPECT_EQ(after.v_WB.z(), 0.0);
  EXPECT_EQ(after.pressure_altitude_m, -z0);
}

/// A scenario of a straight second, `segment`, and straight flight after it, at 105 m/s.
Scenario ExcursionScenario(const std::string& segment) {
  return LoadScenarioFromString(
      "duration_s: 60\ntanker:\n  true_airspeed_mps: 105\n  heading_deg: 30\n  segments:\n"
      "    - {kind: straight, duration_s: 1}\n    - " +
          segment + "\n",
      "s.yaml");
}

/// The tanker of `sc` at t [s] with the shipped geometry.
AircraftKinematics TankerOf(const Scenario& sc, double t) {
  return ScenarioInputsAt(sc, ScenarioGeometry{}, t).tanker;
}

/// Where a tanker at 105 m/s heading 30 deg would be at t [s] without the excursion [m].
Vec3 OnTrack(const Scenario& sc, double t) {
  return sc.tanker_start_W +
         105.0 * t * Vec3(std::cos(sc.tanker_heading_rad), std::sin(sc.tanker_heading_rad), 0.0);
}

TEST(ScenarioTanker, HeaveAndSwayAreSmoothlyStartedSinusoidsThroughStillAir) {
  // 0.25 m at 1 Hz (A w^2 = 9.9 m/s^2, the case a 1 g gust cannot make), 6 cycles, one-cycle
  // rise and fall. Central differences over h = 1e-4 s: truncation h^2/6 |h'''| with
  // |h'''| <= A (w + pi)^3 = 240 m/s^3, rounding 4 eps |p| / h with |p| <= 4000 m
  constexpr double kH = 1.0e-4;
  constexpr double kTolV = kH * kH / 6.0 * 240.0 + 4.0 * kEps * 4000.0 / kH;
  constexpr double kTolA = kH * kH / 6.0 * 2400.0 + 4.0 * kEps * 110.0 / kH;  // |h''''| ~ 10 x
  constexpr double kTolPosition = 8.0 * kEps * 4000.0;  // a few roundings at |p| = 4000 m
  constexpr double kTolAngle = 64.0 * kEps;  // the roundings of v turned into T, relative [rad]
  constexpr double kAmplitude = 0.25;
  const double w = 2.0 * std::numbers::pi;
  for (const bool heave : {true, false}) {
    SCOPED_TRACE(heave ? "heave" : "sway");
    const Scenario sc =
        ExcursionScenario(std::string("{kind: ") + (heave ? "heave" : "sway") +
                          ", duration_s: 8, amplitude_m: 0.25, frequency_hz: 1, cycles: 6}");
    const Vec3 direction =
        heave ? Vec3::UnitZ()
              : Vec3(-std::sin(sc.tanker_heading_rad), std::cos(sc.tanker_heading_rad), 0.0);
    // away from the joints of the envelope (tau = 0, 1, 5, 6), where the jerk jumps and a central
    // difference of v errs by h |jump| / 4; continuity there is checked below
    for (double tau : {0.3, 0.77, 2.25, 4.6, 5.5, 5.9}) {
      SCOPED_TRACE(tau);
      const double t = 1.0 + tau;
      const AircraftKinematics now = TankerOf(sc, t);
      const AircraftKinematics after = TankerOf(sc, t + kH);
      const AircraftKinematics before = TankerOf(sc, t - kH);
      EXPECT_LE(((after.p_WB - before.p_WB) / (2.0 * kH) - now.v_WB).norm(), kTolV);
      EXPECT_LE(((after.v_WB - before.v_WB) / (2.0 * kH) - now.a_WB).norm(), kTolA);
      // the excursion lies along its direction only; the envelope is 1 between the ramps
      const double h = (now.p_WB - OnTrack(sc, t)).dot(direction);
      EXPECT_NEAR((now.p_WB - OnTrack(sc, t) - h * direction).norm(), 0.0, kTolPosition);
      if (tau >= 1.0 && tau <= 5.0) {
        EXPECT_NEAR(h, kAmplitude * std::sin(w * tau), kTolPosition);
      }
      // still air: the air data are the velocity's in T, the attitude unchanged
      const double h_dot = now.v_WB.dot(direction);
      EXPECT_NEAR(now.true_airspeed_mps, std::hypot(105.0, h_dot), kTolV);
      if (heave) {
        EXPECT_NEAR(now.alpha_rad, sc.tanker_alpha_rad + std::atan2(h_dot, 105.0), kTolAngle);
        EXPECT_NEAR(now.beta_rad, 0.0, kTolAngle);
      } else {
        EXPECT_NEAR(now.alpha_rad, sc.tanker_alpha_rad, kTolAngle);
        EXPECT_NEAR(now.beta_rad, std::atan2(h_dot, 105.0), kTolAngle);
      }
      EXPECT_EQ(now.q_WB.coeffs(), TankerOf(sc, 0.5).q_WB.coeffs());
    }
    // a smooth start and end: position, velocity and acceleration leave and return to the track
    for (double t : {1.0, 7.0, 8.5}) {
      const AircraftKinematics k = TankerOf(sc, t);
      EXPECT_NEAR((k.p_WB - OnTrack(sc, t)).norm(), 0.0, kTolPosition) << t;
      EXPECT_NEAR(k.v_WB.dot(direction), 0.0, kTolV) << t;
      EXPECT_NEAR(k.a_WB.norm(), 0.0, kTolA) << t;
    }
  }
}

TEST(ScenarioTanker, LateralOffsetMovesTheTrackSideways) {
  // 3 m right over 6 s (peak 10 |d| / (sqrt 3 T^2) = 0.48 m/s^2), then straight on the new track
  constexpr double kTolPosition = 8.0 * kEps * 4000.0;  // a few roundings at |p| = 4000 m
  constexpr double kH = 1.0e-4;
  // |S'''| d / T^3 <= 60 x 3 / 216 = 0.83 m/s^3; rounding 4 eps |p| / h
  constexpr double kTolV = kH * kH / 6.0 * 0.83 + 4.0 * kEps * 4000.0 / kH;
  constexpr double kTolAngle = 64.0 * kEps;  // the roundings of v turned into T, relative [rad]
  const Scenario sc =
      ExcursionScenario("{kind: lateral_offset, duration_s: 10, offset_m: 3, ramp_s: 6}");
  const Vec3 right(-std::sin(sc.tanker_heading_rad), std::cos(sc.tanker_heading_rad), 0.0);
  const Vec3 track(std::cos(sc.tanker_heading_rad), std::sin(sc.tanker_heading_rad), 0.0);
  for (double t : {1.0, 2.0, 4.0, 6.9}) {
    const AircraftKinematics now = TankerOf(sc, t);
    const AircraftKinematics after = TankerOf(sc, t + kH);
    const AircraftKinematics before = TankerOf(sc, t - kH);
    EXPECT_LE(((after.p_WB - before.p_WB) / (2.0 * kH) - now.v_WB).norm(), kTolV) << t;
  }
  // halfway: S(1/2) = 1/2
  EXPECT_NEAR((TankerOf(sc, 4.0).p_WB - OnTrack(sc, 4.0)).dot(right), 1.5, kTolPosition);
  for (double t : {7.0, 11.0, 30.0}) {  // the rest of the segment and the straight after it
    const AircraftKinematics k = TankerOf(sc, t);
    EXPECT_NEAR((k.p_WB - OnTrack(sc, t) - 3.0 * right).norm(), 0.0, kTolPosition) << t;
    EXPECT_NEAR((k.v_WB - 105.0 * track).norm(), 0.0, kTolV) << t;
    EXPECT_NEAR(k.beta_rad, 0.0, kTolAngle) << t;
  }
}

TEST(ScenarioTanker, UnpreparedScenarioFliesStraight) {
  Scenario sc = LoadScenario(kScenarioDir + "/turn15.yaml");
  sc.segments.push_back(TankerSegment{});
  const Config config;
  const SimInputs in = ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), 20.0);
  EXPECT_EQ(in.tanker.w_WB_B, Vec3::Zero());
  EXPECT_EQ(TrackHeading(in.tanker), sc.tanker_heading_rad);
  const SimInputs nan = ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), std::nan(""));
  EXPECT_EQ(nan.tanker.p_WB, sc.tanker_start_W);
}

// ---------------------------------------------------------------------------------------------
// receiver

TEST(ScenarioReceiver, ProbeTipIsAtTheWaypoints) {
  const Scenario sc = LoadScenario(kScenarioDir + "/approach.yaml");
  const Config config = LoadConfig(kDefaultConfig, sc.config_overrides);
  // frame changes of O(10 m) vectors at |p| ~ 3 km and 110 m/s x 40 s: 16 eps x 8 km
  constexpr double kTol = 16.0 * kEps * 8000.0;
  for (std::size_t i = 0; i < sc.receiver.time_s.size(); ++i) {
    SCOPED_TRACE(i);
    const SimInputs in =
        ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), sc.receiver.time_s[i]);
    ASSERT_TRUE(in.receiver_present);
    EXPECT_EQ(in.receiver_id, 2u);
    EXPECT_LE((ProbeTld(in, config) - sc.receiver.probe_tld_m[i]).norm(), kTol);
  }
  // held before the first and after the last waypoint
  EXPECT_LE((ProbeTld(ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), 39.0), config) -
             sc.receiver.probe_tld_m.back())
                .norm(),
            kTol);
}

TEST(ScenarioReceiver, ApproachHasItsLateralOffsetAndClosureSpeed) {
  const Scenario sc = LoadScenario(kScenarioDir + "/approach.yaml");
  const Config config = LoadConfig(kDefaultConfig, sc.config_overrides);
  constexpr double kTolP = 16.0 * kEps * 8000.0;  // as for the waypoints
  constexpr double kTolV = 16.0 * kEps * 110.0;   // differences of two 110 m/s velocities
  for (double t : {6.0, 7.5, 9.9}) {
    SCOPED_TRACE(t);
    const SimInputs in = ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), t);
    const Vec3 tld = ProbeTld(in, config);
    // from the waypoint held at 5 s toward the next: the same lateral and drop, trail closing
    const Vec3& held = sc.receiver.probe_tld_m[1];
    EXPECT_NEAR(tld.y(), held.y(), kTolP);
    EXPECT_NEAR(tld.z(), held.z(), kTolP);
    EXPECT_NEAR(tld.x(), held.x() - (t - 5.0), kTolP);
    // straight flight: the receiver's velocity relative to the tanker is the path's rate in A;
    // trail falls at 1 m/s, i.e. a closure speed of 1 m/s
    const Mat3 R_WA = ExitAndFrameA(in.tanker, config).R_WA;
    const Vec3 rate_tld = TrailLateralDrop(R_WA.transpose() * (in.receiver.v_WB - in.tanker.v_WB));
    EXPECT_NEAR(rate_tld.x(), -1.0, kTolV);
    EXPECT_NEAR(rate_tld.y(), 0.0, kTolV);
    EXPECT_NEAR(rate_tld.z(), 0.0, kTolV);
    EXPECT_EQ(in.receiver.q_WB.coeffs(), in.tanker.q_WB.coeffs());
    EXPECT_EQ(in.receiver.true_airspeed_mps, in.tanker.true_airspeed_mps);
  }
  // backing off at 1 m/s
  const SimInputs back = ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), 27.0);
  const Mat3 R_WA = ExitAndFrameA(back.tanker, config).R_WA;
  EXPECT_NEAR(TrailLateralDrop(R_WA.transpose() * (back.receiver.v_WB - back.tanker.v_WB)).x(), 1.0,
              kTolV);
}

TEST(ScenarioReceiver, KinematicsAreConsistentInATurn) {
  // the receiver closes and moves sideways while the tanker rolls into a turn: p, v, a of the
  // receiver's reference point must agree with finite differences through all the rotation terms
  const Scenario sc = LoadScenarioFromString(
      "tanker:\n  alpha_deg: 4\n  segments:\n"
      "    - {kind: turn, duration_s: 30, bank_deg: 25, roll_rate_deg_per_s: 5}\n"
      "receiver:\n  waypoints:\n"
      "    - {time_s: 0, probe_tld_m: [36, 2, 10]}\n"
      "    - {time_s: 30, probe_tld_m: [30, -1, 8]}\n",
      "s.yaml");
  const Config config = LoadConfig(kDefaultConfig);
  constexpr double kH = 1.0e-3;
  // h^2/6 |p'''|: the tanker's jerk V psi_ddot + V psi_dot^2 = g sec^2(phi) r + V psi_dot^2
  // = 1.23 m/s^3 at 25 deg; the receiver ~40 m from the tanker's reference point adds
  // r |w|^3 + 3 r |w||w'| + r |w''| < 0.1 m/s^3: bounded by 3 m/s^3; rounding eps |p| / h
  constexpr double kJerk = 3.0;
  constexpr double kTolV = kH * kH / 6.0 * kJerk + 4.0 * kEps * 8000.0 / kH;
  constexpr double kTolA = kH * kH / 6.0 * kJerk + 4.0 * kEps * 120.0 / kH;
  for (double t : {1.0, 2.5, 10.0, 28.0}) {  // rolling in, rolling in, holding, rolling out
    SCOPED_TRACE(t);
    const AircraftKinematics now =
        ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), t).receiver;
    const AircraftKinematics after =
        ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), t + kH).receiver;
    const AircraftKinematics before =
        ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), t - kH).receiver;
    EXPECT_LE(((after.p_WB - before.p_WB) / (2.0 * kH) - now.v_WB).norm(), kTolV);
    EXPECT_LE(((after.v_WB - before.v_WB) / (2.0 * kH) - now.a_WB).norm(), kTolA);
    EXPECT_EQ(now.pressure_altitude_m, -now.p_WB.z());
  }
}

TEST(ScenarioReceiver, KinematicsAreConsistentInARampedTurn) {
  // as above with roll ramps (0.625 s at 8 deg/s^2): w_dot now carries phi_ddot along the track
  // and frame A's rate its share d(offset)/d(phi) phi_ddot
  const Scenario sc = LoadScenarioFromString(
      "tanker:\n  alpha_deg: 4\n  segments:\n"
      "    - {kind: turn, duration_s: 30, bank_deg: 25, roll_rate_deg_per_s: 5,\n"
      "       roll_acceleration_deg_per_s2: 8}\n"
      "receiver:\n  waypoints:\n"
      "    - {time_s: 0, probe_tld_m: [36, 2, 10]}\n"
      "    - {time_s: 30, probe_tld_m: [30, -1, 8]}\n",
      "s.yaml");
  const Config config = LoadConfig(kDefaultConfig);
  constexpr double kH = 1.0e-3;
  // h^2/6 |p'''| as above; the ramps add r |w'''| + 3 r |w||w'| with |w'| <= phi_ddot + psi_ddot
  // = 0.16 rad/s^2 and r ~ 40 m: < 0.5 m/s^3, still within 3 m/s^3; rounding eps |p| / h
  constexpr double kJerk = 3.0;
  constexpr double kTolV = kH * kH / 6.0 * kJerk + 4.0 * kEps * 8000.0 / kH;
  constexpr double kTolA = kH * kH / 6.0 * kJerk + 4.0 * kEps * 120.0 / kH;
  // ramp up, constant rate, ramp down (5.0-5.625 s), hold, the roll-out's last ramp
  for (double t : {0.3, 2.5, 5.3, 10.0, 29.7}) {
    SCOPED_TRACE(t);
    const AircraftKinematics now =
        ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), t).receiver;
    const AircraftKinematics after =
        ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), t + kH).receiver;
    const AircraftKinematics before =
        ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), t - kH).receiver;
    EXPECT_LE(((after.p_WB - before.p_WB) / (2.0 * kH) - now.v_WB).norm(), kTolV);
    EXPECT_LE(((after.v_WB - before.v_WB) / (2.0 * kH) - now.a_WB).norm(), kTolA);
  }
}

TEST(ScenarioReceiver, InputsAtAllocatesNothing) {
  const Scenario sc = LoadScenarioFromString(
      "tanker:\n  segments:\n"
      "    - {kind: turn, duration_s: 30, bank_deg: 25, roll_rate_deg_per_s: 5}\n"
      "    - {kind: speed_change, duration_s: 10, target_airspeed_mps: 115}\n"
      "    - {kind: vertical_gust, duration_s: 10, gust_amplitude_m: 0.5, gust_period_s: 4}\n"
      "receiver:\n  waypoints:\n"
      "    - {time_s: 0, probe_tld_m: [36, 2, 10]}\n"
      "    - {time_s: 30, probe_tld_m: [30, -1, 8]}\n",
      "s.yaml");
  const Config config = LoadConfig(kDefaultConfig);
  double sum = 0.0;
  const test::AllocationCounter counter;
  for (int k = 0; k < 6000; ++k) {
    sum += ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), 0.01 * k).receiver.p_WB.x();
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace aar
