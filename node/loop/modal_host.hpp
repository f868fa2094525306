#pragma once
/// \file
/// The node's host of the modal simulator (node/loop/simulator_host.hpp). It owns the running
/// ModalSimulator, re-linearises it about the measured flight condition by the rule of
/// core/sim/linearisation_point.hpp, and carries out the operator's reset, hose-extension and
/// parameter commands.
///
/// Every new linearisation is built on a worker thread (never the loop's): the loop hands the
/// worker a request through a wait-free ring, the worker builds the ModalSimulator (~30 ms),
/// publishes its HoseModel (new revision) and hands it back; at the next step boundary the loop
/// adopts the running state into it (ModalSimulator::AdoptState: nothing jumps, nothing
/// allocates) and hands the old one back to the worker to be freed. Free-running, the swap comes
/// a few frames after the rule fired; in lock-step the loop waits for the build however long it
/// takes (the host waits for the node's outputs anyway), re-checking only the stop flag, so the
/// swap falls on exactly the frame the offline RelinearisingSimulator swaps on and lock-step runs
/// stay bit-identical to aar_sim (those frames count as blocked in NodeHealth).
///
/// Parameter commands (node/loop/parameter_load.hpp) are parsed and checked on the loop thread
/// and refused at once when malformed; an accepted one is built by the worker, refused when the
/// build fails or takes longer than its time bound, and its outcome handed back to the loop
/// (TakeQueuedOutcome). The worker's memory is bounded by construction: a command names no file
/// and sizes nothing (the list holds scalar physics only), so every model it builds has the
/// running model's size, and at most two models and one request exist at a time.
///
/// The reel: CMD_SET_HOSE_EXTENSION sets a target length; the host moves the hose toward it in
/// steps of node.reel_step_m, one every reel_step_m / node.reel_speed_mps seconds, each a new
/// linearisation at the new length (the deviation from the steady state carried over in u = s/L).
///
/// Reset goes back to the steady state of the running linearisation: a copy of a state taken
/// when it was built, real-time safe; time and frame numbers go on.

#include <semaphore.h>

#include <array>
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <stop_token>
#include <thread>

#include "core/config/config.hpp"
#include "core/sim/modal_simulator.hpp"
#include "core/sim/relinearising_simulator.hpp"
#include "node/loop/records.hpp"
#include "node/loop/simulator_host.hpp"
#include "node/rt/spsc_ring.hpp"

namespace aar::node {

/// Shortest hose the node reels to [m] (below it the hose is stowed, not simulated); the longest
/// is the configured hose.length_m.
inline constexpr double kMinHoseLength_m = 5.0;

/// Longest a parameter command's build may take before it is refused [s]: a build takes ~30 ms
/// (~1 s under the sanitizers); one far longer means a machine too loaded to trust its result
/// in time.
inline constexpr double kParameterBuildLimit_s = 5.0;

/// Hosts the modal simulator of a configuration for the loop.
class ModalHost final : public SimulatorHost {
 public:
  /// Called on the worker thread with every new linearisation's description, before the loop
  /// swaps it in (an image generator then has the model before the first HoseState of it).
  using ModelPublisher = std::function<void(const HoseDescriptionData&)>;

  /// Builds the simulator of `config` at its configured point and starts the worker. Throws what
  /// the ModalSimulator constructor throws. Not real-time safe.
  /// `parameter_build_limit_s` bounds a parameter command's build [s].
  explicit ModalHost(const Config& config, double parameter_build_limit_s = kParameterBuildLimit_s);
  ~ModalHost() override;
  ModalHost(const ModalHost&) = delete;
  ModalHost& operator=(const ModalHost&) = delete;

