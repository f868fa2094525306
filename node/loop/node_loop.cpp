#include "node/loop/node_loop.hpp"

#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <limits>

namespace aar::node {
namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;
constexpr double kUsPerNs = 1e-3;
constexpr std::int64_t kHealthPeriodNs = kNsPerS;          // NodeHealth at 1 Hz
constexpr std::int64_t kTickWaitNs = 100'000'000;          // re-check stop while waiting [ns]
constexpr std::int64_t kLockstepInputWaitNs = 50'000'000;  // wait for the frame's samples [ns]
// free-running: the tanker's and a receiver's host times are taken as one clock when their
// difference matches that of the arrivals to within this (transport jitter is milliseconds; two
// hosts' unrelated clocks differ by far more) [s]
constexpr double kSharedClockTolerance_s = 0.1;

// voluntary context switches of the calling thread so far: one more means it blocked
long VoluntarySwitches() noexcept {
  rusage usage{};
  getrusage(RUSAGE_THREAD, &usage);
  return usage.ru_nvcsw;
}

InputStamp StampOf(const AircraftSample& s) noexcept {
  return InputStamp{s.sequence, s.sim_time_s, s.source_time_ns};
}

timespec ClockIn(clockid_t clock, std::int64_t ns) noexcept {
  timespec ts{};
  clock_gettime(clock, &ts);
  const std::int64_t total = static_cast<std::int64_t>(ts.tv_nsec) + ns;
  ts.tv_sec += static_cast<time_t>(total / kNsPerS);
  ts.tv_nsec = static_cast<long>(total % kNsPerS);
  return ts;
}

timespec RealtimeIn(std::int64_t ns) noexcept { return ClockIn(CLOCK_REALTIME, ns); }

std::array<TrackedAircraft, kMaxTrackedAircraft> Tracked(const NodeConfig& n, int& count) {
  std::array<TrackedAircraft, kMaxTrackedAircraft> t{};
  count = 0;
  t[static_cast<std::size_t>(count++)] =
      TrackedAircraft{static_cast<std::uint32_t>(n.tanker_id), AircraftRole::kTanker};
  for (int id : n.receiver_ids) {
    if (count == kMaxTrackedAircraft) break;
    t[static_cast<std::size_t>(count++)] =
        TrackedAircraft{static_cast<std::uint32_t>(id), AircraftRole::kReceiver};
  }
  return t;
}

InputConditioner MakeConditioner(const NodeConfig& n) {
  int count = 0;
  const auto tracked = Tracked(n, count);
  InputLimits limits;
  limits.restart_silence_s = n.input_timeout_s;  // the node holds by then
  return InputConditioner(
      std::span<const TrackedAircraft>(tracked.data(), static_cast<std::size_t>(count)), limits);
}

}  // namespace

LoopQueues::LoopQueues() {
  sem_init(&tick_posted, 0, 0);
  sem_init(&input_posted, 0, 0);
  sem_init(&output_posted, 0, 0);
}

LoopQueues::~LoopQueues() {
  sem_destroy(&tick_posted);
  sem_destroy(&input_posted);
  sem_destroy(&output_posted);
}

bool LoopQueues::PushInput(const AircraftSample& sample, bool wake) noexcept {
  if (!inputs.TryPush(sample)) {
    inputs_dropped.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  if (wake) sem_post(&input_posted);
  return true;
}

NodeLoop::NodeLoop(const Config& config, SimulatorHost& host, LoopQueues& queues)
    : host_(host),
      queues_(queues),
      dt_s_(host.active().dt()),
      timing_(config.node.timing),
      publish_every_(
          static_cast<int>(std::lround(config.node.rate_hz / config.node.publish_rate_hz))),
      input_timeout_s_(config.node.input_timeout_s),
      freeze_after_s_(config.node.freeze_after_s),
      tanker_id_(static_cast<std::uint32_t>(config.node.tanker_id)),
      n_receivers_(static_cast<int>(config.node.receiver_ids.size())),
      conditioner_(MakeConditioner(config.node)),
      schedule_(static_cast<std::int64_t>(std::llround(dt_s_ * 1e9))) {
  for (int i = 0; i < n_receivers_; ++i) {
    receiver_ids_[static_cast<std::size_t>(i)] =
        static_cast<std::uint32_t>(config.node.receiver_ids[static_cast<std::size_t>(i)]);
  }
  if (publish_every_ < 1) publish_every_ = 1;
  fault_recovery_frames_ = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::llround(kFaultRecovery_s / dt_s_)));
}

