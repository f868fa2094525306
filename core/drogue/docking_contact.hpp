#pragma once
/// \file
/// Probe-basket contact (DESIGN §4.11): the receivers' probes against the basket's canopy, rim,
/// throat and seat as a normal spring-damper with regularised Coulomb friction, integrated in
/// sub-steps inside one frame on the basket's local dynamics, with a swept test so that nothing
/// tunnels. It gives the contact force and its point of action on the basket, the F_i and x_0i
/// of seed eq. (9)(10), as the frame's impulse for the hose model, and finds the latch-plane
/// crossings the capture logic needs.
///
/// Normal law (Hunt & Crossley, "Coefficient of restitution interpreted as damping in
/// vibroimpact", J. Appl. Mech. 42 (1975) 440-445, with the linear spring of exponent 1):
///   f_n = k \delta (1 + \alpha \dot\delta) \ge 0,
/// \delta the penetration, k the surface's stiffness (rim, canopy, coupling), \alpha [s/m] the
/// damping; the force is zero at first touch (no jump) and the coefficient of restitution is the
/// exact solution of m v dv/d\delta = -k\delta(1 + \alpha v): G(v_in) = G(-v_out) with
/// G(v) = \alpha v - ln(1 + \alpha v), independent of k and m (HuntCrossleyRestitution()).
/// Friction: |f_t| = \mu f_n min(1, |v_t|/v_\varepsilon) against the slip v_t (Coulomb,
/// regularised below v_\varepsilon).
///
/// Local dynamics. Over one frame the basket is a rigid body at its coupling point x_0: its
/// velocity and angular velocity (v_0, \omega) change by G (J, H_0) under a contact impulse J
/// acting at r from x_0 (H_0 = r x J), G the 6x6 mobility (inverse mass at x_0: of a free rigid
/// basket, RigidBasketMobility(); of the hose model's basket in phase 2, \Phi M^{-1} \Phi^T; zero
/// for a rigidly held basket), and otherwise moves with the free accelerations the hose model
/// gives it. A probe is kinematic (inverse mass 0: the aircraft) or, for tests, a free point mass.
///
/// Integration (why it is stable at every frame rate). Each sub-step h solves the normal impulse
/// implicitly by the discrete gradient of U = k \delta_+^2 / 2 and the midpoint rule,
///   P_n = h [ (U(\delta^+) - U(\delta^-)) / (\delta^+ - \delta^-) + k \alpha \bar\delta \bar s
///   ]_+, \delta^+ = \delta^- + h \bar s,  \bar s = s^- + (\Delta s_{free} - w_n P_n) / 2,
/// (\bar s the midpoint approach rate, w_n the effective inverse mass along the normal, \bar\delta
/// the mean of \delta_+), a scalar monotone equation solved by safeguarded Newton iteration. Its
/// work is P_n \bar s = U(\delta^+) - U(\delta^-) + h k \alpha \bar\delta \bar s^2 exactly: the
/// spring stores and returns energy to round-off and the damping only removes it, whatever h
/// (O. Gonzalez, "Time integration and discrete Hamiltonian systems", J. Nonlinear Sci. 6 (1996)
/// 449-467), including the step in which the contact starts or ends. Friction is solved in the
/// same step from the midpoint slip and never reverses it, so its work is never positive. The
/// sub-step only sets accuracy: h \le \theta / \omega with \omega = (k w_n)^{1/2} the contact's
/// frequency (\theta = substep_phase), and the relative travel per sub-step at most
/// substep_travel of the smallest probe or rim radius. Swept test: from the frame start (and after
/// every separation) the probes' paths relative to the basket are advanced conservatively
/// (SweptProbe()) to the first possible touch, so the free part of the frame costs one test and a
/// tip crossing the rim within one frame is caught. A frame in which no probe can come near the
/// basket costs less still: when the distance of every probe's shaft from a sphere about the
/// basket's surfaces exceeds the frame's relative travel, the probe's radius and the margins,
/// and its tip's path stays clear of the seat's bore, the frame is the free motion without a
/// search (the same result to the bit: the search would find nothing and each swept test end in
/// its first step). Several probes and the two contacts of one
/// probe (tip against canopy, throat or seat; tip or shaft against the rim) are coupled through
/// the basket's mobility and solved together by projected Gauss-Seidel sweeps.
///
/// Hand-over to the hose model: the frame's impulse J and angular impulse H about the moving x_0,
/// their mean force F_i = J/dt and moment M = H/dt with the point of action x_0i = F x M/|F|^2
/// (the point nearest to x_0 on the line of action; exact when M is normal to F), and their first
/// moments about the frame end, S = \sum (t_end - t) dJ, which give the position change the
/// impulse causes by the end of the frame (G S) for a position-consistent hand-over.
///
/// Valid range: contacts shorter than the hose's periods (the mobility is the instantaneous
/// response), probe axis and basket pose of any angle, closure speeds far beyond 5 m/s.
/// Time step: none for stability; the frame is sub-stepped as above (at most max_substeps).
/// Real-time safe (noexcept, no allocation).

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "core/common/frames.hpp"
#include "core/drogue/docking_geometry.hpp"