  /// Installs the HoseModel publisher (before the loop starts). Not real-time safe.
  void SetModelPublisher(ModelPublisher publisher);
  /// Stops the worker (after the loop has stopped, before what the publisher writes to goes);
  /// a build it was doing is finished first. Not real-time safe.
  void StopWorker();
  /// A lock-step wait for a build gives up when `*stop` becomes true (the loop's stop flag;
  /// must outlive the host). Before the loop starts.
  void WatchStop(const std::atomic<bool>* stop) noexcept { watched_stop_ = stop; }
  /// Test hook: `hook` runs on the worker before every build (to make a build slow). Before
  /// the loop starts; never set by the programs.
  void SetBeforeBuildHookForTest(std::function<void()> hook) { before_build_ = std::move(hook); }

  RealTimeSimulator& active() noexcept override;
  void AfterStep(SimStatus status) noexcept override;
  CommandOutcome ResetToSteady() noexcept override;
  CommandOutcome SetHoseLength(double length_m) noexcept override;
  CommandOutcome LoadParameters(const char* text, std::size_t size) noexcept override;
  bool TakeQueuedOutcome(bool& accepted) noexcept override;

  /// The running simulator (its description is the HoseModel in force). Loop thread, or any
  /// thread before the loop starts.
  [[nodiscard]] const ModalSimulator& simulator() const noexcept;
  /// Linearisations swapped in since start [-].
  [[nodiscard]] std::uint64_t relinearisations() const noexcept { return swaps_.load(); }
  /// Builds that failed (no steady state, invalid parameters, over the time bound) and were
  /// not swapped in [-].
  [[nodiscard]] std::uint64_t failed_builds() const noexcept { return failures_.load(); }
  /// Parameter commands refused, at once or after their build [-].
  [[nodiscard]] std::uint64_t refused_parameters() const noexcept {
    return refused_parameters_.load();
  }

 private:
  enum class RequestKind { kFlight, kLength, kParameters };
  struct Request {
    RequestKind kind = RequestKind::kFlight;
    LinearisationPoint point;                          // where to linearise
    std::array<char, kParameterSetSize> parameters{};  // kParameters: "key=value;..."
  };
  struct Built;  // a simulator with its steady state (null simulator: the build failed)

  void WorkerMain(const std::stop_token& stop);
  std::unique_ptr<Built> Build(const Request& request, std::uint32_t revision);
  bool Submit(const Request& request) noexcept;
  void Swap(Built* built) noexcept;

  Config config_;         // the worker's (parameters loaded by commands change it)
  HoseSimParams params_;  // what the worker builds from (follows config_)
  std::chrono::duration<double> parameter_build_limit_;
  RelinearisationParams rule_;
  bool lockstep_;
  double max_hose_length_m_;  // the configured (fully trailed) length [m]
  ModelPublisher publisher_;

  Built* active_ = nullptr;            // owned; loop thread after start
  bool outstanding_ = false;           // a request is with the worker (loop thread)
  bool pending_parameters_ = false;    // a parameter command waits for AfterStep (loop thread)
  bool parameters_in_flight_ = false;  // a parameter command not yet finished (loop thread)
  bool outcome_ready_ = false;         // its outcome waits for TakeQueuedOutcome (loop thread)
  bool outcome_accepted_ = false;      // ... and is this
  std::array<char, kParameterSetSize> pending_text_{};
  double reel_step_m_;                      // node.reel_step_m [m]
  double reel_target_m_;                    // the length the reel moves to [m]
  std::uint64_t reel_interval_frames_ = 1;  // frames between two reel steps [-]
  std::uint64_t last_reel_frame_ = 0;
  RelinearisationTrigger trigger_;  // the rule's hysteresis (frame of the last swap)
  std::atomic<std::uint64_t> swaps_{0};
  std::atomic<std::uint64_t> failures_{0};
  std::atomic<std::uint64_t> refused_parameters_{0};
  const std::atomic<bool>* watched_stop_ = nullptr;
  std::function<void()> before_build_;

  SpscRing<Request, 4> requests_;  // loop -> worker
  SpscRing<Built*, 4> ready_;      // worker -> loop
  SpscRing<Built*, 8> retired_;    // loop -> worker (to be freed)
  sem_t work_posted_;              // posted after every push to requests_ or retired_
  sem_t ready_posted_;             // posted after every push to ready_
  std::jthread worker_;
};

}  // namespace aar::node