void NodeLoop::Run(const std::atomic<bool>& stop) noexcept {
  const std::int64_t now = MonotonicNowNs();
  last_wake_ns_ = now;
  next_health_ns_ = now + kHealthPeriodNs;
  if (timing_ == TimingMode::kLockstep) {
    RunLockstep(stop);
  } else {
    RunFree(stop);
  }
}

void NodeLoop::RunFree(const std::atomic<bool>& stop) noexcept {
  schedule_.Start(MonotonicNowNs() + schedule_.period());
  while (!stop.load(std::memory_order_relaxed)) {
    const std::int64_t latency = SleepUntil(schedule_.deadline(), &stop);
    if (stop.load(std::memory_order_relaxed)) break;
    wakeup_.Record(latency);
    const std::int64_t woke = MonotonicNowNs();
    const long switches = VoluntarySwitches();
    if (observer_ != nullptr) observer_->BeginIteration();
    DrainInputs();
    DrainControls();
    Frame(std::numeric_limits<double>::quiet_NaN(), schedule_.deadline());
    if (VoluntarySwitches() != switches) {
      counters_.blocked_frames.fetch_add(1, std::memory_order_relaxed);
    }
    const std::int64_t done = MonotonicNowNs();
    const ScheduleDecision decision = schedule_.Advance(done);
    (void)decision;
    if (done - woke > schedule_.period()) {
      counters_.work_overruns.fetch_add(1, std::memory_order_relaxed);
    }
    counters_.overruns.store(schedule_.overruns(), std::memory_order_relaxed);
    counters_.skipped_slots.store(schedule_.skipped(), std::memory_order_relaxed);
    MaybeReportHealth(MonotonicNowNs());
    if (observer_ != nullptr) observer_->EndIteration();
  }
}

void NodeLoop::RunLockstep(const std::atomic<bool>& stop) noexcept {
  std::uint64_t overruns = 0;
  while (!stop.load(std::memory_order_relaxed)) {
    const timespec until = RealtimeIn(kTickWaitNs);
    if (sem_timedwait(&queues_.tick_posted, &until) != 0) {
      MaybeReportHealth(MonotonicNowNs());
      continue;
    }
    TickRecord tick;
    if (!queues_.ticks.TryPop(tick)) continue;
    if (!TickAcceptable(tick)) {
      counters_.ticks_ignored.fetch_add(1, std::memory_order_relaxed);
      continue;
    }
    last_tick_mono_ns_ = MonotonicNowNs();
    if (observer_ != nullptr) observer_->BeginIteration();
    const std::int64_t woke = MonotonicNowNs();
    // the host writes the frame's aircraft states before its tick, but on other topics: sleep
    // until the reader posts that a sample came (each post wakes the loop at once), for a bounded
    // time. The posts of samples already queued are taken first, then the ring is drained, so a
    // sample pushed after the drain still has its post and no sample is slept through.
    while (sem_trywait(&queues_.input_posted) == 0) {
    }
    DrainInputs();
    const timespec inputs_until = ClockIn(CLOCK_MONOTONIC, kLockstepInputWaitNs);
    while (!LockstepInputsReady(tick.sim_time_s)) {
      if (sem_clockwait(&queues_.input_posted, CLOCK_MONOTONIC, &inputs_until) != 0 &&
          errno == ETIMEDOUT) {
        break;
      }
      DrainInputs();
    }
    const std::int64_t frame_start = MonotonicNowNs();
    const long switches = VoluntarySwitches();
    DrainControls();
    Frame(tick.sim_time_s, frame_start);
    if (VoluntarySwitches() != switches) {
      counters_.blocked_frames.fetch_add(1, std::memory_order_relaxed);
    }
    previous_tick_s_ = tick.sim_time_s;
    const std::int64_t done = MonotonicNowNs();
    if (done - woke > schedule_.period()) ++overruns;
    if (done - frame_start > schedule_.period()) {
      counters_.work_overruns.fetch_add(1, std::memory_order_relaxed);
    }
    counters_.overruns.store(overruns, std::memory_order_relaxed);
    MaybeReportHealth(MonotonicNowNs());
    if (observer_ != nullptr) observer_->EndIteration();
  }
}

bool NodeLoop::TickAcceptable(const TickRecord& tick) const noexcept {
  // a finite time after the previous tick's, by at most kMaxTickStep_s; a host that starts over
  // (time back to its start) is followed once its ticks have been silent for
  // node.input_timeout_s, so one absurd tick can neither stall nor lock out the loop
  if (!(std::abs(tick.sim_time_s) <= kMaxTickTime_s)) return false;  // NaN too
  if (!std::isfinite(previous_tick_s_)) return true;
  if (tick.sim_time_s > previous_tick_s_ && tick.sim_time_s - previous_tick_s_ <= kMaxTickStep_s) {
    return true;
  }
  const double silent_s = static_cast<double>(MonotonicNowNs() - last_tick_mono_ns_) * 1e-9;
  return silent_s >= input_timeout_s_;
}

