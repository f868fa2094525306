#include "core/drogue/coupling_latch.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace aar {
namespace {

/// Linear interpolation of a linear ramp is exact; the event time carries the round-off of
/// t - (1 - f) dt on O(1) s values: a few ulps of a second.
constexpr double kTimeTol = 1e-12;
constexpr double kDeg = std::numbers::pi / 180.0;

CouplingLatchState Coupled() {
  CouplingLatchState s;
  CouplingLatchParams p;
  DockingEventBuffer events;
  CaptureInputs c;
  c.receiver_id = 7;
  LatchCapture(p, s, c, false, events);
  return s;
}

TEST(CouplingLatch, CaptureWindowAndRadiusAreInclusive) {
  const CouplingLatchParams p;
  const double r = 0.015;
  EXPECT_TRUE(DecideCapture(p, r, r, p.min_closure_speed).latched);
  EXPECT_FALSE(DecideCapture(p, r, std::nextafter(r, 1.0), 2.0).latched);
  EXPECT_FALSE(DecideCapture(p, r, 0.0, std::nextafter(p.min_closure_speed, 0.0)).latched);
  const CaptureDecision at_max = DecideCapture(p, r, 0.0, p.max_closure_speed);
  EXPECT_TRUE(at_max.latched);
  EXPECT_FALSE(at_max.whip_risk);
  const CaptureDecision fast = DecideCapture(p, r, 0.0, std::nextafter(p.max_closure_speed, 9.0));
  EXPECT_TRUE(fast.latched);
  EXPECT_TRUE(fast.whip_risk);
}

TEST(CouplingLatch, CaptureCouplesAndRaisesTheWhipRiskAboveTheWindow) {
  const CouplingLatchParams p;
  CouplingLatchState s;
  DockingEventBuffer events;
  CaptureInputs c;
  c.probe = 2;
  c.receiver_id = 12;
  c.time_s = 3.25;
  c.closure_mps = 3.0;
  c.offset_m = 0.004;
  LatchCapture(p, s, c, true, events);
  EXPECT_TRUE(s.coupled);
  EXPECT_EQ(s.probe, 2);
  EXPECT_EQ(s.receiver_id, 12u);
  ASSERT_EQ(events.count, 2);
  EXPECT_EQ(events.events[0].kind, DockingEventKind::kCapture);
  EXPECT_TRUE(events.events[0].whip_risk);
  EXPECT_EQ(events.events[0].offset_m, 0.004);
  EXPECT_EQ(events.events[1].kind, DockingEventKind::kHoseWhipWarning);
  EXPECT_EQ(events.events[1].time_s, 3.25);
  EXPECT_EQ(events.events[1].closure_speed_mps, 3.0);
}

/// Ramps the force along `direction` at `rate` [N/s], frames of dt, until release; returns the
/// frame (1-based) of release and the event.
struct RampResult {
  int frame = 0;
  LatchRelease kind = LatchRelease::kNone;
  DockingEvent event;
};

RampResult Ramp(const CouplingLatchParams& p, const Vec3& direction, double rate, double dt) {
  CouplingLatchState s = Coupled();
  RampResult out;
  for (int f = 1; f < 100000; ++f) {
    DockingEventBuffer events;
    ReleaseInputs in;
    in.time_s = f * dt;
    in.dt = dt;
    in.force_on_probe_A = rate * in.time_s * direction;
    out.kind = CheckLatchRelease(p, s, in, events);
    if (out.kind != LatchRelease::kNone) {
      out.frame = f;
      EXPECT_EQ(events.count, 1);
      out.event = events.events[0];
      EXPECT_FALSE(s.coupled);
      return out;
    }
  }
  return out;
}

TEST(CouplingLatch, BackOutDisconnectsWithinOneFrameOfThePullOutForce) {
  const CouplingLatchParams p;
  for (const double rate_hz : {50.0, 100.0, 1000.0}) {
    for (const double ramp : {1.0e3, 7.3e3, 4.0e4}) {  // [N/s]
      const double dt = 1.0 / rate_hz;
      const RampResult r = Ramp(p, Vec3::UnitX(), ramp, dt);
      const double t_cross = p.disconnect_force / ramp;
      EXPECT_EQ(r.kind, LatchRelease::kDisconnect);
      // released in the first frame whose force reaches the threshold, not later
      EXPECT_GE(ramp * (r.frame * dt), p.disconnect_force);
      EXPECT_LT(ramp * ((r.frame - 1) * dt), p.disconnect_force);
      EXPECT_NEAR(r.event.time_s, t_cross, kTimeTol);
      EXPECT_EQ(r.event.kind, DockingEventKind::kDisconnect);
      EXPECT_EQ(r.event.receiver_id, 7u);
      EXPECT_GE(r.event.force_N, p.disconnect_force);
    }
  }
}

TEST(CouplingLatch, AngledPullBreaksAwayAtTheDisconnectForce) {
  const CouplingLatchParams p;
  const double angle = p.breakaway_cone + 10.0 * kDeg;
  const Vec3 dir(std::cos(angle), std::sin(angle), 0.0);
  const double dt = 0.01;
  const RampResult r = Ramp(p, dir, 5.0e3, dt);
  EXPECT_EQ(r.kind, LatchRelease::kBreakaway);
  EXPECT_NEAR(r.event.time_s, p.disconnect_force / 5.0e3, kTimeTol);
  EXPECT_NEAR(r.event.angle_rad, angle, 1e-12);
}

TEST(CouplingLatch, PullInsideTheConeDisconnectsOnItsAxialPart) {
  const CouplingLatchParams p;
  const double angle = p.breakaway_cone - 10.0 * kDeg;
  const Vec3 dir(std::cos(angle), 0.0, std::sin(angle));
  const double ramp = 5.0e3;
  const RampResult r = Ramp(p, dir, ramp, 0.01);
  EXPECT_EQ(r.kind, LatchRelease::kDisconnect);
  EXPECT_NEAR(r.event.time_s, p.disconnect_force / (ramp * std::cos(angle)), kTimeTol);
}

TEST(CouplingLatch, ExcessiveForceBreaksAwayInAnyDirectionButAPushAlongTheAxis) {
  const CouplingLatchParams p;
  // a pull along the axis beyond the breakaway force in one frame: a breakaway, not a disconnect
  {
    CouplingLatchState s = Coupled();
    DockingEventBuffer events;
    ReleaseInputs in;
    in.dt = 0.02;
    in.force_on_probe_A = Vec3(1.5 * p.breakaway_force, 0.0, 0.0);
    EXPECT_EQ(CheckLatchRelease(p, s, in, events), LatchRelease::kBreakaway);
  }
  // a push along -x (into the coupling's seat) never releases, at any force: the seat takes it,
  // the weak link fails in shear and bending (the ramp runs to 4e7 N)
  const RampResult r = Ramp(p, -Vec3::UnitX(), 2.0e4, 0.02);
  EXPECT_EQ(r.kind, LatchRelease::kNone);
  // a push 10 deg off the axis levers the nozzle out once its lateral part reaches the pull-out
  // force (the angled rule; a push's angle from the axis is beyond any cone)
  const double tilt = 10.0 * kDeg;
  const RampResult pushed = Ramp(p, Vec3(-std::cos(tilt), std::sin(tilt), 0.0), 2.0e4, 0.02);
  EXPECT_EQ(pushed.kind, LatchRelease::kBreakaway);
  EXPECT_NEAR(pushed.event.time_s, p.disconnect_force / (2.0e4 * std::sin(tilt)), kTimeTol);
  // a push at 135 deg levers the probe out once its lateral part reaches the pull-out force
  const double ramp = 5.0e3;
  const RampResult side = Ramp(p, Vec3(-std::sqrt(0.5), std::sqrt(0.5), 0.0), ramp, 0.01);
  EXPECT_EQ(side.kind, LatchRelease::kBreakaway);
  EXPECT_NEAR(side.event.time_s, p.disconnect_force / (ramp * std::sqrt(0.5)), kTimeTol);
  // a jump from nothing to beyond the threshold releases in that frame, at the crossing of the
  // interpolated force
  CouplingLatchState s = Coupled();
  DockingEventBuffer events;
  ReleaseInputs in;
  in.dt = 0.02;
  in.time_s = 1.0;
  CheckLatchRelease(p, s, in, events);
  in.time_s = 1.02;
  in.force_on_probe_A = Vec3(0.0, 2.0 * p.breakaway_force, 0.0);
  EXPECT_EQ(CheckLatchRelease(p, s, in, events), LatchRelease::kBreakaway);
  EXPECT_NEAR(events.events[0].time_s, 1.01, kTimeTol);
}

TEST(CouplingLatch, FreeLatchIgnoresForces) {
  const CouplingLatchParams p;
  CouplingLatchState s;
  DockingEventBuffer events;
  ReleaseInputs in;
  in.force_on_probe_A = Vec3(1e6, 0.0, 0.0);
  EXPECT_EQ(CheckLatchRelease(p, s, in, events), LatchRelease::kNone);
  EXPECT_EQ(events.count, 0);
}

TEST(CouplingLatch, ChecksRejectEachBadValue) {
  EXPECT_STREQ(CheckCouplingLatchParams({}), "");
  CouplingLatchParams p;
  p.max_closure_speed = p.min_closure_speed;
  EXPECT_STRNE(CheckCouplingLatchParams(p), "");
  p = {};
  p.breakaway_force = p.disconnect_force;
  EXPECT_STRNE(CheckCouplingLatchParams(p), "");
  p = {};
  p.breakaway_cone = 0.5 * std::numbers::pi;
  EXPECT_STRNE(CheckCouplingLatchParams(p), "");
  p = {};
  p.disconnect_force = 0.0;
  EXPECT_STRNE(CheckCouplingLatchParams(p), "");
}

}  // namespace
}  // namespace aar
