#include "node/loop/node_loop.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace aar::node {
namespace {

// A simulator that records what the loop hands it (the loop's contract is about its inputs);
// its outputs count frames and time so that the records can be matched to the steps.
class InputRecordingSimulator final : public RealTimeSimulator {
 public:
  /// `block_every` > 0: every so many steps sleep briefly (a step that blocks).
  explicit InputRecordingSimulator(double dt, int block_every = 0)
      : dt_(dt), block_every_(block_every) {
    // touched here, not in Step: a first touch inside the step is a page fault, which blocks
    // (a voluntary context switch) whenever another thread of the process holds the mmap lock
    inputs_.resize(kCapacity);
    inputs_.clear();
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
  static constexpr std::size_t kCapacity = 4096;
  std::vector<SimInputs> inputs_;
};

constexpr double kRate = 100.0;  // [Hz]
constexpr double kDt = 1.0 / kRate;
// the loop waits for the frame's samples in lock-step; the test waits for the loop's records
constexpr auto kWaitLimit = std::chrono::seconds(20);

/// The loop's HoseState records as they come, until `count` are in or kWaitLimit has passed.
std::vector<HoseStateRecord> PopRecords(LoopQueues& queues, std::size_t count) {
  std::vector<HoseStateRecord> records;
  const auto deadline = std::chrono::steady_clock::now() + kWaitLimit;
  while (records.size() < count && std::chrono::steady_clock::now() < deadline) {
    HoseStateRecord r;
    if (queues.states.TryPop(r)) {
      records.push_back(r);
    } else {
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
  }
  return records;
}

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
  std::uint64_t fault_recoveries = 0;
  std::uint64_t commands_accepted = 0;
  std::uint64_t commands_rejected = 0;
};

// Runs the loop around `host` over `ticks`, with `samples` and `controls` queued before the
// tick of their index.
LockstepRun RunLockstepOn(SimulatorHost& host, const std::vector<double>& ticks,
                          const std::vector<std::pair<std::size_t, AircraftSample>>& samples,
                          const std::vector<std::pair<std::size_t, ControlRecord>>& controls = {},
                          const Config& config = LockstepConfig()) {
  auto queues = std::make_unique<LoopQueues>();
  NodeLoop loop(config, host, *queues);
  std::atomic<bool> stop{false};
  LockstepRun run;
  // reserved before the loop runs: growing it maps and unmaps memory, which takes the process's
  // mmap lock, and the loop thread's page faults would block on it (counted as blocked frames)
  run.records.reserve(ticks.size());
  std::thread thread([&] { loop.Run(stop); });
  std::size_t next_sample = 0;
  std::size_t next_control = 0;
  for (std::size_t k = 0; k < ticks.size(); ++k) {
    // the samples that the host sends before tick k
    while (next_sample < samples.size() && samples[next_sample].first == k) {
      EXPECT_TRUE(queues->PushInput(samples[next_sample].second, true));
      ++next_sample;
    }
    while (next_control < controls.size() && controls[next_control].first == k) {
      EXPECT_TRUE(queues->controls.TryPush(controls[next_control].second));
      ++next_control;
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
  run.blocked_frames = loop.counters().blocked_frames.load();
  run.fault_recoveries = loop.counters().fault_recoveries.load();
  run.commands_accepted = loop.counters().commands_accepted.load();
  run.commands_rejected = loop.counters().commands_rejected.load();
  return run;
}

LockstepRun RunLockstep(const std::vector<double>& ticks,
                        const std::vector<std::pair<std::size_t, AircraftSample>>& samples,
                        int block_every = 0, const Config& config = LockstepConfig()) {
  InputRecordingSimulator sim(kDt, block_every);
  FixedSimulatorHost host(sim);
  LockstepRun run = RunLockstepOn(host, ticks, samples, {}, config);
  run.inputs = sim.inputs();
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

TEST(NodeLoop, EveryFreshReceiverReachesTheSimulatorTheNearestFirst) {
  // three tracked receivers 40, 25 and 60 m behind the tanker: the nearest (3) is the one whose
  // bow wave acts, the other two dock as well, in the order of node.receiver_ids
  Config config = LockstepConfig();
  config.node.receiver_ids = {2, 3, 4};
  const auto receiver = [](std::uint32_t id, double t, double behind_m) {
    AircraftSample s = Tanker(t);
    s.id = id;
    s.role = AircraftRole::kReceiver;
    s.p_WB.x() -= behind_m;
    return s;
  };
  std::vector<double> ticks;
  std::vector<std::pair<std::size_t, AircraftSample>> samples;
  for (std::size_t k = 0; k < 20; ++k) {
    ticks.push_back(static_cast<double>(k) * kDt);
    samples.emplace_back(k, Tanker(ticks.back()));
    samples.emplace_back(k, receiver(2, ticks.back(), 40.0));
    samples.emplace_back(k, receiver(3, ticks.back(), 25.0));
    samples.emplace_back(k, receiver(4, ticks.back(), 60.0));
  }
  const LockstepRun run = RunLockstep(ticks, samples, 0, config);
  ASSERT_EQ(run.inputs.size(), ticks.size());
  for (std::size_t k = 0; k < ticks.size(); ++k) {
    const SimInputs& in = run.inputs[k];
    ASSERT_TRUE(in.receiver_present) << k;
    EXPECT_EQ(in.receiver_id, 3u) << k;
    EXPECT_EQ(in.receiver.p_WB, receiver(3, ticks[k], 25.0).p_WB) << k;
    ASSERT_EQ(in.other_receiver_count, 2) << k;
    EXPECT_EQ(in.other_receivers[0].id, 2u) << k;
    EXPECT_EQ(in.other_receivers[0].kinematics.p_WB, receiver(2, ticks[k], 40.0).p_WB) << k;
    EXPECT_EQ(in.other_receivers[1].id, 4u) << k;
    EXPECT_EQ(in.other_receivers[1].kinematics.p_WB, receiver(4, ticks[k], 60.0).p_WB) << k;
  }
}

/// The simulator inputs of the first frame of a free-running loop given the tanker sample and
/// the receiver sample `receiver`, queued before the loop starts.
SimInputs FirstFreeRunningInputs(const AircraftSample& tanker, const AircraftSample& receiver) {
  Config config = LockstepConfig();
  config.node.timing = TimingMode::kFree;
  // the samples stay fresh through any stall of the machine before the first frame
  config.node.input_timeout_s = 30.0;
  config.node.freeze_after_s = 60.0;
  InputRecordingSimulator sim(kDt);
  FixedSimulatorHost host(sim);
  auto queues = std::make_unique<LoopQueues>();
  NodeLoop loop(config, host, *queues);
  EXPECT_TRUE(queues->PushInput(tanker, false));
  EXPECT_TRUE(queues->PushInput(receiver, false));
  std::atomic<bool> stop{false};
  std::thread thread([&] { loop.Run(stop); });
  const auto deadline = std::chrono::steady_clock::now() + kWaitLimit;
  HoseStateRecord r;
  while (!queues->states.TryPop(r) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  stop.store(true);
  thread.join();
  EXPECT_FALSE(sim.inputs().empty());
  return sim.inputs().empty() ? SimInputs{} : sim.inputs().front();
}

TEST(NodeLoop, FreeRunningDeadReckonsTheReceiverToTheTankersInstant) {
  // the host's tanker and receiver samples of one instant, the receiver's delivered 8 ms after
  // the tanker's: each dead-reckoned by its own arrival, the receiver would be 110 m/s x 8 ms =
  // 0.88 m behind its place relative to the tanker; tied to the tanker's instant it keeps it
  constexpr double kRelative = 1e-9;  // round-off on positions of 3e3 m [m]
  constexpr std::int64_t kLater_ns = 8'000'000;
  const std::int64_t now = MonotonicNowNs();
  AircraftSample tanker = Tanker(0.0);
  tanker.received_ns = now - 20'000'000;
  AircraftSample receiver = Tanker(0.0);
  receiver.id = 2;
  receiver.role = AircraftRole::kReceiver;
  receiver.p_WB += Vec3(-30.0, 0.5, 5.0);
  receiver.received_ns = tanker.received_ns + kLater_ns;
  const SimInputs tied = FirstFreeRunningInputs(tanker, receiver);
  ASSERT_TRUE(tied.receiver_present);
  EXPECT_GT(tied.tanker.p_WB.x() - tanker.p_WB.x(), 110.0 * 0.02);  // reckoned >= 20 ms
  EXPECT_LT(((tied.receiver.p_WB - tied.tanker.p_WB) - (receiver.p_WB - tanker.p_WB)).norm(),
            kRelative);
  // a receiver whose host time is another clock's (100 s apart) is reckoned by its arrival:
  // 8 ms less far than the tanker
  receiver.sim_time_s += 100.0;
  const SimInputs own = FirstFreeRunningInputs(tanker, receiver);
  ASSERT_TRUE(own.receiver_present);
  const double tanker_dt = (own.tanker.p_WB.x() - tanker.p_WB.x()) / tanker.v_WB.x();
  const double receiver_dt = (own.receiver.p_WB.x() - receiver.p_WB.x()) / receiver.v_WB.x();
  EXPECT_NEAR(tanker_dt - receiver_dt, 1e-9 * static_cast<double>(kLater_ns), 1e-9);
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
  // a warm-up run first: the first call of each code page faults it in from the executable,
  // and that fault sleeps on the page's lock while another test process of the same executable
  // (ctest runs two) reads the same page in
  (void)RunLockstep(ticks, samples);
  EXPECT_EQ(RunLockstep(ticks, samples).blocked_frames, 0u);
  EXPECT_EQ(RunLockstep(ticks, samples, kBlockEvery).blocked_frames, kFrames / kBlockEvery);
}

TEST(NodeLoop, LockstepDeadReckonsASampleOlderThanTheFrame) {
  // one sample at t = 0, ticks up to 0.1 s (within the 0.5 s timeout): RVW dead reckoning
  std::vector<double> ticks(11);
  for (std::size_t k = 0; k < ticks.size(); ++k) ticks[k] = static_cast<double>(k) * kDt;
  const AircraftSample s = Tanker(0.0);
  const LockstepRun run = RunLockstep(ticks, {{0, s}});
  ASSERT_EQ(run.inputs.size(), ticks.size());
  for (std::size_t k = 1; k < ticks.size(); ++k) {
    const AircraftSample e = Extrapolate(s, ticks[k]);
    EXPECT_EQ(run.inputs[k].tanker.p_WB, e.p_WB) << k;
    EXPECT_EQ(run.records[k].status, NodeStatus::kRunning);
  }
}

TEST(NodeLoop, LockstepSleepsUntilASampleThatComesAfterItsTickAndUsesIt) {
  // frame 0 normal; frame 1's tick first, its sample later (another topic, another reader
  // thread): the loop must wake on the sample and step with it, not dead-reckon frame 0's.
  // The loop waits at most 50 ms for a frame's samples (node_loop.cpp), so an attempt in which
  // this thread itself took longer than kConclusive from the tick to the late sample (a stall
  // of a loaded machine) proves nothing and is run again, up to kAttempts times.
  constexpr auto kLate = std::chrono::milliseconds(5);  // asleep by then, well inside the wait
  constexpr auto kConclusive = std::chrono::milliseconds(40);
  constexpr int kAttempts = 5;
  const Config config = LockstepConfig();
  int conclusive = 0;
  for (int attempt = 0; attempt < kAttempts && conclusive == 0; ++attempt) {
    InputRecordingSimulator sim(kDt);
    FixedSimulatorHost host(sim);
    auto queues = std::make_unique<LoopQueues>();
    NodeLoop loop(config, host, *queues);
    std::atomic<bool> stop{false};
    std::thread thread([&] { loop.Run(stop); });
    ASSERT_TRUE(queues->PushInput(Tanker(0.0), true));
    ASSERT_TRUE(queues->ticks.TryPush(TickRecord{0, 0.0}));
    sem_post(&queues->tick_posted);
    ASSERT_TRUE(queues->ticks.TryPush(TickRecord{1, kDt}));
    const auto tick_posted = std::chrono::steady_clock::now();
    sem_post(&queues->tick_posted);
    std::this_thread::sleep_for(kLate);
    const AircraftSample late = Tanker(kDt);
    ASSERT_TRUE(queues->PushInput(late, true));
    const bool in_time = std::chrono::steady_clock::now() - tick_posted < kConclusive;
    const std::vector<HoseStateRecord> records = PopRecords(*queues, 2);
    stop.store(true);
    thread.join();
    ASSERT_EQ(records.size(), 2u);
    ASSERT_EQ(sim.inputs().size(), 2u);
    if (!in_time) continue;
    ++conclusive;
    EXPECT_EQ(sim.inputs()[1].tanker.p_WB, late.p_WB);  // the sample itself, bit for bit
    EXPECT_EQ(records[1].tanker.sequence, late.sequence);
  }
  EXPECT_EQ(conclusive, 1) << "every attempt was stalled past the loop's wait";
}

TEST(NodeLoop, PushInputPostsOnlyWhenAskedAndCountsARefusedSample) {
  auto queues = std::make_unique<LoopQueues>();
  ASSERT_TRUE(queues->PushInput(Tanker(0.0), false));
  EXPECT_NE(sem_trywait(&queues->input_posted), 0);  // free-running: no post
  ASSERT_TRUE(queues->PushInput(Tanker(kDt), true));
  EXPECT_EQ(sem_trywait(&queues->input_posted), 0);
  std::size_t queued = 2;
  while (queues->PushInput(Tanker(0.0), false)) ++queued;
  EXPECT_EQ(queued, kInputRingCapacity);
  EXPECT_EQ(queues->inputs_dropped.load(), 1u);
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

// A simulator that faults from a step with a tanker airspeed below kFaultBelow_mps on, and stays
// faulted (whatever its inputs) until reset: a model driven out of its range.
constexpr double kFaultBelow_mps = 50.0;

class LatchingFaultHost final : public SimulatorHost {
 public:
  class Sim final : public RealTimeSimulator {
   public:
    SimStatus Step(const SimInputs& in) noexcept override {
      if (in.tanker.true_airspeed_mps < kFaultBelow_mps) faulted = true;
      ++out_.frame;
      out_.sim_time_s = static_cast<double>(out_.frame) * kDt;
      return faulted ? SimStatus::kOutOfRange : SimStatus::kOk;
    }
    const SimOutputs& outputs() const noexcept override { return out_; }
    double dt() const noexcept override { return kDt; }
    void Reset() override { faulted = false; }
    void ShapeA(int, Vec3*) const override {}
    const char* name() const noexcept override { return "latching fault"; }
    bool faulted = false;

   private:
    SimOutputs out_;
  };

  RealTimeSimulator& active() noexcept override { return sim_; }
  void AfterStep(SimStatus) noexcept override {
    if (queued_ && --frames_to_outcome_ == 0) {
      queued_ = false;
      outcome_ready_ = true;
    }
  }
  CommandOutcome ResetToSteady() noexcept override {
    sim_.faulted = false;
    ++resets;
    return CommandOutcome::kDone;
  }
  CommandOutcome SetHoseLength(double) noexcept override { return CommandOutcome::kRejected; }
  // a parameter load whose build ends refused three frames later
  CommandOutcome LoadParameters(const char*, std::size_t) noexcept override {
    queued_ = true;
    frames_to_outcome_ = 3;
    return CommandOutcome::kQueued;
  }
  bool TakeQueuedOutcome(bool& accepted) noexcept override {
    if (!outcome_ready_) return false;
    outcome_ready_ = false;
    accepted = false;
    return true;
  }
  int resets = 0;

 private:
  Sim sim_;
  bool queued_ = false;
  bool outcome_ready_ = false;
  int frames_to_outcome_ = 0;
};

TEST(NodeLoop, ALastingFaultWithGoodInputsResetsToSteadyAndIsReportedAsAFault) {
  // 0.5 s of good flight, 0.25 s of an airspeed that drives the model out of its range (still
  // inside the input envelope), then good flight again
  constexpr double kLowAirspeed_mps = 30.0;
  constexpr std::size_t kLowFrom = 50, kLowTo = 75, kFrames = 120;
  std::vector<double> ticks;
  std::vector<std::pair<std::size_t, AircraftSample>> samples;
  for (std::size_t k = 0; k < kFrames; ++k) {
    ticks.push_back(static_cast<double>(k) * kDt);
    AircraftSample s = Tanker(ticks.back());
    if (k >= kLowFrom && k < kLowTo) s.true_airspeed_mps = kLowAirspeed_mps;
    samples.emplace_back(k, s);
  }
  LatchingFaultHost host;
  const LockstepRun run = RunLockstepOn(host, ticks, samples);
  ASSERT_EQ(run.records.size(), ticks.size());
  // the rule: every kFaultRecovery_s of consecutive faulted frames (fresh inputs) ends in a reset
  const auto recovery = static_cast<std::size_t>(std::llround(kFaultRecovery_s / kDt));
  bool latched = false;
  std::size_t faulted_run = 0;
  int expected_resets = 0;
  for (std::size_t k = 0; k < ticks.size(); ++k) {
    if (k >= kLowFrom && k < kLowTo) latched = true;
    EXPECT_EQ(run.records[k].status, latched ? NodeStatus::kFault : NodeStatus::kRunning) << k;
    if (latched && ++faulted_run == recovery) {
      latched = false;
      faulted_run = 0;
      ++expected_resets;
    }
  }
  EXPECT_GE(expected_resets, 2);
  EXPECT_EQ(host.resets, expected_resets);
  EXPECT_EQ(run.fault_recoveries, static_cast<std::uint64_t>(expected_resets));
  EXPECT_EQ(run.records.back().status, NodeStatus::kRunning) << "recovered for good";
}

TEST(NodeLoop, AQueuedCommandCountsWhenItsOutcomeIsKnown) {
  std::vector<double> ticks;
  std::vector<std::pair<std::size_t, AircraftSample>> samples;
  for (std::size_t k = 0; k < 20; ++k) {
    ticks.push_back(static_cast<double>(k) * kDt);
    samples.emplace_back(k, Tanker(ticks.back()));
  }
  ControlRecord load;
  load.command = ControlCommand::kLoadParameters;
  load.sequence = 7;
  ControlRecord reel;
  reel.command = ControlCommand::kSetHoseExtension;
  reel.sequence = 8;
  LatchingFaultHost host;
  const LockstepRun run = RunLockstepOn(host, ticks, samples, {{2, load}, {15, reel}});
  EXPECT_EQ(run.commands_accepted, 0u);
  EXPECT_EQ(run.commands_rejected, 2u);  // the refused build, and the refused reel
}

TEST(NodeLoop, AbsurdFrameTicksAreIgnoredAndCannotLockOutTheHost) {
  const Config config = LockstepConfig();
  InputRecordingSimulator sim(kDt);
  FixedSimulatorHost host(sim);
  auto queues = std::make_unique<LoopQueues>();
  NodeLoop loop(config, host, *queues);
  std::atomic<bool> stop{false};
  std::thread thread([&] { loop.Run(stop); });
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // good, then NaN, behind, absurdly far, a jump past kMaxTickStep_s, then good again
  const std::vector<double> ticks = {0.0, nan, -5.0, 1e300, kMaxTickStep_s + 1.0, kDt, 2 * kDt};
  constexpr std::uint64_t kIgnored = 4;
  for (std::size_t k = 0; k < ticks.size(); ++k) {
    if (std::isfinite(ticks[k]) && std::abs(ticks[k]) < 1.0) {
      ASSERT_TRUE(queues->PushInput(Tanker(ticks[k]), true));
    }
    ASSERT_TRUE(queues->ticks.TryPush(TickRecord{k, ticks[k]}));
    sem_post(&queues->tick_posted);
  }
  const std::vector<HoseStateRecord> records = PopRecords(*queues, ticks.size() - kIgnored);
  stop.store(true);
  thread.join();
  ASSERT_EQ(records.size(), ticks.size() - kIgnored);
  EXPECT_EQ(loop.counters().ticks_ignored.load(), kIgnored);
  for (std::size_t k = 0; k < records.size(); ++k) {
    EXPECT_EQ(records[k].status, NodeStatus::kRunning) << k;
    EXPECT_EQ(records[k].outputs.frame, k + 1);
  }
  ASSERT_EQ(sim.inputs().size(), records.size());
  EXPECT_EQ(sim.inputs().back().tanker.p_WB, Tanker(2 * kDt).p_WB);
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
  EXPECT_TRUE(queues->PushInput(Tanker(0.0), true));
  EXPECT_TRUE(queues->ticks.TryPush(TickRecord{0, 0.0}));
  sem_post(&queues->tick_posted);
  const HealthRecord after = next_health();
  stop.store(true);
  thread.join();
  EXPECT_EQ(after.status, NodeStatus::kRunning);
  EXPECT_EQ(after.frames, 1u);
}

TEST(NodeLoop, ADockingEventIsPublishedWithTheSimulatorsKindForceAndPlaceInW) {
  // every kind keeps its own meaning (a breakaway is not a disconnect), the force and closure
  // speed are the simulator's, the coupling point is p_WH + R_WA p_A: exact for a quarter turn
  SimOutputs out;
  out.p_WH = Vec3(100.0, -20.0, -3000.0);
  out.q_WA = Quat(Eigen::AngleAxisd(0.5 * std::numbers::pi, Vec3::UnitZ()));
  DockingEvent event;
  event.time_s = 12.5;
  event.receiver_id = 2;
  event.closure_speed_mps = -0.4;
  event.force_N = 7538.0;
  event.p_coupling_A = Vec3(-28.0, 0.5, 10.0);
  const std::pair<DockingEventKind, CouplingEventKind> kinds[] = {
      {DockingEventKind::kContact, CouplingEventKind::kContact},
      {DockingEventKind::kCapture, CouplingEventKind::kCapture},
      {DockingEventKind::kDisconnect, CouplingEventKind::kDisconnect},
      {DockingEventKind::kBreakaway, CouplingEventKind::kBreakaway},
      {DockingEventKind::kHoseWhipWarning, CouplingEventKind::kHoseWhipWarning}};
  for (const auto& [from, to] : kinds) {
    event.kind = from;
    const EventRecord e = EventRecordOf(event, out);
    EXPECT_EQ(e.kind, to);
    EXPECT_EQ(e.sim_time_s, 12.5);
    EXPECT_EQ(e.receiver_id, 2u);
    EXPECT_EQ(e.closure_speed_mps, -0.4);
    EXPECT_EQ(e.force_N, 7538.0);
    // a quarter turn about z takes A's (x, y) to W's (-y, x); rounding of cos(pi/2) ~ 6e-17
    // times 28 m, far under 1e-12 m
    constexpr double kRotationRounding_m = 1e-12;
    EXPECT_NEAR(e.p_WD.x(), 100.0 - 0.5, kRotationRounding_m);
    EXPECT_NEAR(e.p_WD.y(), -20.0 - 28.0, kRotationRounding_m);
    EXPECT_NEAR(e.p_WD.z(), -3000.0 + 10.0, kRotationRounding_m);
  }
}

}  // namespace
}  // namespace aar::node
