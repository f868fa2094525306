#include "node/loop/node_loop.hpp"

#include <chrono>
#include <limits>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace aar::node {
namespace {

// A simulator that records what the loop hands it (the loop's contract is about its inputs);
// its outputs count frames and time so that the records can be matched to the steps.
class InputRecordingSimulator final : public HoseSimulator {
 public:
  /// `block_every` > 0: every so many steps sleep briefly (a step that blocks).
  explicit InputRecordingSimulator(double dt, int block_every = 0)
      : dt_(dt), block_every_(block_every) {
    inputs_.reserve(4096);
  }
  SimStatus Step(const SimInputs& in) noexcept override {
    if (inputs_.size() < inputs_.capacity()) inputs_.push_back(in);
    if (block_every_ > 0 && (out_.frame + 1) % static_cast<std::uint64_t>(block_every_) == 0) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    ++out_.frame;
    out_.sim_time_s = static_cast<double>(out_.frame) * dt_;
    return SimStatus::kOk;
  }
  const SimOutputs& outputs() const noexcept override { return out_; }
  double dt() const noexcept override { return dt_; }
  void Reset() override { out_ = SimOutputs{}; }
  void ShapeA(int, Vec3*) const override {}
  const char* name() const noexcept override { return "recording"; }
  const std::vector<SimInputs>& inputs() const { return inputs_; }

