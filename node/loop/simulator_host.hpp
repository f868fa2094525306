#pragma once
/// \file
/// What the real-time loop steps: the active simulator, and the operator's commands on it
/// (aar/SimControl) that need more than one step's work. A host may swap the active simulator
/// between two steps (re-linearisation, DESIGN.md §4.9), so the loop asks for it every frame.
/// Every member is called on the loop thread and is real-time safe.

#include <cstddef>

#include "core/sim/simulator.hpp"

namespace aar::node {

/// How a command was taken.
enum class CommandOutcome {
  kDone,         ///< carried out now
  kQueued,       ///< handed to a worker; its outcome comes later (TakeQueuedOutcome)
  kRejected,     ///< refused (a value out of range, a worker busy with another command)
  kUnsupported,  ///< this host cannot do it
};

/// The loop's view of the simulator it steps.
class SimulatorHost {
 public:
  virtual ~SimulatorHost() = default;
  /// The simulator to step this frame (one whose Step() is real-time safe). Real-time safe.
  virtual RealTimeSimulator& active() noexcept = 0;
  /// Called after every step (`status`: how it went), before the outputs are queued: the host
  /// may swap in a re-linearised simulator here. Real-time safe.
  virtual void AfterStep(SimStatus status) noexcept = 0;
  /// Back to the steady state (time and frame go on). Real-time safe.
  virtual CommandOutcome ResetToSteady() noexcept = 0;
  /// Reel the hose to `length_m` [m]. Real-time safe.
  virtual CommandOutcome SetHoseLength(double length_m) noexcept = 0;
  /// Load "key=value;key=value" parameters (`text`, NUL-terminated, at most `size` bytes).
  /// Real-time safe.
  virtual CommandOutcome LoadParameters(const char* text, std::size_t size) noexcept = 0;
  /// After a command that returned kQueued: true once it has finished (the next call returns
  /// false again), with `accepted` saying whether it took effect. Real-time safe.
  virtual bool TakeQueuedOutcome(bool& accepted) noexcept {
    (void)accepted;
    return false;
  }
};

/// A host around one simulator that never changes: the loop's tests and any simulator without a
/// real-time reset. Only stepping is supported.
class FixedSimulatorHost final : public SimulatorHost {
 public:
  /// Steps `sim` (not owned; must outlive the host).
  explicit FixedSimulatorHost(RealTimeSimulator& sim) noexcept : sim_(sim) {}
  RealTimeSimulator& active() noexcept override { return sim_; }
  void AfterStep(SimStatus) noexcept override {}
  CommandOutcome ResetToSteady() noexcept override { return CommandOutcome::kUnsupported; }
  CommandOutcome SetHoseLength(double) noexcept override { return CommandOutcome::kUnsupported; }
  CommandOutcome LoadParameters(const char*, std::size_t) noexcept override {
    return CommandOutcome::kUnsupported;
  }

 private:
  RealTimeSimulator& sim_;
};

}  // namespace aar::node
