#include "core/drogue/docking.hpp"

#include <algorithm>
#include <cmath>

namespace aar {
namespace {

/// Ends probe i's contact episode: its kContact event, with the duration up to `end_s`.
void EndEpisode(ProbeEpisode& ep, double end_s, DockingCounters& counters,
                DockingEventBuffer& events) noexcept {
  if (!ep.in_contact) return;
  ep.contact.impulse_Ns = ep.impulse_A.norm();
  ep.contact.duration_s = end_s - ep.contact.time_s;
  events.Push(ep.contact);
  ++counters.contacts;
  ep.in_contact = false;
}

}  // namespace

const char* CheckDockingParams(const DockingParams& p) noexcept {
  if (const char* why = CheckDockingContactParams(p.contact); why[0] != '\0') return why;
  if (const char* why = CheckCouplingLatchParams(p.latch); why[0] != '\0') return why;
  if (!(p.approach_radius > p.contact.basket.rim_radius && std::isfinite(p.approach_radius))) {
    return "approach radius must exceed the rim radius";
  }
  for (std::size_t i = 0; i < p.typed_receiver_ids.size(); ++i) {
    if (p.typed_receiver_ids[i] == 0) continue;
    const int type = p.typed_receiver_types[i];
    if (!(type >= 1 && type < p.contact.probe_type_count)) {
      return "a typed receiver's probe type must be one of the other types in use";
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (p.typed_receiver_ids[j] == p.typed_receiver_ids[i]) {
        return "a receiver may have one probe type only";
      }
    }
  }
  return "";
}

int ProbeTypeOf(const DockingParams& params, std::uint32_t receiver_id) noexcept {
  if (receiver_id == 0) return 0;
  for (std::size_t i = 0; i < params.typed_receiver_ids.size(); ++i) {
    if (params.typed_receiver_ids[i] == receiver_id) return params.typed_receiver_types[i];
  }
  return 0;
}

const char* DockingPhaseName(DockingPhase phase) noexcept {
  switch (phase) {
    case DockingPhase::kFree:
      return "free";
    case DockingPhase::kContact:
      return "contact";
    case DockingPhase::kCoupled:
      return "coupled";
  }
  return "free";
}

DockingContactStatus StepDocking(const DockingParams& params, DockingState& state,
                                 DockingWorkspace& ws, const DockingInputs& in, double dt,
                                 DockingOutputs& out) noexcept {
  out.events.Clear();
  out.captured = false;
  out.release = LatchRelease::kNone;
  out.loads = ContactLoads{};
  const DockingState before = state;
  const BasketGeometry& basket = params.contact.basket;
  const Vec3 axis_A = in.basket.R_AD.col(0);

  // a slot taken by another receiver starts afresh
  for (int i = 0; i < kMaxDockingProbes; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    const std::uint32_t id = i < in.probe_count ? in.receiver_ids[ii] : 0u;
    if (state.episodes[ii].receiver_id != id) {
      state.episodes[ii] = ProbeEpisode{};
      state.episodes[ii].receiver_id = id;
      state.contact.canopy_side[ii] = 0;
    }
  }

  // (1) the release rule on the coupling's force at the frame start
  if (state.latch.coupled) {
    const int i = state.latch.probe;
    const ProbeMotion& p = in.probes[static_cast<std::size_t>(i)];
    ReleaseInputs rel;
    rel.time_s = in.time_s;
    rel.dt = dt;
    rel.force_on_probe_A = in.coupling_force_on_probe_A;
    rel.axis_A = axis_A;
    rel.closure_mps = (p.v_AP - in.basket.v_AD).dot(axis_A);
    rel.p_coupling_A = in.basket.p_AD;
    out.release = CheckLatchRelease(params.latch, state.latch, rel, out.events);
    if (out.release != LatchRelease::kNone) {
      ProbeEpisode& ep = state.episodes[static_cast<std::size_t>(i)];
      ep.rearm_blocked = true;
      if (out.release == LatchRelease::kDisconnect) {
        ++state.counters.disconnects;
      } else {
        ++state.counters.breakaways;
      }
    }
  }

  // (2) contact of every active probe but the latched one
  DockingContactInputs ci;
  ci.basket = in.basket;
  ci.probe_count = in.probe_count;
  ci.capture_min_closure_speed = params.latch.min_closure_speed;
  for (int i = 0; i < in.probe_count; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    ci.probes[ii] = in.probes[ii];
    const bool latched = state.latch.coupled && state.latch.probe == i;
    ci.probes[ii].active = in.probes[ii].active && !latched;
    ci.probes[ii].capture_armed = !state.latch.coupled && !state.episodes[ii].rearm_blocked;
  }
  DockingContactResult& r = ws.result;
  const DockingContactStatus status =
      StepDockingContact(params.contact, state.contact, ws.contact, ci, dt, r);
  out.contact_status = status;
  out.substeps = r.substeps;
  if (status == DockingContactStatus::kBadInput || status == DockingContactStatus::kNonFinite) {
    state = before;
    out.events.Clear();
    out.release = LatchRelease::kNone;
    return status;
  }
  if (status == DockingContactStatus::kSubstepLimit) ++state.counters.substep_limited;
  out.loads = r.loads;

  // (3) a capture, and (4) the contact episodes
  for (int i = 0; i < in.probe_count; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    ProbeEpisode& ep = state.episodes[ii];
    const ProbeContactReport& rep = r.probes[ii];
    if (rep.touched) {
      if (!ep.in_contact) {
        ep.in_contact = true;
        ep.impulse_A.setZero();
        DockingEvent& e = ep.contact;
        e = DockingEvent{};
        e.kind = DockingEventKind::kContact;
        e.time_s = in.time_s + rep.first_time_s;
        e.receiver_id = in.receiver_ids[ii];
        e.closure_speed_mps = rep.first_closure_speed_mps;
        e.p_A = rep.first_point_A;
        e.p_coupling_A = in.basket.p_AD;
        e.location = rep.first_feature;
        e.probe_part = rep.first_part;
      }
      ep.impulse_A += rep.impulse_A;
      ep.contact.force_N = std::max(ep.contact.force_N, rep.peak_force_N);
    }
    if (rep.captured) {
      const double t_capture = in.time_s + rep.crossing_time_s;
      EndEpisode(ep, t_capture, state.counters, out.events);
      CaptureInputs c;
      c.probe = i;
      c.receiver_id = in.receiver_ids[ii];
      c.time_s = t_capture;
      c.offset_m = rep.crossing_offset_m;
      c.closure_mps = rep.crossing_closure_speed_mps;
      c.p_A = r.probes_end[ii].p_AP;
      c.p_coupling_A = r.basket_end.p_AD;
      const CaptureDecision d =
          DecideCapture(params.latch, basket.capture_radius, c.offset_m, c.closure_mps);
      LatchCapture(params.latch, state.latch, c, d.whip_risk, out.events);
      ++state.counters.captures;
      if (d.whip_risk) ++state.counters.whip_warnings;
      ep.captured = true;
      out.captured = true;
      out.capture_time_s = t_capture;
    } else if (!rep.touched) {
      EndEpisode(ep, in.time_s, state.counters, out.events);
    }
  }
  state.counters.dropped_events += static_cast<std::uint64_t>(out.events.dropped);

  // (5) approaches, and the re-arming of released probes
  const BasketMotion& b_end = r.basket_end;
  const Vec3 rim_centre_A = b_end.p_AD + basket.rim_x() * b_end.R_AD.col(0);
  for (int i = 0; i < in.probe_count; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    ProbeEpisode& ep = state.episodes[ii];
    const ProbeMotion& p = r.probes_end[ii];
    const bool latched = state.latch.coupled && state.latch.probe == i;
    const bool near =
        in.probes[ii].active && (p.p_AP - rim_centre_A).norm() < params.approach_radius;
    if (near && !ep.in_approach) {
      ep.in_approach = true;
      ep.captured = ep.captured && latched;
    } else if (!near && ep.in_approach && !latched) {
      if (!ep.captured) ++state.counters.missed_approaches;
      ep.in_approach = false;
      ep.captured = false;
    }
    if (ep.rearm_blocked) {
      const double x_D = b_end.R_AD.col(0).dot(p.p_AP - b_end.p_AD);
      const double tip = params.contact.probe_types[static_cast<std::size_t>(p.type)].tip_radius;
      if (x_D < -(basket.throat_depth + tip)) ep.rearm_blocked = false;
    }
  }

  // the phase
  out.coupled_probe = state.latch.coupled ? state.latch.probe : -1;
  out.coupled_receiver_id = state.latch.coupled ? state.latch.receiver_id : 0u;
  if (state.latch.coupled) {
    out.phase = DockingPhase::kCoupled;
    out.p_hold_A = out.captured ? r.probes_end[static_cast<std::size_t>(state.latch.probe)].p_AP
                                : in.probes[static_cast<std::size_t>(state.latch.probe)].p_AP;
  } else {
    out.phase = DockingPhase::kFree;
    for (int i = 0; i < in.probe_count; ++i) {
      if (state.episodes[static_cast<std::size_t>(i)].in_contact)
        out.phase = DockingPhase::kContact;
    }
  }
  return status;
}

}  // namespace aar
