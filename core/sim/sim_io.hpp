#pragma once
/// \file
/// What the assembled simulator (DESIGN §4.12) takes each step and what it gives back. Plain
/// values with fixed capacity: copying them allocates nothing.

#include <array>
#include <cstdint>

#include "core/common/frames.hpp"
#include "core/drogue/docking.hpp"
#include "core/hose/basis.hpp"

namespace aar {

/// The state of one aircraft at the frame time, as the simulator needs it (already validated
/// and dead-reckoned by the caller; the node does that, a scenario gives it exactly).
struct AircraftKinematics {
  Vec3 p_WB = Vec3::Zero();          ///< body reference point in W (NED) [m]
  Vec3 v_WB = Vec3::Zero();          ///< its velocity in W [m/s]
  Vec3 a_WB = Vec3::Zero();          ///< its acceleration in W [m/s^2]
  Quat q_WB = Quat::Identity();      ///< attitude, B -> W [-]
  Vec3 w_WB_B = Vec3::Zero();        ///< angular rate, in B [rad/s]
  double true_airspeed_mps = 0.0;    ///< TAS [m/s]
  double alpha_rad = 0.0;            ///< angle of attack [rad]
  double beta_rad = 0.0;             ///< sideslip [rad]
  double pressure_altitude_m = 0.0;  ///< [m]
};

/// Largest number of receivers one step takes, the nearest and the others (node.receiver_ids).
inline constexpr int kMaxSimReceivers = kMaxDockingProbes;

/// A tracked receiver besides the nearest one.
struct TrackedReceiver {
  std::uint32_t id = 0;           ///< its id (not 0)
  AircraftKinematics kinematics;  ///< its state at the frame time
};

/// Inputs of one simulator step. Fixed capacity: copying it allocates nothing.
struct SimInputs {
  AircraftKinematics tanker;      ///< the tanker
  bool receiver_present = false;  ///< a receiver is tracked this frame
  /// The nearest receiver (when present): its bow wave acts on the hose and its probe docks.
  AircraftKinematics receiver;
  std::uint32_t receiver_id = 0;  ///< its id (0 = none)
  /// The other tracked receivers in use [-]: their probes dock too (contact, capture), their
  /// bow waves are left out.
  int other_receiver_count = 0;
  std::array<TrackedReceiver, kMaxSimReceivers - 1> other_receivers{};  ///< those receivers
  bool freeze = false;  ///< hold the hose where it is (stale input, operator)
};

/// How a step went. Anything but kOk leaves the state as it was before the step.
enum class SimStatus {
  kOk,             ///< stepped
  kNonFinite,      ///< the new state was not finite: rejected
  kOutOfRange,     ///< the new state left the model's valid range: rejected
  kSolverFailure,  ///< the integrator failed: rejected
  kBadInput,       ///< an input was not finite: step skipped
};

/// Name of a status ("ok", "non_finite", ...).
const char* SimStatusName(SimStatus status) noexcept;

/// Coupling state of the basket and the receiver's probe (docking, DESIGN §4.11).
enum class CouplingState {
  kFree,     ///< no contact
  kContact,  ///< probe touching the canopy or rim
  kCoupled,  ///< probe captured
};

/// Modal coefficients of one direction (seed system (6)).
struct DirectionCoefficients {
  int n = 0;                                          ///< functions in use [-]
  std::array<double, kMaxModesPerDirection> c{};      ///< c_k [m]
  std::array<double, kMaxModesPerDirection> c_dot{};  ///< dc_k/dt [m/s]
};

/// Everything the simulator publishes after a step. Every quantity is at the end of the step,
/// the instant sim_time_s: the hose and basket in W are placed from the exit and frame A of that
/// instant (the inputs of the step's start carried on over the step, FrameAfter), so that a
/// picture of the tanker at sim_time_s and of the hose fit together.
struct SimOutputs {
  double sim_time_s = 0.0;            ///< time at the end of the step [s]
  std::uint64_t frame = 0;            ///< steps taken since reset [-]
  std::uint32_t model_revision = 1;   ///< revision of the hose description in use [-]
  SimStatus status = SimStatus::kOk;  ///< outcome of the last step
  Vec3 p_WH = Vec3::Zero();           ///< hose root (exit) in W [m]
  Quat q_WA = Quat::Identity();       ///< hose frame A -> W [-]
  Vec3 v_WH = Vec3::Zero();           ///< root velocity in W [m/s]
  /// Coefficients along the steady tangent, in-plane normal and binormal.
  std::array<DirectionCoefficients, 3> coefficients{};
  Vec3 p_WD = Vec3::Zero();      ///< basket coupling point in W [m]
  Quat q_WD = Quat::Identity();  ///< basket attitude, D -> W [-]
  Vec3 v_WD = Vec3::Zero();      ///< coupling point velocity in W [m/s]
  Vec3 w_WD_D = Vec3::Zero();    ///< basket angular rate, in D [rad/s]
  Vec3 p_AD = Vec3::Zero();      ///< coupling point in A, from the exit [m]
  double hose_length_m = 0.0;    ///< deployed length [m]
  double tension_root_N = 0.0;   ///< tension at the root [N]
  /// The least tension along the hose [N]: the reference's least segment tension (where it
  /// goes slack: docs/validation.md section 5); the modal model reports its root tension here.
  double least_tension_N = 0.0;
  /// The modal model leaves its validity: its root tension is below slack_tension_fraction of
  /// the steady root tension of its linearisation, so a hose that the linear model keeps taut is
  /// predicted to go slack (the reference, which models slack, never sets it) [-].
  bool slack_predicted = false;
  CouplingState coupling = CouplingState::kFree;  ///< docking state [-]
  std::uint32_t coupled_receiver_id = 0;          ///< the latched receiver (0: none)
  Vec3 contact_force_A = Vec3::Zero();  ///< mean contact and coupling force on the basket, in A [N]
  DockingEventBuffer coupling_events;   ///< the docking events of the last step, in order
  DockingCounters docking;              ///< docking history since reset
  /// Largest root tension since the last capture (the model's estimate; 0 before any) [N].
  double coupled_peak_tension_N = 0.0;
};

/// Largest number of samples of the hose description along s.
inline constexpr int kMaxDescriptionSamples = 129;

/// The once-published description an image generator needs to turn coefficients into a curve
/// (the contents of the DDS HoseModel; see tools/ig/aar_hose_ig.h for the reconstruction).
struct HoseDescriptionData {
  std::uint32_t revision = 1;      ///< increases on every re-linearisation [-]
  double length_m = 0.0;           ///< hose length L [m]
  bool normal_mode_basis = false;  ///< basis kind: eigenfunctions or normal modes [-]
  RootCondition root_condition = RootCondition::kPinned;  ///< root boundary condition [-]
  std::array<int, 3> n_modes{};                           ///< functions per direction (t, n, b) [-]
  std::array<std::array<double, kMaxModesPerDirection>, 3> beta{};  ///< characteristic roots [-]
  int n_samples = 0;                                                ///< samples in use [-]
  std::array<double, kMaxDescriptionSamples> s_m{};    ///< arc length of each sample [m]
  std::array<Vec3, kMaxDescriptionSamples> p_ref_A{};  ///< steady shape in A [m]
  /// Unit tangent, in-plane normal and binormal of the steady shape at each sample, in A [-].
  std::array<std::array<Vec3, kMaxDescriptionSamples>, 3> frame_A{};
  /// Basis functions B_{d,k}(s_j) per direction d (t, n, b) [-].
  std::array<std::array<std::array<float, kMaxDescriptionSamples>, kMaxModesPerDirection>, 3>
      basis{};
  double drogue_radius_m = 0.0;  ///< basket base radius R [m]
};

}  // namespace aar
