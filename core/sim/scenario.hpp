#pragma once
/// \file
/// Scenarios: the tanker's and the receiver's trajectories as functions of time. The files
/// (config/scenarios/*.yaml; format in docs/scenario_format.md) are read by the loading layer
/// (core/config/scenario_file.hpp); this is the trajectory itself. The same scenario drives
/// `aar_sim run` (offline) and `aar_player` (over DDS), so both see identical inputs.
/// PrepareScenario() is not real-time safe (throws ScenarioError); ScenarioInputsAt() is
/// (no allocation, noexcept) and a pure function of time.
///
/// Tanker (reference point T, flat Earth, NED): segments flown one after the other from the start
/// state (position, heading psi, true airspeed V); after the last, straight and level. The plan
/// ends with the run (duration_s): segments, or their parts, after it are not flown, and from
/// then on the tanker flies straight and level from its state at duration_s, so preparing a
/// scenario costs the run's length, not the segments' own durations.
///  - straight: \f$\dot p = V (\cos\psi, \sin\psi, 0)\f$.
///  - turn (coordinated, level, constant V): the wind-axis bank \f$\phi\f$ rolls in at the rate
///    r, holds, and rolls out at r so that the wings are level at the segment's end;
///    \f$\dot\psi = g \tan\phi / V\f$ (lift balances weight and supplies the centripetal force:
///    the steady coordinated turn of Stevens, Lewis & Johnson, Aircraft Control and Simulation),
///    \f$a = V\dot\psi\f$ toward the centre, radius \f$V^2/(g\tan\phi)\f$. Without a roll
///    acceleration the roll rate jumps to r at the start and end of each roll phase and psi is
///    closed form (\f$\int\tan = -\ln\cos\f$). With a roll acceleration \f$\ddot\phi_{max}\f$
///    each roll phase is a trapezoidal rate profile: |phi_dot| ramps up at the acceleration to r,
///    holds r, ramps down so that |phi| arrives exactly at |bank| (a triangle with peak rate
///    \f$\sqrt{\ddot\phi_{max}|\phi_{bank}|}\f$ when \f$r^2/\ddot\phi_{max} > |\phi_{bank}|\f$);
///    phi and phi_dot are continuous, phi_ddot is piecewise constant, and psi during the roll
///    phases is a table (Gauss-Legendre over the pieces of the profile, cubic Hermite with the
///    exact psi_dot). The position is a circular arc in the hold and, during the roll phases, a
///    table integrated at load time (0.01 s nodes, Gauss-Legendre) and read by cubic Hermite
///    interpolation; v is V along psi and a = V psi_dot toward the centre, from the exact phi.
///  - speed change: constant acceleration \f$(V_1 - V_0)/T\f$ along the track.
///  - vertical gust: straight and level; the reference point heaves by
///    \f$z = \tfrac{A}{2}(1 - \cos(2\pi\tau/T_g))\f$ for \f$\tau < T_g\f$ (peak A at T_g/2),
///    attitude and air data unchanged (a prescribed root excitation, not a gust-response model).
///  - heave / sway: straight and level; the reference point moves down (heave) or to the right of
///    the track (sway) by \f$h = A\,e(\tau) \sin(2\pi f \tau)\f$ for the segment's N cycles
///    \f$\tau < N/f\f$, then flies on on its track. The envelope e rises as
///    \f$(1 - \cos(\pi\tau/T_r))/2\f$ over the first \f$T_r\f$ = ramp_cycles / f and falls
///    as its mirror image over the last, so that h, its velocity and acceleration start and end
///    at zero (a smooth start and end).
///  - lateral offset: straight and level; the reference point moves to the right of the track by
///    \f$d\,S(\tau/T_r)\f$ over the ramp \f$T_r\f$, \f$S(u) = 10u^3 - 15u^4 + 6u^5\f$ (the
///    quintic with zero rate and acceleration at both ends), and stays offset.
///  Heave, sway and lateral offset move the tanker through still air: attitude unchanged, the
///  air data those of its velocity (TAS \f$|v|\f$, alpha and beta of v in T), so that the
///  hose meets the relative wind of the exit's motion (as `aar_sim response` with still air).
/// Attitude: \f$R_{WT} = R_z(\psi) R_x(\phi) R_y(\alpha)\f$ (heading, bank about the horizontal
/// velocity, the scenario's angle of attack as pitch above the velocity), so the air-relative
/// velocity in T has exactly angle of attack alpha and zero sideslip, as the air data say; in
/// straight flight this is Euler (0, alpha, psi). \f$\omega_W = \dot\psi e_z + \dot\phi R_z(\psi)
/// e_x\f$, w_WB_B = R_WT^T omega_W. In a bank the body x axis points atan(tan(alpha) sin(phi))
/// inside the track, and frame A (horizontal projection of body x) turns with it.
/// Air data: TAS V, alpha, beta 0, pressure altitude -p_W.z() (heave, sway and lateral offset:
/// those of the velocity, above).
///
/// Trajectory (a table of times, positions and Euler angles instead of the segments): the
/// spline of core/sim/tanker_trajectory.hpp gives p, v, a, the attitude and its rates; frame A
/// is the horizontal projection of body x, its heading rate and acceleration those of that
/// projection; air data: TAS |v|, alpha and beta of v in T (still air, no wind).
///
/// Receiver: the probe tip P moves in frame A along straight lines between the waypoints
/// (velocity in A piecewise constant, jumping at a waypoint; held before the first and after the
/// last); p_WP = p_WH + R_WA p_AP with the hose exit H at tanker.hose_exit_m in T; v and a include
/// the tanker's rotation (transport, centripetal and Coriolis terms). Attitude and rates are the
/// tanker's; p_WR = p_WP - R_WR probe_tip_m. Air data: the tanker's TAS, alpha, beta, and
/// pressure altitude -p_WR.z().

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/common/errors.hpp"
#include "core/sim/sim_io.hpp"
#include "core/sim/tanker_trajectory.hpp"

