#pragma once
/// \file
/// The real-time loop of aar_node (DESIGN.md §5). One thread runs Run(): it waits for the next
/// frame (an absolute deadline in free-running mode, a FrameTick in lock-step mode), takes the
/// aircraft samples the DDS threads have queued, validates them, dead-reckons them to the frame
/// time, steps the simulator and queues the outputs for the publisher thread. Everything it
/// touches is allocated at construction; after that the loop allocates nothing, takes no lock and
/// calls no DDS function (Fast DDS 2.9 write() allocates and can block, issue #3566).
///
/// Operator commands (aar/SimControl) are taken at the start of a frame: freeze and run at once,
/// reset and the commands that need a new linearisation through the SimulatorHost. A command
/// counts as accepted or rejected once its outcome is known (a parameter load when its build is
/// swapped in or refused); NodeHealth carries the newest command's sequence and outcome.
///
/// Faults: a step the simulator rejects makes the frame FAULT (HoseState and NodeHealth). After
/// kFaultRecovery_s of consecutive faulted frames with fresh inputs the loop resets the hose to
/// the steady state of the running linearisation (SimulatorHost::ResetToSteady) and counts a
/// fault recovery: inputs are always inside the envelope (InputLimits), so fresh inputs are good
/// inputs, and the hose comes back instead of staying faulted.
///
/// Input staleness: a tanker sample older than node.input_timeout_s makes the loop HOLD (the
/// simulator keeps stepping with the inputs of the last fresh frame, not extrapolated further);
/// older than node.freeze_after_s it FREEZES the hose (SimInputs::freeze). The first fresh sample
/// afterwards resumes RUNNING from the held hose state, so nothing in the hose jumps.

#include <semaphore.h>
#include <array>
#include <atomic>
#include <cstdint>
#include <limits>

#include "core/config/config.hpp"
#include "core/sim/simulator.hpp"
#include "node/input/aircraft_input.hpp"
#include "node/loop/records.hpp"
#include "node/loop/simulator_host.hpp"
#include "node/rt/latency_histogram.hpp"
#include "node/rt/periodic_schedule.hpp"
#include "node/rt/spsc_ring.hpp"

namespace aar::node {

/// A host frame tick as the loop sees it.
struct TickRecord {
  std::uint64_t frame = 0;  ///< host frame number [-]
  double sim_time_s = 0.0;  ///< host simulation time at the start of the frame [s]
};

/// Consecutive faulted frames with fresh inputs after which the loop resets to the steady state,
/// as a time [s] (10 frames at 100 Hz).
inline constexpr double kFaultRecovery_s = 0.1;

/// Largest step of FrameTick.sim_time_s between two frames in lock-step [s]; a tick further
/// ahead, behind the previous one, or not finite is ignored (a host that starts over is followed
/// once its ticks have been silent for node.input_timeout_s).
inline constexpr double kMaxTickStep_s = 10.0;
/// Largest |FrameTick.sim_time_s| accepted [s] (a year).
inline constexpr double kMaxTickTime_s = 3.2e7;

/// Queue capacities (powers of two) [-].
inline constexpr std::size_t kInputRingCapacity = 2048;  ///< aircraft samples between frames
inline constexpr std::size_t kTickRingCapacity = 256;    ///< frame ticks
inline constexpr std::size_t kStateRingCapacity = 512;   ///< HoseStates to publish (1 s, 500 Hz)
inline constexpr std::size_t kHealthRingCapacity = 8;    ///< health records to publish
inline constexpr std::size_t kEventRingCapacity = 64;    ///< coupling events to publish
inline constexpr std::size_t kControlRingCapacity = 16;  ///< operator commands

/// The queues between the DDS threads and the loop. Each ring has one producer and one
/// consumer; the semaphores wake the consumers (sem_post is wait-free and allocates nothing).
struct LoopQueues {
  LoopQueues();
  ~LoopQueues();
  LoopQueues(const LoopQueues&) = delete;
  LoopQueues& operator=(const LoopQueues&) = delete;

