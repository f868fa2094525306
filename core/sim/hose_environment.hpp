#pragma once
/// \file
/// What surrounds the hose: the motion of the hose frame A (carried by the tanker) and the air
/// velocity the hose feels (free stream at the tanker's actual airspeed, wing-tip vortices,
/// slipstreams, the receiver's bow wave, turbulence: core/flow/flow_field.hpp). Shared by the
/// modal model and the reference model so that both see the same environment.
///
/// Frame A (core/common/frames.hpp) has its origin at the hose exit H, fixed in the tanker at
/// r_TH; its axes follow the tanker's levelled heading psi, so it turns at w_A = psi_dot z_A.
/// With the tanker's angular velocity w (in W) and r = R_WT r_TH:
///   v_WH = v_WT + w x r,  a_WH = a_WT + w_dot x r + w x (w x r),
///   psi_dot = (h_x \dot h_y - h_y \dot h_x)/(h_x^2 + h_y^2), h = horizontal part of R_WT x_T.
/// The angular accelerations w_dot and psi_ddot are backward differences over one frame (the
/// inputs carry rates only); the first frame after a reset takes them as zero.
/// Air: u(p) = air velocity relative to the tanker's translating reference point (flow field, in
/// T, free stream from the actual TAS, alpha, beta); relative to A's translating origin it is
/// u - (v_WH - v_WT), expressed in A. Real-time safe except construction.

#include <memory>
#include <span>

#include "core/flow/flow_field.hpp"
#include "core/flow/turbulence.hpp"
#include "core/sim/sim_io.hpp"
#include "core/sim/sim_params.hpp"

namespace aar {

/// Kinematics of frame A for one frame.
struct HoseFrame {
  Vec3 p_WH = Vec3::Zero();      ///< exit in W [m]
  Vec3 v_WH = Vec3::Zero();      ///< its velocity in W [m/s]
  Vec3 a_WH = Vec3::Zero();      ///< its acceleration in W [m/s^2]
  Mat3 R_WA = Mat3::Identity();  ///< A -> W
  Mat3 R_TA = Mat3::Identity();  ///< A -> T
  Vec3 w_A = Vec3::Zero();       ///< angular velocity of A in W, in A [rad/s]
  Vec3 dw_A = Vec3::Zero();      ///< its rate, in A [rad/s^2]
  Vec3 w_WT_W = Vec3::Zero();    ///< tanker angular velocity in W [rad/s]
  double heading_rate = 0.0;     ///< psi_dot [rad/s]
  /// The hose's root less the exit, in A: zero, or the retraction of a reel that has taken hose
  /// in (RootFrame); p_WH, v_WH and a_WH are then the root's [m]
  Vec3 root_offset_A = Vec3::Zero();
};

/// What the environment integrates or remembers from frame to frame (a copyable value).
struct EnvironmentState {
  bool has_previous = false;   ///< a previous frame exists (rates can be differenced)
  Vec3 w_WT_W = Vec3::Zero();  ///< tanker angular velocity of the previous frame [rad/s]
  double heading_rate = 0.0;   ///< psi_dot of the previous frame [rad/s]
  DrydenState turbulence;      ///< Dryden gust state (empty when turbulence is off)
};

/// Scratch of HoseEnvironment::Air() (one per caller thread; sized at compile time).
struct EnvironmentWorkspace {
  FlowFieldWorkspace flow;                                 ///< the flow field's scratch
  std::array<Vec3, kMaxFlowPoints> p_T{};                  ///< the points in T [m]
  std::array<FlowTermIncrements, kMaxFlowPoints> terms{};  ///< each term at each point [m/s]
};

/// The environment of one hose: immutable after construction, so one environment serves any
/// number of callers at once, each with its own EnvironmentState and EnvironmentWorkspace.
class HoseEnvironment {
 public:
  /// From validated parameters (flow field, hose exit, frame step). Not real-time safe.
  explicit HoseEnvironment(EnvironmentParams params);

  /// A fresh state (turbulence drawn from its seed). Not real-time safe (allocates the history).
  [[nodiscard]] EnvironmentState MakeState() const;
  /// A fresh state with the turbulence drawn from `turbulence_seed` instead of the parameters'
  /// seed (DrydenTurbulence::MakeState(seed)). Not real-time safe.
  [[nodiscard]] EnvironmentState MakeState(std::uint64_t turbulence_seed) const;

  /// Frame A for the tanker state `tanker` after the frame described by `state`. Real-time safe.
  [[nodiscard]] HoseFrame Frame(const AircraftKinematics& tanker,
                                const EnvironmentState& state) const noexcept;

  /// Air velocity relative to A's translating origin, in A [m/s], at `p_A` [m] from it (the
  /// exit, moved by frame.root_offset_A) (at most
  /// kMaxFlowPoints); `with_gusts` false leaves the turbulence out (the mean field, for steady
  /// states). Returns false (and writes zeros) on a flow-field failure. Real-time safe.
  bool Air(const SimInputs& inputs, const HoseFrame& frame, const EnvironmentState& state,
           EnvironmentWorkspace& workspace, std::span<const Vec3> p_A, std::span<Vec3> air_A,
           bool with_gusts = true) const noexcept;

  /// Moves `state` on by one frame with `frame` (rates for the next differences, turbulence).
  /// Real-time safe.
  void Advance(const HoseFrame& frame, EnvironmentState& state) const noexcept;

  /// The hose exit in T [m].
  [[nodiscard]] const Vec3& exit_T() const noexcept { return params_.exit_T; }
  /// Frame step [s].
  [[nodiscard]] double dt() const noexcept { return params_.dt_s; }
  /// Flow-field parameters.
  [[nodiscard]] const FlowFieldParams& flow() const noexcept { return params_.flow; }
  /// All parameters.
  [[nodiscard]] const EnvironmentParams& params() const noexcept { return params_; }

 private:
  EnvironmentParams params_;
};

/// Frame A `dt` [s] after `frame`: the exit moved on with its acceleration held
/// (p + v dt + a dt^2 / 2, v + a dt), A turned at its angular velocity and that at its rate held,
/// the motion a step integrates the hose in. The outputs of a step place the hose in it, so that
/// every world quantity of a step is at its end. Real-time safe.
[[nodiscard]] HoseFrame FrameAfter(const HoseFrame& frame, double dt) noexcept;

/// `exit_frame` (origin at the exit) with its origin moved to the hose's root at `offset_A` [m]
/// from the exit, moving relative to A at `rate_A` [m/s] with `acceleration_A` [m/s^2] (a reel
/// that takes hose in retracts the root along the exit tangent, core/sim/modal_simulator.hpp):
///   p = p_WH + R_WA d,  v = v_WH + R_WA (d' + w x d),
///   a = a_WH + R_WA (d'' + 2 w x d' + w' x d + w x (w x d)),
/// with A's axes and rates unchanged and root_offset_A = d. Real-time safe.
[[nodiscard]] HoseFrame RootFrame(const HoseFrame& exit_frame, const Vec3& offset_A,
                                  const Vec3& rate_A, const Vec3& acceleration_A) noexcept;

/// True when every value of `k` is finite (a step's input check). Real-time safe.
bool KinematicsFinite(const AircraftKinematics& k) noexcept;

/// The inputs of steady, straight and level flight at `flight`: the tanker at its altitude above
/// the origin, heading north, pitched by its angle of attack, no receiver. Real-time safe.
SimInputs SteadyFlightInputs(const FlightCondition& flight) noexcept;

}  // namespace aar
