#include "core/sim/sim_docking.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

namespace aar {
namespace {

/// Sums of a few products of O(1..1e5) values: round-off far below this [m, m/s, N].
constexpr double kRoundOff = 1e-9;

HoseFrame LevelFrame() {
  HoseFrame f;
  f.p_WH = Vec3(100.0, 20.0, -3000.0);
  f.v_WH = Vec3(110.0, 0.0, 0.0);
  return f;
}

TEST(ProbeMotionInA, TipOfAReceiverFlyingWithTheFrame) {
  const HoseFrame frame = LevelFrame();
  ProbeGeometry probe;
  probe.tip_R = Vec3(5.6, -0.7, -0.9);
  probe.axis_R = Vec3::UnitX();
  AircraftKinematics r;
  r.p_WB = frame.p_WH + Vec3(-40.0, 1.0, 8.0);
  r.v_WB = frame.v_WH + Vec3(1.5, 0.0, 0.0);
  const ProbeMotion m = ProbeMotionInA(r, frame, probe, 0);
  EXPECT_TRUE(m.active);
  EXPECT_EQ(m.inverse_mass, 0.0);
  EXPECT_LT((m.p_AP - Vec3(-34.4, 0.3, 7.1)).norm(), kRoundOff);
  EXPECT_LT((m.v_AP - Vec3(1.5, 0.0, 0.0)).norm(), kRoundOff);
  EXPECT_LT((m.axis_A - Vec3::UnitX()).norm(), kRoundOff);
}

TEST(ProbeMotionInA, ATurningFrameAndAYawingReceiver) {
  // A turns at w about z: a tip at rest in W moves at -w x p in A; the receiver's yaw rate moves
  // its tip at w_R x tip
  HoseFrame frame = LevelFrame();
  frame.w_A = Vec3(0.0, 0.0, 0.1);
  ProbeGeometry probe;
  probe.tip_R = Vec3(5.0, 0.0, 0.0);
  AircraftKinematics r;
  r.p_WB = frame.p_WH + Vec3(-45.0, 0.0, 0.0);
  r.v_WB = frame.v_WH;
  r.w_WB_B = Vec3(0.0, 0.0, 0.2);
  const ProbeMotion m = ProbeMotionInA(r, frame, probe, 0);
  const Vec3 expected_v = Vec3(0.0, 1.0, 0.0) - frame.w_A.cross(Vec3(-40.0, 0.0, 0.0));
  EXPECT_LT((m.v_AP - expected_v).norm(), kRoundOff);
  EXPECT_LT((m.w_AP_A - Vec3(0.0, 0.0, 0.1)).norm(), kRoundOff);
}

/// Inputs with the receivers `ids` (the first the nearest), receiver j 10 (j + 1) m behind the
/// hose exit.
SimInputs ReceiversAt(const HoseFrame& frame, const std::vector<std::uint32_t>& ids) {
  SimInputs in;
  for (std::size_t j = 0; j < ids.size(); ++j) {
    AircraftKinematics k;
    k.p_WB = frame.p_WH - Vec3(10.0 * static_cast<double>(j + 1), 0.0, 0.0);
    if (j == 0) {
      in.receiver_present = true;
      in.receiver_id = ids[j];
      in.receiver = k;
    } else {
      TrackedReceiver& o = in.other_receivers[j - 1];
      o.id = ids[j];
      o.kinematics = k;
      ++in.other_receiver_count;
    }
  }
  return in;
}

/// The x of the tip in A of the receiver that is `behind_m` behind the exit (ReceiversAt).
double TipX(const DockingParams& params, double behind_m) {
  return -behind_m + params.contact.probe_types[0].tip_R.x();
}

TEST(ProbesInSlots, AReceiverKeepsItsSlotWhateverTheOrderAndNewOnesTakeTheFreeSlots) {
  const HoseFrame frame = LevelFrame();
  const DockingParams params;
  CouplingLatchState latch;
  std::array<std::uint32_t, kMaxDockingProbes> last{};
  DockingInputs di;
  EXPECT_EQ(ProbesInSlots(ReceiversAt(frame, {7, 4, 9}), frame, params, last, latch, di), 3);
  EXPECT_EQ(di.probe_count, kMaxDockingProbes);
  EXPECT_EQ(di.receiver_ids[0], 7U);
  EXPECT_EQ(di.receiver_ids[1], 4U);
  EXPECT_EQ(di.receiver_ids[2], 9U);
  for (int i = 3; i < kMaxDockingProbes; ++i) {
    EXPECT_FALSE(di.probes[static_cast<std::size_t>(i)].active) << i;
    EXPECT_EQ(di.receiver_ids[static_cast<std::size_t>(i)], 0U) << i;
  }
  // 9 is now the nearest, 7 is gone, 5 is new: 9 and 4 keep their slots, 5 takes slot 0
  last = di.receiver_ids;
  EXPECT_EQ(ProbesInSlots(ReceiversAt(frame, {9, 4, 5}), frame, params, last, latch, di), 3);
  EXPECT_EQ(di.receiver_ids[0], 5U);
  EXPECT_EQ(di.receiver_ids[1], 4U);
  EXPECT_EQ(di.receiver_ids[2], 9U);
  // each slot's probe is its own receiver's (receiver j of the inputs is 10 (j + 1) m behind)
  EXPECT_NEAR(di.probes[2].p_AP.x(), TipX(params, 10.0), kRoundOff);
  EXPECT_NEAR(di.probes[1].p_AP.x(), TipX(params, 20.0), kRoundOff);
  EXPECT_NEAR(di.probes[0].p_AP.x(), TipX(params, 30.0), kRoundOff);
}

TEST(ProbesInSlots, TheLatchedSlotIsKeptForItsMissingReceiverAndRepeatsAreLeftOut) {
  const HoseFrame frame = LevelFrame();
  const DockingParams params;
  std::array<std::uint32_t, kMaxDockingProbes> last{};
  last[0] = 7;
  last[1] = 4;
  CouplingLatchState latch;
  latch.coupled = true;
  latch.probe = 1;
  latch.receiver_id = 4;
  DockingInputs di;
  // 4 (latched) is missing this frame; 6 is new and must not get its slot; the repeated 7 and
  // the id 0 are left out
  EXPECT_EQ(ProbesInSlots(ReceiversAt(frame, {7, 6, 7, 0}), frame, params, last, latch, di), 2);
  EXPECT_EQ(di.receiver_ids[0], 7U);
  EXPECT_EQ(di.receiver_ids[1], 4U);
  EXPECT_FALSE(di.probes[1].active);
  EXPECT_EQ(di.receiver_ids[2], 6U);
  EXPECT_TRUE(di.probes[2].active);
  for (int i = 3; i < kMaxDockingProbes; ++i) {
    EXPECT_EQ(di.receiver_ids[static_cast<std::size_t>(i)], 0U) << i;
  }
}

TEST(ProbesInSlots, EightReceiversFillEverySlot) {
  const HoseFrame frame = LevelFrame();
  const DockingParams params;
  const std::array<std::uint32_t, kMaxDockingProbes> last{};
  const CouplingLatchState latch;
  DockingInputs di;
  const SimInputs in = ReceiversAt(frame, {1, 2, 3, 4, 5, 6, 7, 8});
  ASSERT_EQ(in.other_receiver_count, kMaxSimReceivers - 1);
  EXPECT_TRUE(ReceiversFinite(in));
  EXPECT_TRUE(AnyReceiver(in));
  EXPECT_EQ(ProbesInSlots(in, frame, params, last, latch, di), kMaxDockingProbes);
  for (int i = 0; i < kMaxDockingProbes; ++i) {
    EXPECT_EQ(di.receiver_ids[static_cast<std::size_t>(i)], static_cast<std::uint32_t>(i + 1));
  }
  SimInputs bad = in;
  bad.other_receivers[6].kinematics.v_WB.x() = std::nan("");
  EXPECT_FALSE(ReceiversFinite(bad));
  EXPECT_FALSE(AnyReceiver(SimInputs{}));
}

TEST(ProbesInSlots, EachReceiverHasItsOwnTypesProbe) {
  // receivers 4 and 9 of a second type whose probe is 2 m further forward and 1.5 m to the
  // right, with its own axis; 7 has the configured type's
  const HoseFrame frame = LevelFrame();
  DockingParams params;
  ProbeGeometry other = params.contact.probe_types[0];
  other.tip_R += Vec3(2.0, 1.5, 0.0);
  other.axis_R = Vec3(1.0, 0.0, 0.2).normalized();
  params.contact.probe_types[1] = other;
  params.contact.probe_type_count = 2;
  params.typed_receiver_ids[0] = 4;
  params.typed_receiver_types[0] = 1;
  params.typed_receiver_ids[1] = 9;
  params.typed_receiver_types[1] = 1;
  ASSERT_STREQ(CheckDockingParams(params), "");
  EXPECT_EQ(ProbeTypeOf(params, 7), 0);
  EXPECT_EQ(ProbeTypeOf(params, 4), 1);
  EXPECT_EQ(ProbeTypeOf(params, 9), 1);
  EXPECT_EQ(ProbeTypeOf(params, 0), 0);
  const std::array<std::uint32_t, kMaxDockingProbes> last{};
  const CouplingLatchState latch;
  DockingInputs di;
  ASSERT_EQ(ProbesInSlots(ReceiversAt(frame, {7, 4, 9}), frame, params, last, latch, di), 3);
  EXPECT_EQ(di.probes[0].type, 0);
  EXPECT_EQ(di.probes[1].type, 1);
  EXPECT_EQ(di.probes[2].type, 1);
  // the tips: receiver j is 10 (j + 1) m behind the exit, each with its own type's tip
  const Vec3 tip0 = params.contact.probe_types[0].tip_R;
  EXPECT_LT((di.probes[0].p_AP - (Vec3(-10.0, 0.0, 0.0) + tip0)).norm(), kRoundOff);
  EXPECT_LT((di.probes[1].p_AP - (Vec3(-20.0, 0.0, 0.0) + other.tip_R)).norm(), kRoundOff);
  EXPECT_LT((di.probes[2].p_AP - (Vec3(-30.0, 0.0, 0.0) + other.tip_R)).norm(), kRoundOff);
  EXPECT_LT((di.probes[1].axis_A - other.axis_R).norm(), kRoundOff);
  EXPECT_LT((di.probes[0].axis_A - params.contact.probe_types[0].axis_R.normalized()).norm(),
            kRoundOff);
}

TEST(CouplingStateOf, MapsEveryPhase) {
  EXPECT_EQ(CouplingStateOf(DockingPhase::kFree), CouplingState::kFree);
  EXPECT_EQ(CouplingStateOf(DockingPhase::kContact), CouplingState::kContact);
  EXPECT_EQ(CouplingStateOf(DockingPhase::kCoupled), CouplingState::kCoupled);
}

TEST(ProbeNearBasket, TheReachAndTheFramesTravel) {
  DockingParams params;
  ProbeMotion probe;
  probe.active = true;
  const BasketGeometry& b = params.contact.basket;
  const ProbeGeometry& g = params.contact.probe_types[0];
  const double reach = params.approach_radius + b.canopy_depth + b.throat_depth +
                       b.rim_tube_radius + g.shaft_length + g.tip_radius;
  probe.p_AP = Vec3(-(reach - 0.01), 0.0, 0.0);
  EXPECT_TRUE(ProbeNearBasket(params, probe, Vec3::Zero(), 0.0, 0.01));
  probe.p_AP = Vec3(-(reach + 0.01), 0.0, 0.0);
  EXPECT_FALSE(ProbeNearBasket(params, probe, Vec3::Zero(), 0.0, 0.01));
  // 2 m/s over 0.01 s brings it 2 cm nearer
  EXPECT_TRUE(ProbeNearBasket(params, probe, Vec3::Zero(), 2.0, 0.01));
}

TEST(ImplicitCouplingForce, SatisfiesTheSpringLawAtTheFramesEnd) {
  DockingParams params;
  const Mat3 g_tt = Vec3(1.0 / 30.0, 1.0 / 40.0, 1.0 / 25.0).asDiagonal();
  const CouplingSpring spring = CouplingSpringFor(params, g_tt);
  EXPECT_EQ(spring.stiffness, params.contact.coupling_stiffness);
  EXPECT_NEAR(spring.damping, 2.0 * std::sqrt(spring.stiffness * 3.0 / g_tt.trace()), kRoundOff);
  const Vec3 p(0.01, -0.02, 0.005), v(0.3, 0.1, -0.2), a(1.0, 0.0, 2.0);
  const Vec3 hold(0.0, 0.0, 0.0), hold_v(1.5, 0.0, 0.0);
  for (const double dt : {0.02, 0.01, 0.001}) {
    const Vec3 x_free = p + v * dt + 0.5 * a * dt * dt;
    const Vec3 v_free = v + a * dt;
    const Vec3 f = ImplicitCouplingForce(spring, 0.5 * dt * dt * g_tt, dt * g_tt, x_free, v_free,
                                         hold, hold_v);
    const Vec3 x_end = p + v * dt + 0.5 * (a + g_tt * f) * dt * dt;
    const Vec3 v_end = v + (a + g_tt * f) * dt;
    const Vec3 law = CouplingForceAt(spring, x_end, v_end, hold, hold_v);
    EXPECT_LT((f - law).norm(), kRoundOff * spring.stiffness) << dt;
  }
}

TEST(ImplicitCouplingForce, HoldsARigidBasketAtEveryRateWithoutGrowth) {
  // a free 30 kg point at the coupling point, 2 cm off the hold point: the implicit spring pulls
  // it in without overshoot growth at 50 to 1000 Hz (backward Euler of a critically damped
  // oscillator: |amplification| < 1 for every omega dt)
  DockingParams params;
  const Mat3 g_tt = Mat3::Identity() / 30.0;
  const CouplingSpring spring = CouplingSpringFor(params, g_tt);
  constexpr double kStart = 0.02;    // [m]
  constexpr double kSettled = 1e-6;  // after 1 s: e^{-omega t} with omega = 100 rad/s [m]
  for (const double dt : {0.02, 0.01, 0.001}) {
    Vec3 x(kStart, 0.0, 0.0), v = Vec3::Zero();
    double largest = 0.0;
    for (int k = 0; k < static_cast<int>(std::lround(1.0 / dt)); ++k) {
      const Vec3 f = ImplicitCouplingForce(spring, 0.5 * dt * dt * g_tt, dt * g_tt, x + v * dt, v,
                                           Vec3::Zero(), Vec3::Zero());
      x += v * dt + 0.5 * g_tt * f * dt * dt;
      v += g_tt * f * dt;
      largest = std::max(largest, x.norm());
    }
    EXPECT_LE(largest, kStart) << dt;
    EXPECT_LT(x.norm(), kSettled) << dt;
  }
}

TEST(CouplingPreloadAfter, TakesTheSpringsStretchOutUnderASteadyPull) {
  // the 30 kg point of the test above pulled by a steady 500 N (the hose on a held probe): the
  // spring alone holds it F/k = 1.7 mm off the hold point; with the preload it settles on the
  // hold point, at 50 to 1000 Hz, without growth
  DockingParams params;
  const Mat3 g_tt = Mat3::Identity() / 30.0;
  const CouplingSpring spring = CouplingSpringFor(params, g_tt);
  const Vec3 pull(-500.0, 0.0, 100.0);  // [N]
  const double stretch = pull.norm() / spring.stiffness;
  constexpr double kSettled = 1e-6;  // after 3 s: e^{-3 / 0.1} of the 1.7 mm [m]
  for (const double dt : {0.02, 0.01, 0.001}) {
    Vec3 x = Vec3::Zero(), v = Vec3::Zero(), preload = Vec3::Zero();
    double largest = 0.0;
    for (int k = 0; k < static_cast<int>(std::lround(3.0 / dt)); ++k) {
      // x_free and v_free carry the pull's own motion over the frame
      const Vec3 f = ImplicitCouplingForce(
          spring, 0.5 * dt * dt * g_tt, dt * g_tt, x + v * dt + 0.5 * g_tt * pull * dt * dt,
          v + g_tt * pull * dt, Vec3::Zero(), Vec3::Zero(), preload);
      const Vec3 total = f + pull;
      x += v * dt + 0.5 * g_tt * total * dt * dt;
      v += g_tt * total * dt;
      preload = CouplingPreloadAfter(preload, f, dt);
      largest = std::max(largest, x.norm());
    }
    EXPECT_LT(x.norm(), kSettled) << dt;
    EXPECT_LT((preload + pull).norm(), spring.stiffness * kSettled) << dt;
    EXPECT_LE(largest, 1.5 * stretch) << dt;
  }
  // the update itself: the exact first-order lag
  const Vec3 p = CouplingPreloadAfter(Vec3::Zero(), Vec3(100.0, 0.0, 0.0), kCouplingPreloadTime_s);
  EXPECT_NEAR(p.x(), 100.0 * (1.0 - std::exp(-1.0)), kRoundOff);
}

TEST(CouplingOffsetAt, ClosesAtTheCentringSpeedThenStays) {
  const Vec3 offset0(0.012, 0.0, -0.009);  // 15 mm
  const double closes_in = offset0.norm() / kCouplingCentringSpeed_mps;
  Vec3 offset, rate;
  CouplingOffsetAt(offset0, 0.5 * closes_in, offset, rate);
  EXPECT_LT((offset - 0.5 * offset0).norm(), kRoundOff);
  EXPECT_LT((rate + kCouplingCentringSpeed_mps * offset0.normalized()).norm(), kRoundOff);
  CouplingOffsetAt(offset0, 2.0 * closes_in, offset, rate);
  EXPECT_EQ(offset, Vec3::Zero());
  EXPECT_EQ(rate, Vec3::Zero());
  CouplingOffsetAt(offset0, 0.0, offset, rate);
  EXPECT_EQ(offset, offset0);
}

TEST(PublishDocking, CopiesTheReport) {
  SimDockingReport r;
  r.phase = DockingPhase::kCoupled;
  r.coupled_receiver_id = 7;
  r.contact_force_A = Vec3(1.0, 2.0, 3.0);
  DockingEvent e;
  e.kind = DockingEventKind::kCapture;
  r.events.Push(e);
  r.counters.captures = 1;
  r.peak_tension_N = 1234.0;
  SimOutputs o;
  PublishDocking(r, o);
  EXPECT_EQ(o.coupling, CouplingState::kCoupled);
  EXPECT_EQ(o.coupled_receiver_id, 7U);
  EXPECT_EQ(o.contact_force_A, r.contact_force_A);
  ASSERT_EQ(o.coupling_events.count, 1);
  EXPECT_EQ(o.coupling_events.events[0].kind, DockingEventKind::kCapture);
  EXPECT_EQ(o.docking.captures, 1U);
  EXPECT_EQ(o.coupled_peak_tension_N, r.peak_tension_N);
}

TEST(PushInRate, IsTheClosureOnTheRootAlongTheEndTangent) {
  const Vec3 tangent = Vec3(1.0, 0.0, 0.3).normalized();  // root to end: aft and down
  EXPECT_NEAR(PushInRate(-2.5 * tangent, tangent), 2.5, kRoundOff);
  EXPECT_NEAR(PushInRate(Vec3(0.0, 1.0, 0.0), tangent), 0.0, kRoundOff);  // sideways
  EXPECT_LT(PushInRate(tangent, tangent), 0.0);                           // backing out
}

/// A report of a capture frame; `capture_warned`: the capture came with its whip warning.
SimDockingReport CoupledReport(bool capture_warned) {
  SimDockingReport r;
  r.phase = DockingPhase::kCoupled;
  r.coupled_receiver_id = 4;
  DockingEvent capture;
  capture.kind = DockingEventKind::kCapture;
  r.events.Push(capture);
  if (capture_warned) {
    DockingEvent warning;
    warning.kind = DockingEventKind::kHoseWhipWarning;
    r.events.Push(warning);
  }
  return r;
}

TEST(MonitorCoupledSlack, WarnsOncePerEpisodeAndKeepsThePeakSinceTheCapture) {
  const HoseReelParams reel;
  HoseReelState state;
  DockingCounters counters;
  SimDockingReport r = CoupledReport(false);
  SlackMonitorInputs in;
  in.time_s = 1.0;
  in.tension_root_N = reel.set_tension;
  in.push_in_rate_mps = 2.5;  // beyond the reel's take-up rate: slack
  MonitorCoupledSlack(reel, state, in, r, counters);
  ASSERT_EQ(r.events.count, 2);
  EXPECT_EQ(r.events.events[1].kind, DockingEventKind::kHoseWhipWarning);
  EXPECT_EQ(r.events.events[1].receiver_id, 4U);
  EXPECT_EQ(r.events.events[1].closure_speed_mps, in.push_in_rate_mps);
  EXPECT_EQ(counters.whip_warnings, 1U);
  // still slack next frame, with a higher tension: no second warning, the peak follows
  r.events.Clear();
  in.tension_root_N = 2.0 * reel.set_tension;
  MonitorCoupledSlack(reel, state, in, r, counters);
  EXPECT_EQ(r.events.count, 0);
  EXPECT_EQ(counters.whip_warnings, 1U);
  EXPECT_EQ(r.peak_tension_N, in.tension_root_N);
  // released: the episode ends; a free basket is not monitored
  r.phase = DockingPhase::kFree;
  MonitorCoupledSlack(reel, state, in, r, counters);
  EXPECT_FALSE(state.coupled);
  MonitorCoupledSlack(reel, state, in, r, counters);
  EXPECT_EQ(r.events.count, 0);
}

TEST(MonitorCoupledSlack, AFastCaptureThatWarnedDoesNotWarnAgain) {
  const HoseReelParams reel;
  HoseReelState state;
  DockingCounters counters;
  SimDockingReport r = CoupledReport(true);
  SlackMonitorInputs in;
  in.tension_root_N = reel.set_tension;
  in.push_in_rate_mps = 3.0;
  MonitorCoupledSlack(reel, state, in, r, counters);
  EXPECT_EQ(r.events.count, 2);  // the capture and its own warning only
  EXPECT_EQ(counters.whip_warnings, 0U);
  EXPECT_TRUE(state.slack);
}

}  // namespace
}  // namespace aar
