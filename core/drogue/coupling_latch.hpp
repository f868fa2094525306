#pragma once
/// \file
/// The coupling's latch as a state machine (DESIGN §4.11): free or coupled, with the capture
/// decision when a probe's tip centre crosses the latch plane and the release decision from the
/// force the coupling holds the probe with. Every transition is a DockingEvent.
///
/// Capture (at a latch-plane crossing inside the throat, found by the contact model):
///   latched  iff  offset <= r_capture  and  v_closure >= v_min,
/// and a latch with v_closure > v_max raises a hose whip risk (the closure outruns what the
/// window allows: kHoseWhipWarning with the capture). Too slow does not latch: the seat stops the
/// tip and it slides back out; an off-centre tip never reaches the plane inside the capture
/// radius and only deflects the basket by contact.
/// Release (evaluated every frame while coupled, with the force F the coupling exerts on the
/// probe; x_D the basket axis, F_a = F . x_D the pull-out force, \theta the pull's angle from
/// x_D):
///   breakaway   if F_angled >= F_breakaway (an excessive force on the weak link),
///               or F_angled >= F_disconnect and \theta > \theta_cone (a pull at an angle);
///               F_angled = |F| for a pull, F_a >= 0, and its lateral part for a push: the
///               coupling's seat takes the probe's push along the axis (as in a push-in or the
///               closure left at a capture) and the nozzle's weak link fails in shear and
///               bending, so pushing the basket along the axis never releases it;
///   disconnect  if F_a >= F_disconnect and \theta <= \theta_cone (a back-out).
/// The release happens in the frame whose force first crosses the threshold; its event time is
/// where the linear interpolation of the force between the last two frames crosses it.
///
/// Sources: the closure window and release logic follow the probe-and-drogue practice described
/// in the Aerial Refueling Systems Advisory Group's probe/drogue guidance (ARSAG document
/// 04-06-18, 2018) and NATO ATP-56; the numbers are configuration (config/c130_gripen.yaml).
/// Valid range: any force and angle. Algebraic, no time-step limit. Real-time safe.

#include <array>
#include <cstdint>

#include "core/common/frames.hpp"
#include "core/drogue/coupling_events.hpp"

namespace aar {

/// Latch parameters (validated, immutable).
struct CouplingLatchParams {
  double min_closure_speed = 1.0;    ///< slowest closure into the coupling that latches [m/s]
  double max_closure_speed = 2.6;    ///< fastest closure without a whip risk [m/s]
  double disconnect_force = 1800.0;  ///< pull-out force of a normal disconnect [N]
  double breakaway_force = 4500.0;   ///< pull, or a push's lateral part, that breaks away [N]
  double breakaway_cone = 0.5235987755982988;  ///< largest pull angle of a disconnect [rad]
};

/// "" when `params` are usable, otherwise one line naming the first bad value.
const char* CheckCouplingLatchParams(const CouplingLatchParams& params) noexcept;

/// Outcome of a latch-plane crossing.
struct CaptureDecision {
  bool latched = false;    ///< the latch engages
  bool whip_risk = false;  ///< it engages above the closure window
};

/// The capture decision for a crossing at `offset_m` [m] from the axis and closure speed
/// `closure_mps` [m/s], with capture radius `capture_radius_m` [m]. Real-time safe.
CaptureDecision DecideCapture(const CouplingLatchParams& params, double capture_radius_m,
                              double offset_m, double closure_mps) noexcept;

/// How a latch let go.
enum class LatchRelease : std::uint8_t {
  kNone,        ///< still coupled (or was not)
  kDisconnect,  ///< a back-out at the pull-out force
  kBreakaway,   ///< an angled or excessive pull
};

/// The latch's state, carried between frames.
struct CouplingLatchState {
  bool coupled = false;              ///< a probe is latched
  int probe = -1;                    ///< its slot [-]
  std::uint32_t receiver_id = 0;     ///< its receiver
  double coupled_since_s = 0.0;      ///< capture time [s]
  bool has_force = false;            ///< a force was seen since the capture
  Vec3 last_force_A = Vec3::Zero();  ///< the coupling's force on the probe last frame [N]
};

/// A capture found by the contact model.
struct CaptureInputs {
  int probe = 0;                     ///< slot of the probe [-]
  std::uint32_t receiver_id = 0;     ///< its receiver
  double time_s = 0.0;               ///< when its tip centre crossed the latch plane [s]
  double offset_m = 0.0;             ///< its distance from the axis there [m]
  double closure_mps = 0.0;          ///< its speed into the coupling [m/s]
  Vec3 p_A = Vec3::Zero();           ///< the tip centre there (from the hose exit) [m]
  Vec3 p_coupling_A = Vec3::Zero();  ///< the coupling point [m]
};

/// Latches the probe of `capture` (the decision is the caller's, DecideCapture()): coupled,
/// with a kCapture event and, above the closure window, a kHoseWhipWarning. Real-time safe.
void LatchCapture(const CouplingLatchParams& params, CouplingLatchState& state,
                  const CaptureInputs& capture, bool whip_risk,
                  DockingEventBuffer& events) noexcept;

/// One frame of the coupled latch.
struct ReleaseInputs {
  double time_s = 0.0;                   ///< time of `force_on_probe_A` [s]
  double dt = 0.0;                       ///< frame step [s]
  Vec3 force_on_probe_A = Vec3::Zero();  ///< force of the coupling on the probe [N]
  Vec3 axis_A = Vec3::UnitX();           ///< the basket axis x_D, unit [-]
  double closure_mps = 0.0;  ///< the probe's axial speed into the coupling (backing out < 0)
  Vec3 p_coupling_A = Vec3::Zero();  ///< the coupling point [m]
};

/// Checks the release rule on a coupled latch; on release the latch is free and a
/// kDisconnect or kBreakaway event is pushed. Does nothing when not coupled. Real-time safe.
LatchRelease CheckLatchRelease(const CouplingLatchParams& params, CouplingLatchState& state,
                               const ReleaseInputs& in, DockingEventBuffer& events) noexcept;

}  // namespace aar