void NodeLoop::DrainInputs() noexcept {
  AircraftSample s;
  while (queues_.inputs.TryPop(s)) conditioner_.Offer(s);
}

void NodeLoop::DrainControls() noexcept {
  ControlRecord c;
  while (queues_.controls.TryPop(c)) {
    CommandOutcome outcome = CommandOutcome::kDone;
    switch (c.command) {
      case ControlCommand::kFreeze:
        operator_freeze_ = true;
        break;
      case ControlCommand::kRun:
        operator_freeze_ = false;
        break;
      case ControlCommand::kReset:
        outcome = host_.ResetToSteady();
        break;
      case ControlCommand::kSetHoseExtension:
        outcome = host_.SetHoseLength(c.hose_length_m);
        break;
      case ControlCommand::kLoadParameters:
        outcome = host_.LoadParameters(c.parameters.data(), c.parameters.size());
        break;
    }
    last_command_sequence_ = c.sequence;
    if (outcome == CommandOutcome::kQueued) {
      last_command_result_ = CommandResult::kPending;  // counted when it finishes
      continue;
    }
    const bool taken = outcome == CommandOutcome::kDone;
    last_command_result_ = taken ? CommandResult::kAccepted : CommandResult::kRejected;
    (taken ? counters_.commands_accepted : counters_.commands_rejected)
        .fetch_add(1, std::memory_order_relaxed);
  }
}

void NodeLoop::TakeQueuedOutcome() noexcept {
  bool accepted = false;
  if (!host_.TakeQueuedOutcome(accepted)) return;
  (accepted ? counters_.commands_accepted : counters_.commands_rejected)
      .fetch_add(1, std::memory_order_relaxed);
  // the host finishes one queued command at a time: the newest, unless another came since
  if (last_command_result_ == CommandResult::kPending) {
    last_command_result_ = accepted ? CommandResult::kAccepted : CommandResult::kRejected;
  }
}

bool NodeLoop::LockstepInputsReady(double frame_time_s) const noexcept {
  // an aircraft whose samples kept up with the previous frame is expected to bring one of this
  // frame; one that had already fallen behind (stale, or never seen) is not waited for
  auto behind = [&](std::uint32_t id) {
    const AircraftSample* s = conditioner_.Latest(id);
    return s != nullptr && s->sim_time_s < frame_time_s && s->sim_time_s >= previous_tick_s_;
  };
  if (conditioner_.Latest(tanker_id_) == nullptr) return false;
  if (behind(tanker_id_)) return false;
  for (int i = 0; i < n_receivers_; ++i) {
    if (behind(receiver_ids_[static_cast<std::size_t>(i)])) return false;
  }
  return true;
}

double NodeLoop::AgeOf(const AircraftSample& s, double t_frame_s,
                       std::int64_t frame_mono_ns) const noexcept {
  if (timing_ == TimingMode::kLockstep) return t_frame_s - s.sim_time_s;
  const std::int64_t ns = frame_mono_ns - s.received_ns;
  return ns > 0 ? static_cast<double>(ns) * 1e-9 : 0.0;
}

double NodeLoop::ReceiverReckoning(const AircraftSample& r, const AircraftSample& tanker,
                                   double tanker_age_s, double own_age_s) const noexcept {
  if (timing_ == TimingMode::kLockstep) return own_age_s;
  // free-running: each sample's age from its own arrival puts the two aircraft at instants that
  // differ by the difference of their transport delays, and at 110 m/s each millisecond of it is
  // 0.11 m of relative place (a coupled probe's spring turns that into kilonewtons); the host's
  // times of the two samples tie the receiver to the tanker's instant instead, when they are one
  // clock (they agree with the arrivals to within kSharedClockTolerance_s)
  const double shared = tanker_age_s + (tanker.sim_time_s - r.sim_time_s);
  return std::abs(shared - own_age_s) <= kSharedClockTolerance_s ? shared : own_age_s;
}