  /// Queues an input sample for the loop (one producer thread at a time) and, when `wake` (the
  /// loop runs in lock-step), posts input_posted. Counts a sample the full ring refuses in
  /// inputs_dropped; returns whether it was queued. Real-time safe.
  bool PushInput(const AircraftSample& sample, bool wake) noexcept;

  SpscRing<AircraftSample, kInputRingCapacity> inputs;     ///< DDS reader -> loop
  SpscRing<TickRecord, kTickRingCapacity> ticks;           ///< DDS reader -> loop (lock-step)
  SpscRing<HoseStateRecord, kStateRingCapacity> states;    ///< loop -> publisher
  SpscRing<HealthRecord, kHealthRingCapacity> health;      ///< loop -> publisher
  SpscRing<EventRecord, kEventRingCapacity> events;        ///< loop -> publisher
  SpscRing<ControlRecord, kControlRingCapacity> controls;  ///< DDS reader -> loop
  sem_t tick_posted;                                       ///< posted after every tick push
  /// Posted after every input push in lock-step (PushInput): the loop sleeps on it until the
  /// frame's samples are in.
  sem_t input_posted;
  sem_t output_posted;                           ///< posted after every output push
  std::atomic<std::uint64_t> inputs_dropped{0};  ///< samples refused by a full input ring [-]
  /// Commands refused before the loop saw them (full ring, unknown command) [-].
  std::atomic<std::uint64_t> controls_dropped{0};
};

/// Called on the loop thread around each iteration (tests count allocations with it).
class LoopObserver {
 public:
  virtual ~LoopObserver() = default;
  /// Before the iteration's work (after the wait). Must be real-time safe.
  virtual void BeginIteration() noexcept = 0;
  /// After the iteration's work. Must be real-time safe.
  virtual void EndIteration() noexcept = 0;
};

/// What the loop has done so far (written by the loop, read by anyone).
struct LoopCounters {
  std::atomic<std::uint64_t> frames{0};    ///< frames stepped [-]
  std::atomic<std::uint64_t> overruns{0};  ///< overruns [-]
  /// Overruns of the loop's own work: wake-up to done longer than a period [-].
  std::atomic<std::uint64_t> work_overruns{0};
  /// Iterations during whose work the loop thread blocked (voluntary context switches) [-].
  std::atomic<std::uint64_t> blocked_frames{0};
  std::atomic<std::uint64_t> commands_accepted{0};  ///< operator commands taken [-]
  std::atomic<std::uint64_t> commands_rejected{0};  ///< operator commands refused [-]
  std::atomic<std::uint64_t> skipped_slots{0};      ///< skipped slots [-]
  std::atomic<std::uint64_t> states_dropped{0};    ///< HoseState records refused by a full ring [-]
  std::atomic<std::uint64_t> faults{0};            ///< steps the simulator rejected [-]
  std::atomic<std::uint64_t> fault_recoveries{0};  ///< automatic resets after a fault [-]
  std::atomic<std::uint64_t> ticks_ignored{0};     ///< FrameTicks refused (lock-step) [-]
};

/// The CouplingEvent record of a simulator's docking event (its kind, time [s], receiver,
/// closure speed [m/s] and force [N] as the simulator reports them; the coupling point taken from
/// A into W with the step's exit p_WH [m] and attitude q_WA). The event sequence is left to the
/// caller. Real-time safe.
EventRecord EventRecordOf(const DockingEvent& event, const SimOutputs& out) noexcept;

/// The loop. Built and started from a non-real-time thread; Run() on the loop thread.
class NodeLoop {
 public:
  /// Builds the loop for `config` around `host` (not owned; must outlive the loop) and `queues`.
  /// Not real-time safe.
  NodeLoop(const Config& config, SimulatorHost& host, LoopQueues& queues);

