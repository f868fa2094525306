#include "core/drogue/coupling_latch.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aar {
namespace {

/// The pull's axial part, magnitude and angle from the axis.
struct Pull {
  double axial = 0.0;      // F . x_D [N]
  double magnitude = 0.0;  // |F| [N]
  double angle = 0.0;      // from x_D [rad]
  double angled = 0.0;  // the load of an angled pull: |F| for a pull, its lateral part for a push
};

Pull Resolve(const Vec3& force, const Vec3& axis) noexcept {
  Pull p;
  p.axial = force.dot(axis);
  p.magnitude = force.norm();
  const double lateral = (force - p.axial * axis).norm();
  p.angle = std::atan2(lateral, p.axial);
  p.angled = p.axial >= 0.0 ? p.magnitude : lateral;
  return p;
}

/// Where in [0, 1] along the last frame the margin s went from s_prev < 0 to s_now >= 0.
double CrossingFraction(double s_prev, double s_now, bool has_prev) noexcept {
  if (!has_prev || !(s_prev < 0.0)) return has_prev ? 0.0 : 1.0;
  return std::clamp(s_prev / (s_prev - s_now), 0.0, 1.0);
}

}  // namespace

const char* CheckCouplingLatchParams(const CouplingLatchParams& p) noexcept {
  if (!(p.min_closure_speed >= 0.0 && std::isfinite(p.min_closure_speed))) {
    return "latch minimum closure speed must be >= 0 m/s";
  }
  if (!(p.max_closure_speed > p.min_closure_speed && std::isfinite(p.max_closure_speed))) {
    return "latch maximum closure speed must exceed the minimum";
  }
  if (!(p.disconnect_force > 0.0 && std::isfinite(p.disconnect_force))) {
    return "disconnect force must be > 0 N";
  }
  if (!(p.breakaway_force > p.disconnect_force && std::isfinite(p.breakaway_force))) {
    return "breakaway force must exceed the disconnect force";
  }
  if (!(p.breakaway_cone > 0.0 && p.breakaway_cone < 0.5 * std::numbers::pi)) {
    return "breakaway cone must be in (0, 90) deg";
  }
  return "";
}

CaptureDecision DecideCapture(const CouplingLatchParams& p, double capture_radius_m,
                              double offset_m, double closure_mps) noexcept {
  CaptureDecision d;
  d.latched = offset_m <= capture_radius_m && closure_mps >= p.min_closure_speed;
  d.whip_risk = d.latched && closure_mps > p.max_closure_speed;
  return d;
}

void LatchCapture(const CouplingLatchParams&, CouplingLatchState& state,
                  const CaptureInputs& capture, bool whip_risk,
                  DockingEventBuffer& events) noexcept {
  state.coupled = true;
  state.probe = capture.probe;
  state.receiver_id = capture.receiver_id;
  state.coupled_since_s = capture.time_s;
  state.has_force = false;
  state.last_force_A.setZero();
  DockingEvent e;
  e.kind = DockingEventKind::kCapture;
  e.time_s = capture.time_s;
  e.receiver_id = capture.receiver_id;
  e.closure_speed_mps = capture.closure_mps;
  e.p_A = capture.p_A;
  e.p_coupling_A = capture.p_coupling_A;
  e.offset_m = capture.offset_m;
  e.whip_risk = whip_risk;
  events.Push(e);
  if (whip_risk) {
    e.kind = DockingEventKind::kHoseWhipWarning;
    events.Push(e);
  }
}

LatchRelease CheckLatchRelease(const CouplingLatchParams& p, CouplingLatchState& state,
                               const ReleaseInputs& in, DockingEventBuffer& events) noexcept {
  if (!state.coupled) return LatchRelease::kNone;
  const Pull now = Resolve(in.force_on_probe_A, in.axis_A);
  const Pull before = Resolve(state.last_force_A, in.axis_A);
  const bool has_prev = state.has_force;
  state.last_force_A = in.force_on_probe_A;
  state.has_force = true;
  LatchRelease kind = LatchRelease::kNone;
  double fraction = 1.0;
  if (now.angled >= p.breakaway_force) {
    kind = LatchRelease::kBreakaway;
    fraction = CrossingFraction(before.angled - p.breakaway_force, now.angled - p.breakaway_force,
                                has_prev);
  } else if (now.angled >= p.disconnect_force && now.angle > p.breakaway_cone) {
    kind = LatchRelease::kBreakaway;
    fraction = CrossingFraction(before.angled - p.disconnect_force, now.angled - p.disconnect_force,
                                has_prev);
  } else if (now.axial >= p.disconnect_force) {
    kind = LatchRelease::kDisconnect;
    fraction = CrossingFraction(before.axial - p.disconnect_force, now.axial - p.disconnect_force,
                                has_prev);
  }
  if (kind == LatchRelease::kNone) return kind;
  DockingEvent e;
  e.kind = kind == LatchRelease::kDisconnect ? DockingEventKind::kDisconnect
                                             : DockingEventKind::kBreakaway;
  e.time_s = in.time_s - (1.0 - fraction) * in.dt;
  e.receiver_id = state.receiver_id;
  e.closure_speed_mps = in.closure_mps;
  e.p_A = in.p_coupling_A;
  e.p_coupling_A = in.p_coupling_A;
  e.force_N = now.magnitude;
  e.angle_rad = now.angle;
  events.Push(e);
  state.coupled = false;
  state.probe = -1;
  state.receiver_id = 0;
  state.has_force = false;
  return kind;
}

}  // namespace aar