void NodeLoop::Frame(double t_frame_s, std::int64_t frame_mono_ns) noexcept {
  const std::int64_t t0 = MonotonicNowNs();
  if (t0 - last_wake_ns_ > 0 && frame_ > 0) period_.Record(t0 - last_wake_ns_);
  last_wake_ns_ = t0;
  last_frame_time_s_ = t_frame_s;
  last_frame_mono_ns_ = frame_mono_ns;

  const AircraftSample* tanker = conditioner_.Latest(tanker_id_);
  if (tanker == nullptr) return;  // nothing to fly yet: no step, no output

  // inputs of this frame: fresh and dead-reckoned, held, or frozen
  const double tanker_age = AgeOf(*tanker, t_frame_s, frame_mono_ns);
  SimInputs in;
  if (tanker_age <= input_timeout_s_ || !have_held_) {
    status_ = NodeStatus::kRunning;
    in.tanker = KinematicsOf(conditioner_.Reckoned(tanker_id_, tanker_age));
    InputStamp receiver_stamp;
    // the nearest fresh receiver flies in the hose's air (its bow wave); every fresh one docks
    int nearest = -1;
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n_receivers_; ++i) {
      const AircraftSample* r = conditioner_.Latest(receiver_ids_[static_cast<std::size_t>(i)]);
      if (r == nullptr || AgeOf(*r, t_frame_s, frame_mono_ns) > input_timeout_s_) continue;
      const double d2 = (r->p_WB - tanker->p_WB).squaredNorm();
      if (!(d2 < best)) continue;
      best = d2;
      nearest = i;
    }
    for (int i = 0; i < n_receivers_; ++i) {
      const std::uint32_t id = receiver_ids_[static_cast<std::size_t>(i)];
      const AircraftSample* r = conditioner_.Latest(id);
      if (r == nullptr) continue;
      const double own_age = AgeOf(*r, t_frame_s, frame_mono_ns);
      if (own_age > input_timeout_s_) continue;
      const double age = ReceiverReckoning(*r, *tanker, tanker_age, own_age);
      if (i == nearest) {
        in.receiver_present = true;
        in.receiver_id = id;
        in.receiver = KinematicsOf(conditioner_.Reckoned(id, age));
        receiver_stamp = StampOf(*r);
      } else if (in.other_receiver_count < kMaxSimReceivers - 1) {
        TrackedReceiver& other =
            in.other_receivers[static_cast<std::size_t>(in.other_receiver_count++)];
        other.id = id;
        other.kinematics = KinematicsOf(conditioner_.Reckoned(id, age));
      }
    }
    held_inputs_ = in;
    have_held_ = true;
    held_tanker_ = StampOf(*tanker);
    held_receiver_ = receiver_stamp;
  } else {
    in = held_inputs_;
    status_ = tanker_age <= freeze_after_s_ ? NodeStatus::kHold : NodeStatus::kFrozen;
    in.freeze = status_ == NodeStatus::kFrozen;
  }
  if (operator_freeze_) {
    in.freeze = true;
    status_ = NodeStatus::kFrozen;
  }

  // step (the host may swap in a re-linearised simulator after it)
  const SimStatus step = host_.active().Step(in);
  host_.AfterStep(step);
  TakeQueuedOutcome();
  faulted_ = step != SimStatus::kOk;
  if (!faulted_ || status_ != NodeStatus::kRunning) {
    faulted_fresh_frames_ = 0;
  } else if (++faulted_fresh_frames_ >= fault_recovery_frames_) {
    // a lasting fault with good inputs: back to the steady state of the running linearisation
    if (host_.ResetToSteady() == CommandOutcome::kDone) {
      counters_.fault_recoveries.fetch_add(1, std::memory_order_relaxed);
    }
    faulted_fresh_frames_ = 0;
  }
  const std::int64_t t1 = MonotonicNowNs();
  compute_.Record(t1 - t0);
  ++frame_;
  counters_.frames.store(frame_, std::memory_order_relaxed);
  const SimOutputs& out = host_.active().outputs();
  if (step != SimStatus::kOk) counters_.faults.fetch_add(1, std::memory_order_relaxed);

  // outputs
  for (int i = 0; i < out.coupling_events.count; ++i) {
    EventRecord e = EventRecordOf(out.coupling_events.events[static_cast<std::size_t>(i)], out);
    e.event_sequence = ++event_sequence_;
    if (queues_.events.TryPush(e)) sem_post(&queues_.output_posted);
  }
  if (frame_ % static_cast<std::uint64_t>(publish_every_) == 0) {
    record_.frame = frame_;
    record_.outputs = out;
    record_.status = step == SimStatus::kOk ? status_ : NodeStatus::kFault;
    record_.tanker = held_tanker_;
    record_.receiver_id = in.receiver_present ? in.receiver_id : 0;
    record_.receiver = in.receiver_present ? held_receiver_ : InputStamp{};
    record_.step_done_time_ns = WallClockNowNs();
    if (queues_.states.TryPush(record_)) {
      sem_post(&queues_.output_posted);
    } else {
      counters_.states_dropped.fetch_add(1, std::memory_order_relaxed);
    }
  }
}

