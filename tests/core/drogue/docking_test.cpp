#include "core/drogue/docking.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/alloc_counter.hpp"

namespace aar {
namespace {

/// Closure speed and offset at the crossing come from the interpolation of exact
/// constant-velocity motion: round-off of O(1) m and m/s values.
constexpr double kCrossingTol = 1e-9;

DockingParams DefaultParams() {
  DockingParams p;
  p.contact.damping = HuntCrossleyDamping(0.3, 1.5);
  return p;
}

/// The default basket as a free rigid body at rest at the origin of A, axis along x_A.
BasketMotion FreeBasket() {
  BasketMotion b;
  b.mobility = RigidBasketMobility(29.5, Vec3::Zero(), Vec3(1.3, 1.0, 1.0).asDiagonal());
  return b;
}

/// One kinematic probe of receiver `id` at p moving at v along its axis x_A.
DockingInputs OneProbe(const Vec3& p, const Vec3& v, std::uint32_t id = 2) {
  DockingInputs in;
  in.basket = FreeBasket();
  in.probe_count = 1;
  in.probes[0].active = true;
  in.probes[0].p_AP = p;
  in.probes[0].v_AP = v;
  in.receiver_ids[0] = id;
  return in;
}

/// Runs docking frames; the probes and the basket continue from the step's local model, the
/// basket is held at the latched tip once coupled. Collects every event.
struct DockingRun {
  std::vector<DockingEvent> events;
  DockingState state;
  DockingInputs last;
  DockingPhase phase = DockingPhase::kFree;
  int frames = 0;
  bool first_contact_ended = false;
  BasketMotion after_first_contact;  // the basket when the first contact episode ended
};

template <class ForceOf>
void RunDocking(const DockingParams& params, DockingInputs in, double dt, double duration,
                DockingRun& run, ForceOf&& force_of) {
  auto ws = std::make_unique<DockingWorkspace>();
  auto out = std::make_unique<DockingOutputs>();
  const int frames = static_cast<int>(std::ceil(duration / dt));
  for (int f = 0; f < frames; ++f) {
    in.time_s = f * dt;
    in.coupling_force_on_probe_A = force_of(in.time_s);
    const DockingContactStatus status = StepDocking(params, run.state, *ws, in, dt, *out);
    EXPECT_NE(status, DockingContactStatus::kBadInput);
    for (int e = 0; e < out->events.count; ++e) {
      const DockingEvent& ev = out->events.events[static_cast<std::size_t>(e)];
      run.events.push_back(ev);
      if (ev.kind == DockingEventKind::kContact && !run.first_contact_ended) {
        run.first_contact_ended = true;
        run.after_first_contact = ws->result.basket_end;
      }
    }
    run.phase = out->phase;
    ++run.frames;
    // continue from the local model; coupled: the basket is held at the latched tip
    for (int i = 0; i < in.probe_count; ++i) {
      const auto ii = static_cast<std::size_t>(i);
      in.probes[ii].p_AP = ws->result.probes_end[ii].p_AP;
      in.probes[ii].v_AP = ws->result.probes_end[ii].v_AP;
      if (out->captured) {
        // the rest of the capture frame at the probe's speed
        in.probes[ii].p_AP += (dt - (out->capture_time_s - in.time_s)) * in.probes[ii].v_AP;
      }
    }
    in.basket = ws->result.basket_end;
    if (out->phase == DockingPhase::kCoupled) {
      const ProbeMotion& held = in.probes[static_cast<std::size_t>(out->coupled_probe)];
      in.basket.p_AD = held.p_AP;
      in.basket.v_AD = held.v_AP;
      in.basket.w_AD_A.setZero();
      // held at the coupling point, free to pivot about it
      in.basket.mobility.setZero();
      in.basket.mobility.bottomRightCorner<3, 3>() = Vec3(1.0 / 1.3, 1.0, 1.0).asDiagonal();
    } else if (run.state.latch.coupled == false && out->release != LatchRelease::kNone) {
      in.basket.mobility = FreeBasket().mobility;
    }
  }
  run.last = in;
}

int Count(const DockingRun& run, DockingEventKind kind) {
  int n = 0;
  for (const DockingEvent& e : run.events) n += e.kind == kind ? 1 : 0;
  return n;
}

const DockingEvent* Find(const DockingRun& run, DockingEventKind kind) {
  for (const DockingEvent& e : run.events) {
    if (e.kind == kind) return &e;
  }
  return nullptr;
}

Vec3 NoForce(double) { return Vec3::Zero(); }

TEST(Docking, CaptureMatrixFollowsTheWindowAndTheCaptureRadius) {
  const DockingParams params = DefaultParams();
  const BasketGeometry& g = params.contact.basket;
  const CouplingLatchParams& latch = params.latch;
  // offsets straddling the capture radius, all inside the throat's free bore (r_t - r_p) with
  // 2 mm to spare (the sub-step's linear gap prediction past the entrance edge errs by
  // travel^2 / (2 r) = 0.5 mm), and closure speeds straddling the window, none on a boundary
  // (those are in coupling_latch_test)
  const std::vector<double> offsets = {0.0, 0.5 * g.capture_radius, 0.9 * g.capture_radius,
                                       1.1 * g.capture_radius, 1.2 * g.capture_radius};
  const std::vector<double> speeds = {
      0.5, 0.9 * latch.min_closure_speed,  1.1 * latch.min_closure_speed,
      1.5, 0.95 * latch.max_closure_speed, 1.05 * latch.max_closure_speed,
      4.0};
  ASSERT_LT(offsets.back(), g.throat_radius - params.contact.probe_types[0].tip_radius);
  for (const double rate : {50.0, 1000.0}) {
    for (const double offset : offsets) {
      for (const double v : speeds) {
        // from behind the basket, parallel to its axis: nothing touches before the seat
        const Vec3 start(g.rim_x() - 0.3, offset, 0.0);
        const double duration = (-start.x()) / v + 0.1;
        DockingRun run;
        RunDocking(params, OneProbe(start, Vec3(v, 0.0, 0.0)), 1.0 / rate, duration, run, NoForce);
        const bool latched = offset <= g.capture_radius && v >= latch.min_closure_speed;
        const bool whip = latched && v > latch.max_closure_speed;
        EXPECT_EQ(run.state.latch.coupled, latched) << rate << " Hz, " << offset << " m, " << v;
        EXPECT_EQ(Count(run, DockingEventKind::kCapture), latched ? 1 : 0);
        EXPECT_EQ(Count(run, DockingEventKind::kHoseWhipWarning), whip ? 1 : 0);
        if (const DockingEvent* c = Find(run, DockingEventKind::kCapture)) {
          EXPECT_NEAR(c->closure_speed_mps, v, kCrossingTol);
          EXPECT_NEAR(c->offset_m, offset, kCrossingTol);
          EXPECT_EQ(c->whip_risk, whip);
          EXPECT_NEAR(c->time_s, -start.x() / v, kCrossingTol);
        } else {
          // too slow or off centre: the seat stopped the tip, a contact
          EXPECT_EQ(Count(run, DockingEventKind::kContact), 1) << offset << " m, " << v;
          EXPECT_EQ(run.events.front().location, BasketFeature::kSeat);
        }
      }
    }
  }
}

TEST(Docking, OffCentreHitsOnlyDeflectTheBasket) {
  const DockingParams params = DefaultParams();
  const BasketGeometry& g = params.contact.basket;
  for (const double offset : {0.25, g.rim_radius}) {
    DockingRun run;
    const DockingInputs in = OneProbe(Vec3(g.rim_x() - 0.2, offset, 0.0), Vec3(2.0, 0.0, 0.0));
    RunDocking(params, in, 1.0 / 100.0, 0.5, run, NoForce);
    EXPECT_FALSE(run.state.latch.coupled) << offset;
    EXPECT_EQ(Count(run, DockingEventKind::kCapture), 0);
    ASSERT_GE(Count(run, DockingEventKind::kContact), 1);
    const DockingEvent* c = Find(run, DockingEventKind::kContact);
    EXPECT_EQ(c->location, offset == g.rim_radius ? BasketFeature::kRim : BasketFeature::kCanopy);
    EXPECT_GT(c->impulse_Ns, 0.0);
    EXPECT_GT(c->force_N, 0.0);
    EXPECT_GT(c->duration_s, 0.0);
    // after the first contact: pushed forward; the canopy, struck from inside, away from the
    // side it was struck on; the rim, struck head-on at +y, turned about -z
    const BasketMotion& b = run.after_first_contact;
    EXPECT_GT(b.v_AD.x(), 0.0);
    if (offset == g.rim_radius) {
      EXPECT_LT(b.w_AD_A.z(), 0.0);
    } else {
      EXPECT_GT(b.v_AD.y(), 0.0);
    }
  }
}

TEST(Docking, PassingUnderTheBasketIsAMissedApproach) {
  const DockingParams params = DefaultParams();
  const BasketGeometry& g = params.contact.basket;
  DockingRun run;
  // 0.8 m below the axis, from 1.5 m behind the rim to 1.5 m ahead of it: in and out of the
  // approach sphere
  const DockingInputs in = OneProbe(Vec3(g.rim_x() - 1.5, 0.0, 0.8), Vec3(3.0, 0.0, 0.0));
  RunDocking(params, in, 1.0 / 60.0, 1.0, run, NoForce);
  EXPECT_TRUE(run.events.empty());
  EXPECT_EQ(run.state.counters.missed_approaches, 1u);
  EXPECT_EQ(run.phase, DockingPhase::kFree);
}

TEST(Docking, BackOutDisconnectsAndTheProbeMustLeaveBeforeItCanLatchAgain) {
  const DockingParams params = DefaultParams();
  const BasketGeometry& g = params.contact.basket;
  const double v = 1.5;
  const double dt = 1.0 / 100.0;
  const double t_capture = (0.3 - g.rim_x()) / v;
  // after the capture the hose pulls the probe forward (a back-out) with a ramp of 4 kN/s
  const double t_ramp = t_capture + 0.5;
  const double ramp = 4.0e3;
  auto force = [&](double t) { return Vec3(std::max(0.0, ramp * (t - t_ramp)), 0.0, 0.0); };
  DockingRun run;
  RunDocking(params, OneProbe(Vec3(g.rim_x() - 0.3, 0.0, 0.0), Vec3(v, 0.0, 0.0)), dt, t_ramp + 1.0,
             run, force);
  const DockingEvent* d = Find(run, DockingEventKind::kDisconnect);
  ASSERT_NE(d, nullptr);
  const double t_cross = t_ramp + params.latch.disconnect_force / ramp;
  // released in the frame whose force first reached the threshold, the event at the crossing
  // of the (linear) ramp's interpolation
  EXPECT_NEAR(d->time_s, t_cross, kCrossingTol);
  EXPECT_EQ(run.state.latch.coupled, false);
  EXPECT_EQ(run.state.counters.disconnects, 1u);
  // the probe kept pushing forward into the (now free) throat: no second capture
  EXPECT_EQ(Count(run, DockingEventKind::kCapture), 1);
  EXPECT_FALSE(run.state.latch.coupled);
  EXPECT_TRUE(run.state.episodes[0].rearm_blocked);
}

TEST(Docking, FirstCaptureWinsAndTheOtherProbeOnlyTouches) {
  const DockingParams params = DefaultParams();
  const BasketGeometry& g = params.contact.basket;
  DockingInputs in = OneProbe(Vec3(g.rim_x() - 0.3, 0.0, 0.0), Vec3(1.5, 0.0, 0.0), 5);
  in.probe_count = 2;
  in.receiver_ids[1] = 6;
  in.probes[1] = in.probes[0];
  // a faster probe that strikes the rim just after the first one has latched
  in.probes[1].p_AP = Vec3(g.rim_x() - 1.3, 0.0, g.rim_radius);
  in.probes[1].v_AP = Vec3(2.0, 0.0, 0.0);
  DockingRun run;
  RunDocking(params, in, 1.0 / 50.0, 1.0, run, NoForce);
  ASSERT_TRUE(run.state.latch.coupled);
  EXPECT_EQ(run.state.latch.receiver_id, 5u);
  EXPECT_EQ(Count(run, DockingEventKind::kCapture), 1);
  bool other_touched = false;
  for (const DockingEvent& e : run.events) {
    if (e.kind == DockingEventKind::kContact && e.receiver_id == 6) other_touched = true;
  }
  EXPECT_TRUE(other_touched);
}

TEST(Docking, BadInputLeavesTheStateAlone) {
  const DockingParams params = DefaultParams();
  DockingState state;
  state.counters.contacts = 3;
  auto ws = std::make_unique<DockingWorkspace>();
  auto out = std::make_unique<DockingOutputs>();
  DockingInputs in = OneProbe(Vec3(-1.0, 0.0, 0.0), Vec3(1.0, 0.0, 0.0));
  in.probes[0].p_AP.y() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(StepDocking(params, state, *ws, in, 0.01, *out), DockingContactStatus::kBadInput);
  EXPECT_EQ(state.counters.contacts, 3u);
  EXPECT_EQ(state.episodes[0].receiver_id, 0u);
  EXPECT_EQ(out->events.count, 0);
}

TEST(Docking, ChecksRejectASmallApproachRadius) {
  DockingParams p = DefaultParams();
  EXPECT_STREQ(CheckDockingParams(p), "");
  p.approach_radius = p.contact.basket.rim_radius;
  EXPECT_STRNE(CheckDockingParams(p), "");
  EXPECT_STREQ(DockingPhaseName(DockingPhase::kCoupled), "coupled");
}

TEST(Docking, StepsAllocateNothingThroughContactCaptureAndRelease) {
  const DockingParams params = DefaultParams();
  const BasketGeometry& g = params.contact.basket;
  DockingState state;
  auto ws = std::make_unique<DockingWorkspace>();
  auto out = std::make_unique<DockingOutputs>();
  DockingInputs in = OneProbe(Vec3(g.rim_x() - 0.05, 0.0, 0.0), Vec3(2.0, 0.0, 0.0));
  in.probe_count = 2;
  in.receiver_ids[1] = 3;
  in.probes[1] = in.probes[0];
  in.probes[1].p_AP = Vec3(g.rim_x() - 0.9, 0.0, g.rim_radius);  // at the rim after the capture
  const double dt = 0.01;
  bool captured = false;
  bool released = false;
  const test::AllocationCounter counter;
  for (int f = 0; f < 80; ++f) {
    in.time_s = f * dt;
    in.coupling_force_on_probe_A = f > 60 ? Vec3(1e4, 0.0, 0.0) : Vec3::Zero();
    StepDocking(params, state, *ws, in, dt, *out);
    captured = captured || out->captured;
    released = released || out->release != LatchRelease::kNone;
    for (int i = 0; i < 2; ++i) {
      in.probes[static_cast<std::size_t>(i)] = ws->result.probes_end[static_cast<std::size_t>(i)];
      in.probes[static_cast<std::size_t>(i)].capture_armed = false;
    }
    in.basket = ws->result.basket_end;
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(state.counters.contacts, 0u);
  EXPECT_TRUE(captured);
  EXPECT_TRUE(released);
}

TEST(CheckDockingParams, RefusesATypedReceiverOfAnUnknownTypeOrOfTwoTypes) {
  // and ProbeTypeOf finds a typed receiver's type, 0 for every other
  DockingParams params;
  params.contact.probe_types[1] = params.contact.probe_types[0];
  params.contact.probe_type_count = 2;
  params.typed_receiver_ids[0] = 4;
  params.typed_receiver_types[0] = 2;  // only types 0 and 1 are in use
  EXPECT_STRNE(CheckDockingParams(params), "");
  params.typed_receiver_types[0] = 0;  // type 0 is every untyped receiver's: not an entry
  EXPECT_STRNE(CheckDockingParams(params), "");
  params.typed_receiver_types[0] = 1;
  EXPECT_STREQ(CheckDockingParams(params), "");
  EXPECT_EQ(ProbeTypeOf(params, 4), 1);
  EXPECT_EQ(ProbeTypeOf(params, 5), 0);
  EXPECT_EQ(ProbeTypeOf(params, 0), 0);
  params.typed_receiver_ids[3] = 4;
  params.typed_receiver_types[3] = 1;
  EXPECT_STRNE(CheckDockingParams(params), "");
}

}  // namespace
}  // namespace aar