namespace aar {

/// Largest number of probes (receivers) the contact model handles at once (node.receiver_ids).
inline constexpr int kMaxDockingProbes = 8;
/// Largest number of probe types (receiver types) [-].
inline constexpr int kMaxProbeTypes = 8;
/// Largest number of contact sub-steps in one frame [-].
inline constexpr int kMaxContactSubsteps = 1024;
/// Contacts of one probe: tip against canopy, throat or seat; tip or shaft against the rim [-].
inline constexpr int kContactsPerProbe = 2;
/// Largest number of simultaneous contacts [-].
inline constexpr int kMaxDockingContacts = kMaxDockingProbes * kContactsPerProbe;

/// The basket's 6x6 mobility at its coupling point: (dv_0, d\omega) = G (J, H_0), blocks
/// [1/kg, 1/(kg m); 1/(kg m), 1/(kg m^2)], in A.
using BasketMobility = Eigen::Matrix<double, 6, 6>;

/// Contact parameters (validated, immutable).
struct DockingContactParams {
  BasketGeometry basket;                                    ///< the basket's surfaces
  std::array<ProbeGeometry, kMaxProbeTypes> probe_types{};  ///< probes by receiver type
  int probe_type_count = 1;                                 ///< probe types in use [-]
  double rim_stiffness = 1.0e5;                             ///< k of the rim [N/m]
  double canopy_stiffness = 3.0e4;                          ///< k of the canopy [N/m]
  double coupling_stiffness = 3.0e5;                        ///< k of the throat bore and seat [N/m]
  double damping = 1.0;                                     ///< Hunt-Crossley alpha [s/m]
  double friction_coefficient = 0.3;                        ///< Coulomb mu [-]
  double friction_speed = 0.01;                             ///< regularisation speed v_eps [m/s]
  double substep_phase = 0.5;                               ///< largest omega h per sub-step [rad]
  double substep_travel = 0.25;            ///< largest travel per sub-step / smallest radius [-]
  int max_substeps = kMaxContactSubsteps;  ///< sub-steps per frame at most [-]
};

/// "" when `params` are usable, otherwise one line naming the first bad value.
const char* CheckDockingContactParams(const DockingContactParams& params) noexcept;

/// Ratio of rebound to impact speed of the Hunt-Crossley law with damping `alpha` [s/m] at the
/// impact speed `speed` [m/s] (exact, see the file comment) [-]. Real-time safe.
double HuntCrossleyRestitution(double alpha, double speed) noexcept;

/// The damping alpha [s/m] that gives restitution `restitution` in (0, 1] at impact speed
/// `speed` [m/s] > 0 (inverse of HuntCrossleyRestitution()). Real-time safe.
double HuntCrossleyDamping(double restitution, double speed) noexcept;

/// Mobility of a free rigid basket of mass `mass` [kg] with its CG at `cg_A` [m] from the
/// coupling point and inertia `inertia_cg_A` [kg m^2] about the CG (both in A). Real-time safe.
BasketMobility RigidBasketMobility(double mass, const Vec3& cg_A,
                                   const Mat3& inertia_cg_A) noexcept;

/// The basket's pose and motion at the frame start, in the hose frame A.
struct BasketMotion {
  Vec3 p_AD = Vec3::Zero();       ///< coupling point x_0 [m]
  Mat3 R_AD = Mat3::Identity();   ///< basket axes in A (columns x_D, y_D, z_D) [-]
  Vec3 v_AD = Vec3::Zero();       ///< velocity of x_0 relative to A [m/s]
  Vec3 w_AD_A = Vec3::Zero();     ///< angular velocity relative to A, in A [rad/s]
  Vec3 a_free_AD = Vec3::Zero();  ///< acceleration of x_0 without contact [m/s^2]
  Vec3 dw_free_A = Vec3::Zero();  ///< angular acceleration without contact [rad/s^2]
  BasketMobility mobility = BasketMobility::Zero();  ///< G (zero: held rigidly)
};

/// One probe's pose and motion at the frame start, in A.
struct ProbeMotion {
  bool active = false;          ///< takes part in contact this frame
  int type = 0;                 ///< index into DockingContactParams::probe_types [-]
  Vec3 p_AP = Vec3::Zero();     ///< tip centre [m]
  Vec3 v_AP = Vec3::Zero();     ///< its velocity relative to A [m/s]
  Vec3 a_AP = Vec3::Zero();     ///< its acceleration (without contact) [m/s^2]
  Vec3 axis_A = Vec3::UnitX();  ///< unit forward probe axis [-]
  Vec3 w_AP_A = Vec3::Zero();   ///< the probe's angular velocity, in A [rad/s]
  double inverse_mass = 0.0;    ///< 0: kinematic (the aircraft); > 0: a free point mass [1/kg]
  bool capture_armed = false;   ///< may latch when its tip centre crosses the latch plane
};

/// What one contact step takes.
struct DockingContactInputs {
  BasketMotion basket;                                  ///< the basket
  int probe_count = 0;                                  ///< probes in `probes` [-]
  std::array<ProbeMotion, kMaxDockingProbes> probes{};  ///< the probes
  double capture_min_closure_speed = 1.0;  ///< slowest closure into the coupling that latches [m/s]
};

/// Contact state carried between frames.
struct DockingContactState {
  /// Side of the canopy each probe's tip is kept on while it touches or nears it (+1 outside,
  /// -1 inside, 0 free: from the geometry) [-].
  std::array<std::int8_t, kMaxDockingProbes> canopy_side{};
};

/// The frame's contact loads on the basket, in A.
struct ContactLoads {
  Vec3 impulse_A = Vec3::Zero();                 ///< J: impulse on the basket [N s]
  Vec3 angular_impulse_A = Vec3::Zero();         ///< H: about the (moving) coupling point [N m s]
  Vec3 impulse_moment_A = Vec3::Zero();          ///< S: sum of (t_end - t) dJ [N s^2]
  Vec3 angular_impulse_moment_A = Vec3::Zero();  ///< the same of H [N m s^2]
  Vec3 force_A = Vec3::Zero();                   ///< F_i = J / dt [N]
  Vec3 moment_A = Vec3::Zero();                  ///< M = H / dt about x_0 [N m]
  Vec3 point_A = Vec3::Zero();                   ///< x_0i = F x M / |F|^2, from x_0 [m]
  double peak_force_N = 0.0;                     ///< largest contact force in a sub-step [N]
  double work_J = 0.0;  ///< work of the contact forces on the relative motion [J]
};

/// One probe's contact and latch-plane record over the frame.
struct ProbeContactReport {
  bool touched = false;                                ///< a contact force acted
  BasketFeature first_feature = BasketFeature::kNone;  ///< the surface first touched
  ProbePart first_part = ProbePart::kTip;              ///< the probe part first touching
  double first_time_s = 0.0;                           ///< onset, from the frame start [s]
  double first_closure_speed_mps = 0.0;     ///< approach speed along the normal at the onset [m/s]
  Vec3 first_point_A = Vec3::Zero();        ///< the first contact point (from the hose exit) [m]
  Vec3 impulse_A = Vec3::Zero();            ///< impulse of this probe on the basket [N s]
  double peak_force_N = 0.0;                ///< its largest contact force [N]
  bool crossed_latch_plane = false;         ///< the tip centre crossed x = 0 inside the throat
  double crossing_time_s = 0.0;             ///< when, from the frame start [s]
  double crossing_offset_m = 0.0;           ///< its distance from the basket axis there [m]
  double crossing_closure_speed_mps = 0.0;  ///< its speed into the coupling along x_D [m/s]
  bool captured = false;                    ///< it latched (capture_armed, offset, speed)
};

/// Outcome of a contact step.
enum class DockingContactStatus {
  kOk,            ///< stepped
  kSubstepLimit,  ///< stepped, but max_substeps bound the sub-step (less accurate, still stable)
  kNonFinite,     ///< the local state turned non-finite: loads zeroed
  kBadInput,      ///< an input was not finite or out of range: nothing done
};

/// Name of a status ("ok", "substep_limit", ...).
const char* DockingContactStatusName(DockingContactStatus status) noexcept;

/// Everything a contact step gives back.
struct DockingContactResult {
  DockingContactStatus status = DockingContactStatus::kOk;  ///< outcome
  int substeps = 0;                                         ///< contact sub-steps taken [-]
  int sweeps = 0;  ///< swept tests run (none in a frame the bounds clear: see the file comment) [-]
  double end_time_s = 0.0;  ///< where the integration stopped: dt, or the capture [s]
  int captured_probe = -1;  ///< index of the probe that latched (-1: none) [-]
  ContactLoads loads;       ///< the loads on the basket
  std::array<ProbeContactReport, kMaxDockingProbes> probes{};  ///< per probe
  BasketMotion basket_end;  ///< the local model's basket at end_time_s
  std::array<ProbeMotion, kMaxDockingProbes> probes_end{};  ///< the probes at end_time_s
};

/// One active contact of a sub-step (workspace record).
struct ContactPoint {
  int probe = 0;                                 ///< probe index [-]
  BasketFeature feature = BasketFeature::kNone;  ///< surface
  ProbePart part = ProbePart::kTip;              ///< probe part
  double stiffness = 0.0;                        ///< k [N/m]
  double depth = 0.0;                            ///< penetration at the sub-step start [m]
  Vec3 normal_A = Vec3::UnitX();                 ///< unit normal towards the probe [-]
  Vec3 r_A = Vec3::Zero();                       ///< contact point from x_0 [m]
  Vec3 u_A = Vec3::Zero();        ///< probe point velocity relative to the basket point [m/s]
  Vec3 du_free_A = Vec3::Zero();  ///< its change over the sub-step without contact [m/s]
  Eigen::Matrix<double, 6, 3> g_jt = Eigen::Matrix<double, 6, 3>::Zero();  ///< G J^T
  Mat3 w_self = Mat3::Zero();     ///< own block of the Delassus matrix [1/kg]
  Vec3 impulse_A = Vec3::Zero();  ///< impulse on the probe this sub-step [N s]
  double normal_impulse = 0.0;    ///< its normal part [N s]
  double approach_rate = 0.0;     ///< midpoint approach rate s-bar [m/s]
};

/// Scratch of a contact step (sized at compile time).
struct DockingContactWorkspace {
  std::array<ContactPoint, kMaxDockingContacts> contacts{};  ///< this sub-step's contacts
  int contact_count = 0;                                     ///< contacts in use [-]
};

/// The instantaneous contact loads of the same surfaces and law, for a model that integrates
/// the contact itself at an adaptive step (the nonlinear reference model): f_n = k \delta
/// (1 + \alpha \dot\delta)_+ along each contact normal and f_t = -\mu f_n min(1, |v_t| /
/// v_\varepsilon) \hat v_t, in A.
struct ContactForces {
  Vec3 force_A = Vec3::Zero();                     ///< on the basket [N]
  Vec3 moment_A = Vec3::Zero();                    ///< on the basket about its coupling point [N m]
  Vec3 point_A = Vec3::Zero();                     ///< point of action F x M / |F|^2 from x_0 [m]
  std::array<Vec3, kMaxDockingProbes> on_probe_A;  ///< on each probe (zeroed by the call) [N]
  int contacts = 0;                                ///< contacts acting [-]
  double power_W = 0.0;  ///< power of the contact forces on the relative motion [W]
};

/// Contact loads at the pose and motion of `basket` and the first `probe_count` of `probes`
/// (active ones only), the canopy sides taken from `state`. Real-time safe.
ContactForces ContactForcesAt(const DockingContactParams& params, const DockingContactState& state,
                              const BasketMotion& basket, int probe_count,
                              const std::array<ProbeMotion, kMaxDockingProbes>& probes) noexcept;

/// Holds or frees each probe's canopy side for the pose given (what StepDockingContact does
/// every sub-step), for callers of ContactForcesAt between their steps. Real-time safe.
void UpdateCanopySides(const DockingContactParams& params, DockingContactState& state,
                       const BasketMotion& basket, int probe_count,
                       const std::array<ProbeMotion, kMaxDockingProbes>& probes) noexcept;

/// Integrates the probes' contacts with the basket over one frame of `dt` [s] from the motion in
/// `in` (see the file comment); `state` carries the canopy sides. Stops at the first capture of
/// a capture_armed probe whose tip centre crosses the latch plane within the capture radius at
/// no less than in.capture_min_closure_speed. Real-time safe.
DockingContactStatus StepDockingContact(const DockingContactParams& params,
                                        DockingContactState& state,
                                        DockingContactWorkspace& workspace,
                                        const DockingContactInputs& in, double dt,
                                        DockingContactResult& out) noexcept;

}  // namespace aar
