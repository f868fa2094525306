#include "core/sim/sim_docking.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace aar {

ProbeMotion ProbeMotionInA(const AircraftKinematics& receiver, const HoseFrame& frame,
                           const ProbeGeometry& probe, int type) noexcept {
  const Mat3 R_WR = receiver.q_WB.toRotationMatrix();
  const Mat3 R_AW = frame.R_WA.transpose();
  const Vec3 r_W = R_WR * probe.tip_R;
  ProbeMotion m;
  m.active = true;
  m.type = type;
  m.p_AP = R_AW * (receiver.p_WB + r_W - frame.p_WH);
  m.v_AP = R_AW * (receiver.v_WB + R_WR * receiver.w_WB_B.cross(probe.tip_R) - frame.v_WH) -
           frame.w_A.cross(m.p_AP);
  m.a_AP = R_AW * (receiver.a_WB - frame.a_WH) - 2.0 * frame.w_A.cross(m.v_AP);
  m.axis_A = (R_AW * R_WR * probe.axis_R).normalized();
  m.w_AP_A = R_AW * R_WR * receiver.w_WB_B - frame.w_A;
  m.inverse_mass = 0.0;
  return m;
}

void CouplingOffsetAt(const Vec3& offset0_A, double since_s, Vec3& offset_A,
                      Vec3& rate_A) noexcept {
  const double size = offset0_A.norm();
  const double closed = kCouplingCentringSpeed_mps * std::max(0.0, since_s);
  if (size <= closed) {
    offset_A.setZero();
    rate_A.setZero();
    return;
  }
  const Vec3 direction = offset0_A / size;
  offset_A = offset0_A - closed * direction;
  rate_A = -kCouplingCentringSpeed_mps * direction;
}

CouplingState CouplingStateOf(DockingPhase phase) noexcept {
  switch (phase) {
    case DockingPhase::kContact:
      return CouplingState::kContact;
    case DockingPhase::kCoupled:
      return CouplingState::kCoupled;
    case DockingPhase::kFree:
      break;
  }
  return CouplingState::kFree;
}

bool ProbeNearBasket(const DockingParams& params, const ProbeMotion& probe, const Vec3& p_AD,
                     double relative_speed_mps, double dt) noexcept {
  const BasketGeometry& b = params.contact.basket;
  const int type = probe.type >= 0 && probe.type < params.contact.probe_type_count ? probe.type : 0;
  const ProbeGeometry& g = params.contact.probe_types[static_cast<std::size_t>(type)];
  const double reach = params.approach_radius + b.canopy_depth + b.throat_depth +
                       b.rim_tube_radius + g.shaft_length + g.tip_radius +
                       std::abs(relative_speed_mps) * dt;
  return (probe.p_AP - p_AD).norm() < reach;
}

CouplingSpring CouplingSpringFor(const DockingParams& params, const Mat3& g_tt) noexcept {
  CouplingSpring s;
  s.stiffness = params.contact.coupling_stiffness;
  const double trace = g_tt.trace();
  const double effective_mass = trace > 0.0 ? 3.0 / trace : 0.0;
  s.damping = 2.0 * std::sqrt(s.stiffness * effective_mass);
  return s;
}

Vec3 ImplicitCouplingForce(const CouplingSpring& spring, const Mat3& d_x, const Mat3& d_v,
                           const Vec3& x_free_end, const Vec3& v_free_end, const Vec3& hold_end,
                           const Vec3& hold_velocity_end) noexcept {
  const double k = spring.stiffness;
  const double c = spring.damping;
  // F = k (h - x_end) + c (w - v_end) with x_end, v_end linear in F
  const Mat3 lhs = Mat3::Identity() + k * d_x + c * d_v;
  const Vec3 rhs = k * (hold_end - x_free_end) + c * (hold_velocity_end - v_free_end);
  return lhs.partialPivLu().solve(rhs);
}

Vec3 CouplingForceAt(const CouplingSpring& spring, const Vec3& p_AD, const Vec3& v_AD,
                     const Vec3& hold, const Vec3& hold_velocity) noexcept {
  return spring.stiffness * (hold - p_AD) + spring.damping * (hold_velocity - v_AD);
}

double PushInRate(const Vec3& v_probe_A, const Vec3& end_tangent_A) noexcept {
  return -v_probe_A.dot(end_tangent_A);
}

void MonitorCoupledSlack(const HoseReelParams& reel, HoseReelState& state,
                         const SlackMonitorInputs& in, SimDockingReport& report,
                         DockingCounters& counters) noexcept {
  const bool coupled = report.phase == DockingPhase::kCoupled;
  if (!coupled && !state.coupled) return;
  HoseReelInputs ri;
  ri.time_s = in.time_s;
  ri.tension_root_N = in.tension_root_N;
  ri.coupled = coupled;
  ri.push_in_rate_mps = in.push_in_rate_mps;
  ri.receiver_id = report.coupled_receiver_id;
  ri.p_coupling_A = in.p_coupling_A;
  if (coupled && !state.coupled) {
    // a new coupling: a capture above the latch window has warned with its capture
    state.coupled = true;
    state.peak_tension = in.tension_root_N;
    state.warned = false;
    for (int i = 0; i < report.events.count; ++i) {
      if (report.events.events[static_cast<std::size_t>(i)].kind ==
          DockingEventKind::kHoseWhipWarning) {
        state.warned = true;
      }
    }
  }
  const HoseSlackOutcome outcome = MonitorHoseSlack(reel, state, ri, report.events);
  if (outcome.whip_warning) ++counters.whip_warnings;
  if (coupled) report.peak_tension_N = state.peak_tension;
}

void PublishDocking(const SimDockingReport& report, SimOutputs& outputs) noexcept {
  outputs.coupling = CouplingStateOf(report.phase);
  outputs.coupled_receiver_id = report.coupled_receiver_id;
  outputs.contact_force_A = report.contact_force_A;
  outputs.coupling_events = report.events;
  outputs.docking = report.counters;
  outputs.coupled_peak_tension_N = report.peak_tension_N;
}

}  // namespace aar