namespace aar {

/// Most segments a scenario may have [-].
inline constexpr std::size_t kMaxScenarioSegments = 256;
/// Most receiver waypoints [-].
inline constexpr std::size_t kMaxScenarioWaypoints = 1024;
/// Longest scenario and segment: one day [s].
inline constexpr double kMaxScenarioDuration_s = 86400.0;

/// Where a scenario's kinematics meet the aircraft.
struct ScenarioGeometry {
  Vec3 exit_T = Vec3(-2.5, 12.4, 1.3);       ///< hose exit H in the tanker body frame T [m]
  Vec3 probe_tip_R = Vec3(5.6, -0.7, -0.9);  ///< probe tip in the receiver body frame R [m]
  /// Receivers of another probe type (receiver.other_types) by id (0: unused entry) [-].
  std::array<std::uint32_t, kMaxSimReceivers> typed_ids{};
  /// Their probe tips in R [m].
  std::array<Vec3, kMaxSimReceivers> typed_tips_R{};
  /// The probe tip of receiver `id` in R: its entry of typed_ids, else probe_tip_R [m].
  [[nodiscard]] Vec3 ProbeTipOf(std::uint32_t id) const noexcept {
    for (std::size_t i = 0; i < typed_ids.size(); ++i) {
      if (id != 0 && typed_ids[i] == id) return typed_tips_R[i];
    }
    return probe_tip_R;
  }
};

/// One piece of the tanker's flight, flown after the previous one.
struct TankerSegment {
  /// What the tanker does during the segment.
  enum class Kind {
    kStraight,      ///< straight and level at constant speed
    kTurn,          ///< coordinated level turn: roll in at a rate, hold the bank, roll out
    kSpeedChange,   ///< level, constant acceleration to a new true airspeed
    kVerticalGust,  ///< straight and level; the tanker's reference point heaves (1 - cos) pulse
    kHeave,         ///< straight and level; a smoothly started sinusoid down, in still air
    kSway,          ///< straight and level; a smoothly started sinusoid right, in still air
    kLateralOffset  ///< straight and level; a smooth move right of the track by an offset
  };
  Kind kind = Kind::kStraight;   ///< type
  double duration_s = 0.0;       ///< length of the segment [s]
  double bank_rad = 0.0;         ///< kTurn: bank angle, right wing down > 0 (key bank_deg) [rad]
  double roll_rate_radps = 0.0;  ///< kTurn: roll-in/out rate (key roll_rate_deg_per_s) [rad/s]
  /// kTurn: roll acceleration of the trapezoidal rate profile (key roll_acceleration_deg_per_s2;
  /// 0 = key absent, the roll rate jumps) [rad/s^2]
  double roll_accel_radps2 = 0.0;
  double target_airspeed_mps = 0.0;  ///< kSpeedChange: speed at the end [m/s]
  double gust_amplitude_m = 0.0;     ///< kVerticalGust: peak heave, down > 0 [m]
  double gust_period_s = 0.0;        ///< kVerticalGust: pulse length [s]
  double amplitude_m = 0.0;          ///< kHeave (down > 0), kSway (right > 0): amplitude A [m]
  double frequency_hz = 0.0;         ///< kHeave, kSway: frequency f [Hz]
  int cycles = 0;                    ///< kHeave, kSway: whole cycles N [-]
  double ramp_cycles = 1.0;          ///< kHeave, kSway: cycles of the envelope's rise and fall [-]
  double offset_m = 0.0;             ///< kLateralOffset: offset d, right of the track > 0 [m]
  double ramp_s = 0.0;               ///< kLateralOffset: time of the move T_r [s]
};

/// The receiver's path: the probe tip relative to the hose exit in frame A, as (trail, lateral,
/// drop) waypoints reached at given times, flown in straight lines at constant speed between
/// them (a pre-contact position behind the basket, an approach at a closure speed with a lateral
/// offset, contact, back-off). Attitude: the tanker's (formation flight).
struct ReceiverPath {
  bool present = false;           ///< the scenario has a receiver
  std::uint32_t id = 2;           ///< its aircraft id
  std::vector<double> time_s;     ///< waypoint times, increasing [s]
  std::vector<Vec3> probe_tld_m;  ///< probe tip (trail, lateral, drop) from the exit [m]
};

/// The tanker's trajectory precomputed from a scenario's segments by PrepareScenario(): the
/// state at the start of every segment and, for each turn, position (and, with a roll
/// acceleration, heading) tables of the roll-in and roll-out phases (where the integrals have no
/// closed form). Not part of the file.
struct TankerPlan {
  /// The state at the start of a segment (entry `segments.size()`: after the last one).
  struct Start {
    double t_s = 0.0;           ///< start time [s]
    Vec3 p_W = Vec3::Zero();    ///< reference point [m]
    double heading_rad = 0.0;   ///< track (velocity) heading [rad]
    double airspeed_mps = 0.0;  ///< true airspeed [m/s]
  };
  /// Horizontal positions of one roll phase at even steps from its start, relative to the
  /// position at its start, for cubic Hermite interpolation with the exact velocity.
  struct RollTable {
    double step_s = 0.0;                ///< node spacing [s]
    std::vector<Eigen::Vector2d> p_NE;  ///< (north, east) offset of node k [m]
    std::vector<Eigen::Vector2d> v_NE;  ///< (north, east) velocity at node k [m/s]
    /// heading change at node k since the phase's start (turns with a roll acceleration only) [rad]
    std::vector<double> psi;
    /// heading rate at node k (turns with a roll acceleration only) [rad/s]
    std::vector<double> psi_rate;
  };
  std::vector<Start> starts;        ///< segments.size() + 1 entries
  std::vector<RollTable> roll_in;   ///< per segment (empty table unless a turn)
  std::vector<RollTable> roll_out;  ///< per segment (empty table unless a turn)
};

/// A loaded scenario.
struct Scenario {
  std::string source;                             ///< file it came from
  std::string description;                        ///< one line shown by the tools
  double duration_s = 60.0;                       ///< length of the run [s]
  Vec3 tanker_start_W = Vec3(0.0, 0.0, -3048.0);  ///< tanker reference point at t = 0 [m]
  double tanker_heading_rad = 0.0;                ///< heading at t = 0 (key heading_deg) [rad]
  double tanker_airspeed_mps = 110.0;             ///< true airspeed at t = 0 [m/s]
  double tanker_alpha_rad = 0.05;                 ///< angle of attack (key alpha_deg) [rad]
  std::uint32_t tanker_id = 1;                    ///< tanker aircraft id
  std::vector<TankerSegment> segments;  ///< flown one after the other; straight after the last
  /// A recorded tanker path (key tanker.trajectory_file) that replaces the segments and the start
  /// state: the tanker flies the table's spline (core/sim/tanker_trajectory.hpp), its air data
  /// those of its velocity through still air. Empty = the segments fly the tanker.
  TankerTrajectory trajectory;
  ReceiverPath receiver;  ///< the receiver, if any
  /// Configuration overrides ("dotted.key=value", as --set) the tools apply to the configuration
  /// before the command line's own --set options (which therefore win; see
  /// core/config/scenario_file.hpp).
  std::vector<std::string> config_overrides;
  TankerPlan plan;  ///< precomputed by PrepareScenario() (the file loader calls it)
};

/// A scenario that breaks one of its rules: the dotted key the rule concerns (as in the file)
/// and the rule, in one line.
class ScenarioError : public InputError {
 public:
  /// `key` ("tanker.segments[2].bank_deg"), `rule` (the message).
  ScenarioError(std::string key, const std::string& rule);
  /// The dotted key [-].
  [[nodiscard]] const std::string& key() const noexcept { return key_; }

 private:
  std::string key_;
};

/// Checks the ranges and cross rules of `scenario` (finite start state, segment parameters,
/// increasing waypoint times, distinct ids, ...). Throws ScenarioError naming the key. Not
/// real-time safe.
void CheckScenario(const Scenario& scenario);

/// Checks a scenario (CheckScenario; the message starts with its source, or "<scenario>") and
/// precomputes its tanker plan (call it after changing `segments`, the start state or the
/// receiver path). Throws ScenarioError. Not real-time safe.
void PrepareScenario(Scenario& scenario);

/// The simulator inputs at time `t_s` [s] for the hose exit and probe position of `geometry`.
/// Real-time safe, a pure function of its arguments. A scenario whose plan does not match its
/// segment count (not prepared) flies straight and level from its start state; a non-finite
/// `t_s` is taken as 0.
SimInputs ScenarioInputsAt(const Scenario& scenario, const ScenarioGeometry& geometry,
                           double t_s) noexcept;

}  // namespace aar
