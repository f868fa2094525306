#pragma once
/// \file
/// The offline re-linearising modal simulator (DESIGN §4.9): a ModalSimulator that, after each
/// step, applies the rule of core/sim/linearisation_point.hpp —
///   after step k (outputs().frame = k + 1 frames taken), if frame - frame_of_last_swap >=
///   llround(min_interval_s / dt) (frame_of_last_swap = 0 at the start and after Reset()) and
///   NeedsRelinearisation(point(), MeasuredLinearisationPoint(), params.relinearisation), build
///   ModalSimulator(params, measured point, revision + 1), call its AdoptState(running one) and
///   step k + 1 with it —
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

/// The rule of the file comment after a step of `sim` that succeeded: at least
/// RelinearisationIntervalFrames() frames since `last_swap_frame` (0 at the start) and
/// NeedsRelinearisation(point, measured point). Real-time safe.
bool RelinearisationDue(const ModalSimulator& sim, std::uint64_t last_swap_frame,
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
  [[nodiscard]] std::uint64_t last_swap_frame() const noexcept { return last_swap_frame_; }
  /// llround(min_interval_s / dt): least frames between two swaps [-].
  [[nodiscard]] std::uint64_t MinIntervalFrames() const noexcept;

 private:
  HoseSimParams params_;
  std::shared_ptr<const ModalSimModel> start_;  // the model at the configured point
  std::uint64_t turbulence_seed_;
  std::unique_ptr<ModalSimulator> active_;
  std::int64_t relinearisations_ = 0;
  std::int64_t failed_rebuilds_ = 0;
  std::uint64_t last_swap_frame_ = 0;
  double rebuild_cpu_s_ = 0.0;
};

}  // namespace aar