  /// Runs until `stop` becomes true: free-running on CLOCK_MONOTONIC, or one frame per tick in
  /// lock-step mode. Returns within one frame period (free) or 100 ms (lock-step) of `stop`.
  /// Real-time safe after its first iteration.
  void Run(const std::atomic<bool>& stop) noexcept;

  /// Installs an observer (before Run()).
  void SetObserver(LoopObserver* observer) noexcept { observer_ = observer; }

  /// Counters (thread-safe reads).
  [[nodiscard]] const LoopCounters& counters() const noexcept { return counters_; }
  /// Aircraft samples the conditioner accepted [-]; read only while Run() is not running (its
  /// thread joined), e.g. for a run's summary.
  [[nodiscard]] std::uint64_t samples_accepted() const noexcept { return conditioner_.accepted(); }

  /// Frame step [s].
  [[nodiscard]] double dt() const noexcept { return dt_s_; }

 private:
  void DrainInputs() noexcept;
  void DrainControls() noexcept;
  void TakeQueuedOutcome() noexcept;
  bool LockstepInputsReady(double frame_time_s) const noexcept;
  [[nodiscard]] bool TickAcceptable(const TickRecord& tick) const noexcept;
  // one frame at frame time `t_frame_s` (host time; lock-step) or wall time `now_ns` (free)
  void Frame(double t_frame_s, std::int64_t frame_mono_ns) noexcept;
  void RunFree(const std::atomic<bool>& stop) noexcept;
  void RunLockstep(const std::atomic<bool>& stop) noexcept;
  double AgeOf(const AircraftSample& s, double t_frame_s,
               std::int64_t frame_mono_ns) const noexcept;
  // how far to dead-reckon receiver `r` so that it reaches the tanker's instant (the tanker
  // sample's host time plus `tanker_age_s`) [s]; `own_age_s` its AgeOf
  [[nodiscard]] double ReceiverReckoning(const AircraftSample& r, const AircraftSample& tanker,
                                         double tanker_age_s, double own_age_s) const noexcept;
  void MaybeReportHealth(std::int64_t now_ns) noexcept;

  SimulatorHost& host_;
  LoopQueues& queues_;
  LoopObserver* observer_ = nullptr;
  LoopCounters counters_;

  // settings
  double dt_s_;
  TimingMode timing_;
  int publish_every_;
  double input_timeout_s_;
  double freeze_after_s_;
  std::uint32_t tanker_id_;
  int n_receivers_;
  std::array<std::uint32_t, kMaxNodeReceivers> receiver_ids_{};

  // input state
  InputConditioner conditioner_;
  SimInputs held_inputs_;
  bool have_held_ = false;
  InputStamp held_tanker_;
  InputStamp held_receiver_;
  NodeStatus status_ = NodeStatus::kWaiting;  // until the first tanker sample
  bool operator_freeze_ = false;              // CMD_FREEZE until CMD_RUN
  bool faulted_ = false;                      // the last step was rejected
  std::uint64_t faulted_fresh_frames_ = 0;    // consecutive faulted frames with fresh inputs
  std::uint64_t fault_recovery_frames_ = 1;   // kFaultRecovery_s in frames
  std::uint64_t last_command_sequence_ = 0;
  CommandResult last_command_result_ = CommandResult::kNone;
  double last_frame_time_s_ = 0.0;
  double previous_tick_s_ = -std::numeric_limits<double>::infinity();  // lock-step [s]
  std::int64_t last_tick_mono_ns_ = 0;  // when the last accepted tick came [ns]
  std::int64_t last_frame_mono_ns_ = 0;

  // output state
  std::uint64_t frame_ = 0;
  std::uint64_t event_sequence_ = 0;

  // statistics of the current health interval
  PeriodicSchedule schedule_;
  HoseStateRecord record_;
  HealthRecord health_;
  LatencyHistogram compute_;
  LatencyHistogram wakeup_;
  LatencyHistogram period_;
  std::int64_t last_wake_ns_ = 0;
  std::int64_t next_health_ns_ = 0;
};

}  // namespace aar::node
