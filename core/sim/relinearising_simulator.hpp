#pragma once
/// \file
/// The offline re-linearising modal simulator (DESIGN §4.9): a ModalSimulator that, after each
/// step, applies the rule of core/sim/linearisation_point.hpp —
///   after step k (outputs().frame = k + 1 frames taken), update the RelinearisationTrigger with
///   RelinearisationDeparture(point(), MeasuredLinearisationPoint(), params.relinearisation);
///   when RelinearisationDue (armed for llround(hold_s / dt) frames and at least
///   llround(min_interval_s / dt) frames since the last swap, frame 0 at the start and after
///   Reset(), and docking not holding the hose: DockingEngaged), build ModalSimulator(params,
///   measured point, revision + 1), call its AdoptState(running one) and step k + 1 with it —
/// and rebuilds synchronously. aar_node reproduces the same rule with the rebuild off the
/// real-time thread (same frames, so lock-step runs stay bit-identical); this class is for
/// aar_sim and the tests. MakeHoseSimulator(params, kModal) returns it when
/// params.relinearisation.enabled.
///
/// Real-time contract: Step() is NOT real-time safe on a frame that rebuilds (it allocates and
/// solves a steady state, ~30 ms); on every other frame it is that of ModalSimulator::Step().

#include <cstdint>
#include <memory>

#include "core/sim/modal_simulator.hpp"

namespace aar {

/// Frames that must pass between two swaps: llround(min_interval_s / dt) [-]. Real-time safe.
std::uint64_t RelinearisationIntervalFrames(const RelinearisationParams& params,
                                            double dt_s) noexcept;

/// The hysteresis of the rule (core/sim/linearisation_point.hpp), a plain value: armed when the
/// departure reaches its threshold, disarmed below release_fraction of it.
struct RelinearisationTrigger {
  std::uint64_t last_swap_frame = 0;    ///< frame of the last swap (0: the start) [-]
  bool armed = false;                   ///< a departure has reached its threshold [-]
  std::uint64_t armed_since_frame = 0;  ///< frame at which it was armed [-]
};

/// The trigger after a swap (or a failed rebuild) at `frame`: disarmed, interval from `frame`.
/// Real-time safe.
void RestartTrigger(RelinearisationTrigger& trigger, std::uint64_t frame) noexcept;

/// The hysteresis after frame `frame` [-] with the departure `departure` [-]
/// (RelinearisationDeparture): arms at departure >= 1 (remembering the frame), disarms below
/// params.release_fraction (or at a NaN), keeps its state in between; returns true when armed
/// for at least llround(hold_s / dt_s) frames (no hold for an infinite departure, a new hose
/// length) and at least RelinearisationIntervalFrames() frames after trigger.last_swap_frame.
/// Real-time safe.
bool AdvanceTrigger(RelinearisationTrigger& trigger, double departure, std::uint64_t frame,
                    const RelinearisationParams& params, double dt_s) noexcept;

/// The rule of the file comment after a step of `sim` that succeeded: updates `trigger` with the
/// departure of the measured point from sim.point() (AdvanceTrigger) and returns true when a swap
/// is due; never while docking holds the hose (DockingEngaged), when the trigger keeps its state
/// and the swap follows the release. The caller makes the swap and calls RestartTrigger.
/// Real-time safe.
bool RelinearisationDue(const ModalSimulator& sim, RelinearisationTrigger& trigger,
                        const RelinearisationParams& params) noexcept;

/// A modal simulator that re-linearises itself about the measured flight condition.
class RelinearisingSimulator final : public HoseSimulator {
 public:
  /// Starts linearised about the configured point. Throws like ModalSimulator. Not real-time safe.
  explicit RelinearisingSimulator(const HoseSimParams& params);
  /// Starts with `start` (a model of `params` at the configured point, possibly shared with other
  /// simulators; equal to params but perhaps for the turbulence seed) and its turbulence drawn
  /// from `turbulence_seed`, also after Reset(). The models it builds later are its own. Throws
  /// like ModalSimulator. Not real-time safe.
  RelinearisingSimulator(const HoseSimParams& params, std::shared_ptr<const ModalSimModel> start,
                         std::uint64_t turbulence_seed);

  /// One step of the running model, then the rule of the file comment. A rebuild that fails
  /// (no steady state at the measured point) keeps the running model and counts the failure.
  SimStatus Step(const SimInputs& inputs) noexcept override;
  [[nodiscard]] const SimOutputs& outputs() const noexcept override { return active_->outputs(); }
  [[nodiscard]] double dt() const noexcept override { return active_->dt(); }
  /// Back to the configured model at the steady state (the count starts again). Not real-time
  /// safe.
  void Reset() override;
  void ShapeA(int count, Vec3* points_A) const override { active_->ShapeA(count, points_A); }
  [[nodiscard]] const char* name() const noexcept override { return "modal"; }

  /// The model running now.
  [[nodiscard]] const ModalSimulator& active() const noexcept { return *active_; }
  /// Re-linearisations since construction or Reset() [-].
  [[nodiscard]] std::int64_t relinearisations() const noexcept { return relinearisations_; }
  /// Rebuilds that failed and were skipped [-].
  [[nodiscard]] std::int64_t failed_rebuilds() const noexcept { return failed_rebuilds_; }
  /// Processor time of the stepping thread spent building and adopting new models (within
  /// Step()) since construction or Reset() [s].
  [[nodiscard]] double rebuild_cpu_s() const noexcept { return rebuild_cpu_s_; }
  /// outputs().frame at the last swap (or failed rebuild); 0 before the first [-].
  [[nodiscard]] std::uint64_t last_swap_frame() const noexcept { return trigger_.last_swap_frame; }
  /// The trigger's hysteresis state.
  [[nodiscard]] const RelinearisationTrigger& trigger() const noexcept { return trigger_; }
  /// llround(min_interval_s / dt): least frames between two swaps [-].
  [[nodiscard]] std::uint64_t MinIntervalFrames() const noexcept;

 private:
  HoseSimParams params_;
  std::shared_ptr<const ModalSimModel> start_;  // the model at the configured point
  std::uint64_t turbulence_seed_;
  std::unique_ptr<ModalSimulator> active_;
  std::int64_t relinearisations_ = 0;
  std::int64_t failed_rebuilds_ = 0;
  RelinearisationTrigger trigger_;
  double rebuild_cpu_s_ = 0.0;
};

}  // namespace aar