 private:
  double dt_;
  int block_every_;
  SimOutputs out_;
  std::vector<SimInputs> inputs_;
};

constexpr double kRate = 100.0;  // [Hz]
constexpr double kDt = 1.0 / kRate;
// the loop waits for the frame's samples in lock-step; the test waits for the loop's records
constexpr auto kWaitLimit = std::chrono::seconds(20);

Config LockstepConfig() {
  Config c;
  c.node.rate_hz = kRate;
  c.node.publish_rate_hz = kRate;
  c.node.timing = TimingMode::kLockstep;
  c.node.input_timeout_s = 0.5;
  c.node.freeze_after_s = 1.0;
  c.node.tanker_id = 1;
  c.node.receiver_ids = {2};
  return c;
}

AircraftSample Tanker(double t) {
  AircraftSample s;
  s.id = 1;
  s.role = AircraftRole::kTanker;
  s.sim_time_s = t;
  s.sequence = static_cast<std::uint64_t>(std::llround(t * kRate)) + 1;
  s.p_WB = Vec3(110.0 * t + 0.1, 0.3, -3048.0);
  s.v_WB = Vec3(110.0, 0.0, 0.0);
  s.a_WB = Vec3(0.0, 0.01, 0.0);
  s.q_WB = Quat(Eigen::AngleAxisd(0.05, Vec3::UnitY()));
  s.w_WB_B = Vec3(0.0, 0.001, 0.0);
  s.true_airspeed_mps = 110.0;
  s.alpha_rad = 0.05;
  s.pressure_altitude_m = 3048.0;
  return s;
}

// Runs the loop over `ticks` frame times, with the tanker samples `samples` queued up front.
struct LockstepRun {
  std::vector<HoseStateRecord> records;
  std::vector<SimInputs> inputs;
  std::uint64_t blocked_frames = 0;
};

LockstepRun RunLockstep(const std::vector<double>& ticks,
                        const std::vector<std::pair<std::size_t, AircraftSample>>& samples,
                        int block_every = 0) {
  const Config config = LockstepConfig();
  InputRecordingSimulator sim(kDt, block_every);
  auto queues = std::make_unique<LoopQueues>();
  FixedSimulatorHost host(sim);
  NodeLoop loop(config, host, *queues);
  std::atomic<bool> stop{false};
  std::thread thread([&] { loop.Run(stop); });
  LockstepRun run;
  std::size_t next_sample = 0;
  for (std::size_t k = 0; k < ticks.size(); ++k) {
    // the samples that the host sends before tick k
    while (next_sample < samples.size() && samples[next_sample].first == k) {
      EXPECT_TRUE(queues->inputs.TryPush(samples[next_sample].second));
      ++next_sample;
    }
    EXPECT_TRUE(queues->ticks.TryPush(TickRecord{k, ticks[k]}));
    sem_post(&queues->tick_posted);
    // one record per frame: wait for it (the loop steps once per tick)
    const auto deadline = std::chrono::steady_clock::now() + kWaitLimit;
    HoseStateRecord r;
    while (!queues->states.TryPop(r) && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
    run.records.push_back(r);
  }
  stop.store(true);
  thread.join();
  run.inputs = sim.inputs();
  run.blocked_frames = loop.counters().blocked_frames.load();
  return run;
}

TEST(NodeLoop, LockstepHandsTheSimulatorExactlyTheSamplesTakenAtTheFrameTimes) {
  std::vector<double> ticks;
  std::vector<std::pair<std::size_t, AircraftSample>> samples;
  for (std::size_t k = 0; k < 50; ++k) {
    ticks.push_back(static_cast<double>(k) * kDt);
    samples.emplace_back(k, Tanker(ticks.back()));
  }
  const LockstepRun run = RunLockstep(ticks, samples);
  ASSERT_EQ(run.inputs.size(), ticks.size());
  for (std::size_t k = 0; k < ticks.size(); ++k) {
    const AircraftSample& s = samples[k].second;
    const SimInputs& in = run.inputs[k];
    // bit for bit: no extrapolation at dt = 0, no renormalisation of a unit quaternion
    EXPECT_EQ(in.tanker.p_WB, s.p_WB) << k;
    EXPECT_EQ(in.tanker.v_WB, s.v_WB) << k;
    EXPECT_EQ(in.tanker.a_WB, s.a_WB) << k;
    EXPECT_EQ(in.tanker.q_WB.coeffs(), s.q_WB.coeffs()) << k;
    EXPECT_EQ(in.tanker.w_WB_B, s.w_WB_B) << k;
    EXPECT_FALSE(in.receiver_present);
    EXPECT_FALSE(in.freeze);
    EXPECT_EQ(run.records[k].frame, k + 1);
    EXPECT_EQ(run.records[k].status, NodeStatus::kRunning);
    EXPECT_EQ(run.records[k].tanker.sequence, s.sequence);
  }
}

TEST(NodeLoop, CountsTheFramesDuringWhoseWorkTheLoopThreadBlocked) {
  // a step that sleeps is a voluntary context switch of the loop thread: exactly those frames
  // are counted, and a step that never sleeps is never counted
  constexpr int kBlockEvery = 10;
  constexpr std::size_t kFrames = 50;
  std::vector<double> ticks;
  std::vector<std::pair<std::size_t, AircraftSample>> samples;
  for (std::size_t k = 0; k < kFrames; ++k) {
    ticks.push_back(static_cast<double>(k) * kDt);
    samples.emplace_back(k, Tanker(ticks.back()));
  }
  EXPECT_EQ(RunLockstep(ticks, samples).blocked_frames, 0u);
  EXPECT_EQ(RunLockstep(ticks, samples, kBlockEvery).blocked_frames, kFrames / kBlockEvery);
}

TEST(NodeLoop, LockstepDeadReckonsASampleOlderThanTheFrame) {
  // one sample at t = 0, ticks up to 0.1 s (within the 0.5 s timeout): RVW dead reckoning
  std::vector<double> ticks;
  for (int k = 0; k < 11; ++k) ticks.push_back(k * kDt);
  const AircraftSample s = Tanker(0.0);
  const LockstepRun run = RunLockstep(ticks, {{0, s}});
  ASSERT_EQ(run.inputs.size(), ticks.size());
  for (std::size_t k = 1; k < ticks.size(); ++k) {
    const AircraftSample e = Extrapolate(s, ticks[k]);
    EXPECT_EQ(run.inputs[k].tanker.p_WB, e.p_WB) << k;
    EXPECT_EQ(run.records[k].status, NodeStatus::kRunning);
  }
}

TEST(NodeLoop, StaleInputHoldsThenFreezesAndRecoversWhenFreshDataReturns) {
  // samples every frame for 0.2 s, nothing until 2.0 s, then samples again
  std::vector<double> ticks;
  std::vector<std::pair<std::size_t, AircraftSample>> samples;
  for (std::size_t k = 0; k <= 250; ++k) {
    const double t = static_cast<double>(k) * kDt;
    ticks.push_back(t);
    if (k <= 20 || k >= 200) samples.emplace_back(k, Tanker(t));
  }
  const LockstepRun run = RunLockstep(ticks, samples);
  ASSERT_EQ(run.records.size(), ticks.size());
  std::size_t last_running = 0;  // the last frame dead-reckoned from the sample of frame 20
  for (std::size_t k = 0; k < 200; ++k) {
    if (ticks[k] - ticks[std::min<std::size_t>(k, 20)] <= 0.5) last_running = k;
  }
  ASSERT_GT(last_running, 20u);
  const SimInputs& held = run.inputs[last_running];
  for (std::size_t k = 0; k < ticks.size(); ++k) {
    const double age = k <= 20 ? 0.0 : (k < 200 ? ticks[k] - ticks[20] : 0.0);
    const NodeStatus expected = age <= 0.5   ? NodeStatus::kRunning
                                : age <= 1.0 ? NodeStatus::kHold
                                             : NodeStatus::kFrozen;
    EXPECT_EQ(run.records[k].status, expected) << "frame " << k << " age " << age;
    EXPECT_EQ(run.inputs[k].freeze, expected == NodeStatus::kFrozen) << k;
    if (expected != NodeStatus::kRunning) {
      // held: the inputs of the last running frame, not extrapolated further
      EXPECT_EQ(run.inputs[k].tanker.p_WB, held.tanker.p_WB) << k;
      EXPECT_EQ(run.records[k].tanker.sequence, run.records[20].tanker.sequence) << k;
    }
  }
  // recovery: the first fresh sample is used as is
  EXPECT_EQ(run.inputs[200].tanker.p_WB, Tanker(ticks[200]).p_WB);
}

TEST(NodeLoop, RejectsUnknownAndBadSamplesWithoutUsingThem) {
  std::vector<double> ticks = {0.0, kDt, 2 * kDt};
  AircraftSample unknown = Tanker(kDt);
  unknown.id = 77;
  unknown.p_WB.x() = 1e6;
  AircraftSample nan = Tanker(kDt);
  nan.p_WB.x() = std::numeric_limits<double>::quiet_NaN();
  const LockstepRun run = RunLockstep(
      ticks, {{0, Tanker(0.0)}, {1, unknown}, {1, nan}, {1, Tanker(kDt)}, {2, Tanker(2 * kDt)}});
  ASSERT_EQ(run.inputs.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(run.inputs[k].tanker.p_WB, Tanker(ticks[k]).p_WB) << k;
    EXPECT_TRUE(run.inputs[k].tanker.p_WB.allFinite());
  }
}

TEST(NodeLoop, ReportsWaitingUntilTheFirstTankerSampleThenRunning) {
  const Config config = LockstepConfig();
  InputRecordingSimulator sim(kDt);
  auto queues = std::make_unique<LoopQueues>();
  FixedSimulatorHost host(sim);
  NodeLoop loop(config, host, *queues);
  std::atomic<bool> stop{false};
  std::thread thread([&] { loop.Run(stop); });
  // NodeHealth comes at 1 Hz whether or not the host ticks
  auto next_health = [&] {
    const auto deadline = std::chrono::steady_clock::now() + kWaitLimit;
    HealthRecord h;
    h.frames = std::numeric_limits<std::uint64_t>::max();
    while (!queues->health.TryPop(h) && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return h;
  };
  const HealthRecord before = next_health();
  EXPECT_EQ(before.status, NodeStatus::kWaiting);
  EXPECT_EQ(before.frames, 0u);
  EXPECT_LT(before.tanker_input_age_s, 0.0);  // no tanker sample: age -1
  EXPECT_TRUE(queues->inputs.TryPush(Tanker(0.0)));
  EXPECT_TRUE(queues->ticks.TryPush(TickRecord{0, 0.0}));
  sem_post(&queues->tick_posted);
  const HealthRecord after = next_health();
  stop.store(true);
  thread.join();
  EXPECT_EQ(after.status, NodeStatus::kRunning);
  EXPECT_EQ(after.frames, 1u);
}

}  // namespace
}  // namespace aar::node
