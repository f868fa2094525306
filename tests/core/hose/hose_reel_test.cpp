#include "core/hose/hose_reel.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/alloc_counter.hpp"

namespace aar {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
/// Exact piecewise solution evaluated per frame: round-off of O(1e3) N and O(30) m values
/// accumulated over up to a thousand frames.
constexpr double kLengthTol = 1e-9;   // [m]
constexpr double kTensionTol = 1e-7;  // [N]
/// The acceptance for a push-in at the reel's rate: the root tension within 10 % of its
/// set value.
constexpr double kPushInTension = 0.10;

/// A toy held hose: its root tension falls with the deployed length at stiffness k and with the
/// probe's push-in (the length the geometry needs shrinks at the push-in rate):
///   T = T_ref - k (L - L_need),  L_need = L_ref - x_push.
struct ToyHose {
  double k = 500.0;       // [N/m]
  double t_ref = 1100.0;  // [N]
  double l_ref = 30.0;    // [m]
  double Tension(double length, double push) const { return t_ref - k * (length - (l_ref - push)); }
};

TEST(HoseReel, RelaxesTheTensionWithItsResponseTimeAtAnyFrameRate) {
  const HoseReelParams p;
  const ToyHose hose{p.design_stiffness, p.set_tension, p.max_length};
  // a small deficit (within the rate band): e(t) = e0 exp(-t / tau) exactly
  const double e0 = -0.5 * p.max_take_up_rate * p.design_stiffness * p.response_time;
  for (const double rate : {50.0, 100.0, 333.0, 1000.0}) {
    const double dt = 1.0 / rate;
    HoseReelState s = HoseReelAtTrail(p);
    const double push = -e0 / hose.k;  // the probe has pushed in so much, at once
    DockingEventBuffer events;
    const int frames = static_cast<int>(std::round(0.3 / dt));
    for (int f = 0; f < frames; ++f) {
      HoseReelInputs in;
      in.tension_root_N = hose.Tension(s.length, push);
      in.tension_stiffness_N_per_m = hose.k;
      HoseReelOutputs out;
      ASSERT_EQ(StepHoseReel(p, s, in, dt, out, events), HoseReelStatus::kOk);
    }
    const double t = frames * dt;
    const double e = hose.Tension(s.length, push) - p.set_tension;
    EXPECT_NEAR(e, e0 * std::exp(-t / p.response_time), kTensionTol) << rate;
    EXPECT_NEAR(s.rate, e / (p.design_stiffness * p.response_time), kTensionTol) << rate;
  }
}

TEST(HoseReel, RateLimitThenExponentialMatchesThePiecewiseSolution) {
  const HoseReelParams p;
  const double k = 2.0 * p.design_stiffness;  // a stiffer hose: the loop runs faster
  const double g = 1.0 / (p.design_stiffness * p.response_time);
  const double e0 = -800.0;  // far beyond the take-up band of -v_in / g = -75 N
  const double band = -p.max_take_up_rate / g;
  const double t_band = (band - e0) / (k * p.max_take_up_rate);
  for (const double rate : {50.0, 1000.0}) {
    const double dt = 1.0 / rate;
    HoseReelState s = HoseReelAtTrail(p);
    DockingEventBuffer events;
    const double t0 = p.set_tension + e0;
    const int frames = static_cast<int>(std::round(0.6 / dt));
    for (int f = 0; f < frames; ++f) {
      HoseReelInputs in;
      in.tension_root_N = t0 - k * (s.length - p.max_length);
      in.tension_stiffness_N_per_m = k;
      HoseReelOutputs out;
      StepHoseReel(p, s, in, dt, out, events);
      EXPECT_GE(s.rate, -p.max_take_up_rate * (1.0 + 4 * kEps));
    }
    const double t = frames * dt;
    const double expected =
        p.max_length - p.max_take_up_rate * t_band +
        band * (1.0 - std::exp(-k * g * (t - t_band))) / k;  // g e / (k g) (1 - e^{-kgt})
    EXPECT_NEAR(s.length, expected, kLengthTol) << rate;
  }
}

TEST(HoseReel, FreeTrailRestsOnItsStopAndTheTakeUpStopHolds) {
  const HoseReelParams p;
  DockingEventBuffer events;
  HoseReelState s = HoseReelAtTrail(p);
  HoseReelInputs in;
  in.tension_root_N = 1461.0;          // the free trail's root tension (aar_sim steady)
  in.tension_stiffness_N_per_m = 0.0;  // pulling on a free-trailing hose changes nothing
  HoseReelOutputs out;
  StepHoseReel(p, s, in, 0.02, out, events);
  EXPECT_EQ(s.length, p.max_length);
  EXPECT_EQ(s.rate, 0.0);
  EXPECT_TRUE(out.at_stop);
  // a slack hose against the take-up stop stays there
  s.length = p.min_length + 0.01;
  in.tension_root_N = 0.0;
  StepHoseReel(p, s, in, 0.02, out, events);
  EXPECT_EQ(s.length, p.min_length);
  EXPECT_TRUE(out.at_stop);
  StepHoseReel(p, s, in, 0.02, out, events);
  EXPECT_EQ(s.length, p.min_length);
  EXPECT_EQ(s.rate, 0.0);
}

/// Pushes in at `speed` [m/s] for `duration` [s] (then holds), coupled, frames of dt; returns
/// the worst relative tension error after the first `settle` seconds and the events.
struct PushIn {
  double worst = 0.0;
  double peak = 0.0;
  bool slack = false;
  std::vector<DockingEvent> events;
};

PushIn RunPushIn(const HoseReelParams& p, double speed, double duration, double hold, double dt,
                 double settle) {
  const ToyHose hose{p.design_stiffness, p.set_tension, p.max_length};
  HoseReelState s = HoseReelAtTrail(p);
  PushIn r;
  double push = 0.0;
  const int frames = static_cast<int>(std::round((duration + hold) / dt));
  for (int f = 0; f < frames; ++f) {
    const double t = f * dt;
    const double v = t < duration ? speed : 0.0;
    HoseReelInputs in;
    in.time_s = t;
    in.tension_root_N = std::max(0.0, hose.Tension(s.length, push));
    in.tension_stiffness_N_per_m = hose.k;
    in.coupled = true;
    in.push_in_rate_mps = v;
    in.receiver_id = 2;
    DockingEventBuffer events;
    HoseReelOutputs out;
    StepHoseReel(p, s, in, dt, out, events);
    for (int e = 0; e < events.count; ++e) r.events.push_back(events.events[std::size_t(e)]);
    if (t > settle) {
      r.worst = std::max(r.worst, std::abs(in.tension_root_N - p.set_tension) / p.set_tension);
    }
    r.slack = r.slack || out.slack;
    r.peak = s.peak_tension;
    push += v * dt;
  }
  return r;
}

TEST(HoseReel, PushInAtTheReelsRateKeepsTheTensionNearItsSetValue) {
  const HoseReelParams p;
  for (const double rate : {50.0, 100.0, 1000.0}) {
    // 1.5 m at the reel's largest take-up rate, then hold; after one response time
    const double speed = p.max_take_up_rate;
    const PushIn r = RunPushIn(p, speed, 1.5 / speed, 1.0, 1.0 / rate, p.response_time);
    EXPECT_LT(r.worst, kPushInTension) << rate;
    EXPECT_FALSE(r.slack) << rate;
    EXPECT_TRUE(r.events.empty()) << rate;
  }
}

TEST(HoseReel, PushInFasterThanTheReelRaisesOneWhipWarning) {
  const HoseReelParams p;
  const double speed = 2.5;  // the fast_closure scenario's closure
  const PushIn r = RunPushIn(p, speed, 1.5 / speed, 1.0, 0.01, 0.0);
  ASSERT_EQ(r.events.size(), 1u);
  const DockingEvent& e = r.events[0];
  EXPECT_EQ(e.kind, DockingEventKind::kHoseWhipWarning);
  EXPECT_EQ(e.time_s, 0.0);  // detected in the first frame from the closure rate
  EXPECT_EQ(e.closure_speed_mps, speed);
  EXPECT_EQ(e.receiver_id, 2u);
  EXPECT_TRUE(r.slack);
}

TEST(HoseReel, LowTensionAloneIsSlackAndTheWarningReArms) {
  const HoseReelParams p;
  HoseReelState s = HoseReelAtTrail(p);
  DockingEventBuffer events;
  HoseReelOutputs out;
  HoseReelInputs in;
  in.coupled = true;
  in.tension_stiffness_N_per_m = p.design_stiffness;
  const std::vector<double> tensions = {
      p.set_tension,         0.5 * p.slack_tension, 0.0,
      p.rearm_tension + 1.0, 2.0 * p.set_tension,   0.5 * p.slack_tension};
  for (const double t : tensions) {
    in.tension_root_N = t;
    StepHoseReel(p, s, in, 0.01, out, events);
  }
  ASSERT_EQ(events.count, 2);  // once per slack episode
  EXPECT_EQ(events.events[0].force_N, 0.5 * p.slack_tension);
  EXPECT_EQ(s.peak_tension, 2.0 * p.set_tension);
  // a new capture starts the peak afresh
  in.coupled = false;
  StepHoseReel(p, s, in, 0.01, out, events);
  in.coupled = true;
  in.tension_root_N = p.set_tension;
  StepHoseReel(p, s, in, 0.01, out, events);
  EXPECT_EQ(s.peak_tension, p.set_tension);
}

TEST(HoseReel, TheSlackMonitorAloneWarnsAsTheReelStepAndLeavesTheLength) {
  // a closure above the take-up rate, then a low tension in the same episode, a recovery, and a
  // second slack episode: the monitor alone raises what the reel step raises, frame for frame
  const HoseReelParams p;
  HoseReelState reel = HoseReelAtTrail(p);
  HoseReelState monitor = HoseReelAtTrail(p);
  DockingEventBuffer reel_events, monitor_events;
  HoseReelOutputs out;
  HoseReelInputs in;
  in.coupled = true;
  in.receiver_id = 3;
  in.tension_stiffness_N_per_m = p.design_stiffness;
  struct Frame {
    double tension_N, push_in_mps;
  };
  const std::vector<Frame> frames = {{p.set_tension, 2.0 * p.max_take_up_rate},
                                     {0.5 * p.slack_tension, 0.0},
                                     {p.set_tension, 0.0},
                                     {p.set_tension, 2.0 * p.max_take_up_rate}};
  for (std::size_t k = 0; k < frames.size(); ++k) {
    in.time_s = 0.01 * static_cast<double>(k);
    in.tension_root_N = frames[k].tension_N;
    in.push_in_rate_mps = frames[k].push_in_mps;
    StepHoseReel(p, reel, in, 0.01, out, reel_events);
    const HoseSlackOutcome o = MonitorHoseSlack(p, monitor, in, monitor_events);
    EXPECT_EQ(o.slack, out.slack) << k;
    EXPECT_EQ(o.whip_warning, out.whip_warning) << k;
  }
  ASSERT_EQ(monitor_events.count, 2);                      // one per slack episode
  EXPECT_EQ(monitor_events.events[1].time_s, 0.01 * 3.0);  // the fourth frame's start
  EXPECT_EQ(monitor_events.events[1].closure_speed_mps, 2.0 * p.max_take_up_rate);
  EXPECT_EQ(monitor_events.events[1].receiver_id, 3u);
  EXPECT_EQ(monitor.peak_tension, p.set_tension);
  EXPECT_EQ(monitor.length, p.max_length);  // the monitor never moves the reel
}

TEST(HoseReel, ItsInstantaneousRateSolvesTheLawWithTheHosesResponse) {
  const HoseReelParams p;
  const double gain = 1.0 / (p.design_stiffness * p.response_time);
  const double mid = 0.5 * (p.min_length + p.max_length);
  // proportional inside the rate limits; with the hose's response a the solution of
  // L' = g (T_0 - a L' - T_s): the tension it leaves is T_s + (T_0 - T_s) / (1 + g a)
  const double t0 = p.set_tension - 20.0;
  EXPECT_NEAR(HoseReelRate(p, mid, t0, 0.0), gain * (t0 - p.set_tension), kEps);
  constexpr double kResponse = 700.0;  // [N s/m], the reference hose's root at l_r = l0
  const double rate = HoseReelRate(p, mid, t0, kResponse);
  EXPECT_NEAR(rate, gain * (t0 - kResponse * rate - p.set_tension), 1e3 * kEps);
  // limited, and stopped towards a stop only
  EXPECT_EQ(HoseReelRate(p, mid, 0.0, 0.0), -p.max_take_up_rate);
  EXPECT_EQ(HoseReelRate(p, mid, 1e4, 0.0), p.max_pay_out_rate);
  EXPECT_EQ(HoseReelRate(p, p.max_length, 1e4, 0.0), 0.0);
  EXPECT_EQ(HoseReelRate(p, p.max_length, 0.0, 0.0), -p.max_take_up_rate);
  EXPECT_EQ(HoseReelRate(p, p.min_length, 0.0, 0.0), 0.0);
  EXPECT_EQ(HoseReelRate(p, p.min_length, 1e4, 0.0), p.max_pay_out_rate);
  EXPECT_EQ(HoseReelRate(p, mid, std::numeric_limits<double>::quiet_NaN(), 0.0), 0.0);
}

TEST(HoseReel, BadInputIsRejectedAndChangesNothing) {
  const HoseReelParams p;
  HoseReelState s = HoseReelAtTrail(p);
  DockingEventBuffer events;
  HoseReelOutputs out;
  HoseReelInputs in;
  in.tension_root_N = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(StepHoseReel(p, s, in, 0.01, out, events), HoseReelStatus::kBadInput);
  in.tension_root_N = 100.0;
  in.tension_stiffness_N_per_m = -1.0;
  EXPECT_EQ(StepHoseReel(p, s, in, 0.01, out, events), HoseReelStatus::kBadInput);
  in.tension_stiffness_N_per_m = 1.0;
  EXPECT_EQ(StepHoseReel(p, s, in, 0.0, out, events), HoseReelStatus::kBadInput);
  EXPECT_EQ(s.length, p.max_length);
}

TEST(HoseReel, ChecksRejectEachBadValue) {
  EXPECT_STREQ(CheckHoseReelParams({}), "");
  HoseReelParams p;
  p.min_length = p.max_length;
  EXPECT_STRNE(CheckHoseReelParams(p), "");
  p = {};
  p.slack_tension = p.rearm_tension;
  EXPECT_STRNE(CheckHoseReelParams(p), "");
  p = {};
  p.rearm_tension = 2.0 * p.set_tension;
  EXPECT_STRNE(CheckHoseReelParams(p), "");
  p = {};
  p.response_time = 0.0;
  EXPECT_STRNE(CheckHoseReelParams(p), "");
}

TEST(HoseReel, StepAllocatesNothing) {
  const HoseReelParams p;
  HoseReelState s = HoseReelAtTrail(p);
  DockingEventBuffer events;
  HoseReelOutputs out;
  HoseReelInputs in;
  in.coupled = true;
  in.tension_stiffness_N_per_m = p.design_stiffness;
  const test::AllocationCounter counter;
  for (int f = 0; f < 100; ++f) {
    in.tension_root_N = (f % 7) * 300.0;
    in.push_in_rate_mps = (f % 5) * 0.7;
    StepHoseReel(p, s, in, 0.01, out, events);
    events.Clear();
  }
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace aar