EventRecord EventRecordOf(const DockingEvent& event, const SimOutputs& out) noexcept {
  EventRecord e;
  e.sim_time_s = event.time_s;
  switch (event.kind) {
    case DockingEventKind::kContact:
      e.kind = CouplingEventKind::kContact;
      break;
    case DockingEventKind::kCapture:
      e.kind = CouplingEventKind::kCapture;
      break;
    case DockingEventKind::kDisconnect:
      e.kind = CouplingEventKind::kDisconnect;
      break;
    case DockingEventKind::kBreakaway:
      e.kind = CouplingEventKind::kBreakaway;
      break;
    case DockingEventKind::kHoseWhipWarning:
      e.kind = CouplingEventKind::kHoseWhipWarning;
      break;
  }
  e.receiver_id = event.receiver_id;
  e.closure_speed_mps = event.closure_speed_mps;
  e.p_WD = out.p_WH + out.q_WA * event.p_coupling_A;
  e.force_N = event.force_N;
  return e;
}

void NodeLoop::MaybeReportHealth(std::int64_t now_ns) noexcept {
  if (now_ns < next_health_ns_) return;
  next_health_ns_ += kHealthPeriodNs;
  if (next_health_ns_ <= now_ns) next_health_ns_ = now_ns + kHealthPeriodNs;
  HealthRecord& h = health_;
  h.sim_time_s = host_.active().outputs().sim_time_s;
  h.frames = frame_;
  h.period_mean_s = period_.mean() * 1e-9;
  h.period_max_s = static_cast<double>(period_.max()) * 1e-9;
  h.compute_p50_us = static_cast<double>(compute_.Percentile(0.5)) * kUsPerNs;
  h.compute_p99_us = static_cast<double>(compute_.Percentile(0.99)) * kUsPerNs;
  h.compute_max_us = static_cast<double>(compute_.max()) * kUsPerNs;
  h.wakeup_latency_p50_us = static_cast<double>(wakeup_.Percentile(0.5)) * kUsPerNs;
  h.wakeup_latency_p99_us = static_cast<double>(wakeup_.Percentile(0.99)) * kUsPerNs;
  h.wakeup_latency_max_us = static_cast<double>(wakeup_.max()) * kUsPerNs;
  h.overruns = counters_.overruns.load(std::memory_order_relaxed);
  h.skipped_slots = counters_.skipped_slots.load(std::memory_order_relaxed);
  h.samples_accepted = conditioner_.accepted();
  h.rejected_by_reason = conditioner_.rejected();
  h.rejected_by_reason[static_cast<std::size_t>(RejectReason::kOther)] +=
      queues_.inputs_dropped.load(std::memory_order_relaxed);
  auto age_of = [&](std::uint32_t id) {
    const AircraftSample* s = conditioner_.Latest(id);
    if (s == nullptr) return -1.0;
    if (timing_ == TimingMode::kLockstep) return last_frame_time_s_ - s->sim_time_s;
    return static_cast<double>(now_ns - s->received_ns) * 1e-9;
  };
  h.tanker_input_age_s = age_of(tanker_id_);
  h.n_receivers = n_receivers_;
  for (int i = 0; i < n_receivers_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    h.receiver_ids[k] = receiver_ids_[k];
    h.receiver_input_age_s[k] = age_of(receiver_ids_[k]);
  }
  h.status = faulted_ ? NodeStatus::kFault : status_;
  h.hose_states_dropped = counters_.states_dropped.load(std::memory_order_relaxed);
  h.work_overruns = counters_.work_overruns.load(std::memory_order_relaxed);
  h.blocked_frames = counters_.blocked_frames.load(std::memory_order_relaxed);
  h.commands_accepted = counters_.commands_accepted.load(std::memory_order_relaxed);
  h.commands_rejected = counters_.commands_rejected.load(std::memory_order_relaxed) +
                        queues_.controls_dropped.load(std::memory_order_relaxed);
  h.last_command_sequence = last_command_sequence_;
  h.last_command_result = last_command_result_;
  h.second_writer_samples = conditioner_.second_writer_samples();
  h.host_restarts = conditioner_.restarts();
  h.fault_recoveries = counters_.fault_recoveries.load(std::memory_order_relaxed);
  h.docking = host_.active().outputs().docking;
  h.coupled_peak_tension_N = host_.active().outputs().coupled_peak_tension_N;
  if (queues_.health.TryPush(h)) sem_post(&queues_.output_posted);
  compute_.Reset();
  wakeup_.Reset();
  period_.Reset();
}

}  // namespace aar::node
