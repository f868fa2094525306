#include "core/sim/sim_docking.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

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

bool AnyReceiver(const SimInputs& in) noexcept {
  return in.receiver_present || in.other_receiver_count > 0;
}

bool ReceiversFinite(const SimInputs& in) noexcept {
  if (in.receiver_present && !KinematicsFinite(in.receiver)) return false;
  const int others = std::clamp(in.other_receiver_count, 0, kMaxSimReceivers - 1);
  for (int j = 0; j < others; ++j) {
    if (!KinematicsFinite(in.other_receivers[static_cast<std::size_t>(j)].kinematics)) {
      return false;
    }
  }
  return true;
}

std::array<std::uint32_t, kMaxDockingProbes> SlotIds(const DockingState& state) noexcept {
  std::array<std::uint32_t, kMaxDockingProbes> ids{};
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = state.episodes[i].receiver_id;
  return ids;
}

int ProbesInSlots(const SimInputs& in, const HoseFrame& frame, const DockingParams& params,
                  const std::array<std::uint32_t, kMaxDockingProbes>& last_ids,
                  const CouplingLatchState& latch, DockingInputs& di) noexcept {
  constexpr int kSlots = kMaxDockingProbes;
  // the receivers of this frame, the nearest first
  std::array<std::uint32_t, kSlots> ids{};
  std::array<const AircraftKinematics*, kSlots> kinematics{};
  int count = 0;
  const auto seen = [&](std::uint32_t id) {
    for (int j = 0; j < count; ++j) {
      if (ids[static_cast<std::size_t>(j)] == id) return true;
    }
    return false;
  };
  if (in.receiver_present) {
    ids[0] = in.receiver_id;
    kinematics[0] = &in.receiver;
    count = 1;
  }
  const int others = std::clamp(in.other_receiver_count, 0, kMaxSimReceivers - 1);
  for (int j = 0; j < others && count < kSlots; ++j) {
    const TrackedReceiver& r = in.other_receivers[static_cast<std::size_t>(j)];
    if (r.id == 0 || seen(r.id)) continue;
    ids[static_cast<std::size_t>(count)] = r.id;
    kinematics[static_cast<std::size_t>(count)] = &r.kinematics;
    ++count;
  }
  // a receiver keeps its slot of the last frame
  std::array<int, kSlots> slot_of{};
  slot_of.fill(-1);
  std::array<bool, kSlots> taken{};
  for (int j = 0; j < count; ++j) {
    for (int i = 0; i < kSlots; ++i) {
      const auto ii = static_cast<std::size_t>(i);
      if (!taken[ii] && last_ids[ii] == ids[static_cast<std::size_t>(j)]) {
        slot_of[static_cast<std::size_t>(j)] = i;
        taken[ii] = true;
        break;
      }
    }
  }
  // the latched slot is not handed on while its receiver is missing
  const int latched = latch.coupled ? latch.probe : -1;
  const bool latched_slot = latched >= 0 && latched < kSlots;
  if (latched_slot) taken[static_cast<std::size_t>(latched)] = true;
  // new receivers: the lowest free slots
  for (int j = 0; j < count; ++j) {
    if (slot_of[static_cast<std::size_t>(j)] >= 0) continue;
    for (int i = 0; i < kSlots; ++i) {
      if (!taken[static_cast<std::size_t>(i)]) {
        slot_of[static_cast<std::size_t>(j)] = i;
        taken[static_cast<std::size_t>(i)] = true;
        break;
      }
    }
  }
  di.probe_count = kSlots;
  for (int i = 0; i < kSlots; ++i) {
    di.probes[static_cast<std::size_t>(i)] = ProbeMotion{};
    di.receiver_ids[static_cast<std::size_t>(i)] = 0;
  }
  if (latched_slot) {
    di.receiver_ids[static_cast<std::size_t>(latched)] = latch.receiver_id;
  }
  int active = 0;
  for (int j = 0; j < count; ++j) {
    const int slot = slot_of[static_cast<std::size_t>(j)];
    if (slot < 0) continue;
    const auto ss = static_cast<std::size_t>(slot);
    const std::uint32_t id = ids[static_cast<std::size_t>(j)];
    const int type = ProbeTypeOf(params, id);
    di.probes[ss] =
        ProbeMotionInA(*kinematics[static_cast<std::size_t>(j)], frame,
                       params.contact.probe_types[static_cast<std::size_t>(type)], type);
    di.receiver_ids[ss] = id;
    ++active;
  }
  return active;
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
                           const Vec3& hold_velocity_end, const Vec3& preload_A) noexcept {
  const double k = spring.stiffness;
  const double c = spring.damping;
  // F = preload + k (h - x_end) + c (w - v_end) with x_end, v_end linear in F
  const Mat3 lhs = Mat3::Identity() + k * d_x + c * d_v;
  const Vec3 rhs = preload_A + k * (hold_end - x_free_end) + c * (hold_velocity_end - v_free_end);
  return lhs.partialPivLu().solve(rhs);
}

Vec3 CouplingForceAt(const CouplingSpring& spring, const Vec3& p_AD, const Vec3& v_AD,
                     const Vec3& hold, const Vec3& hold_velocity, const Vec3& preload_A) noexcept {
  return preload_A + spring.stiffness * (hold - p_AD) + spring.damping * (hold_velocity - v_AD);
}

Vec3 CouplingPreloadAfter(const Vec3& preload_A, const Vec3& force_A, double dt) noexcept {
  const double share = -std::expm1(-std::max(0.0, dt) / kCouplingPreloadTime_s);
  return preload_A + share * (force_A - preload_A);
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
