#pragma once
/// \file
/// The node's host of the modal simulator (node/loop/simulator_host.hpp): it owns the active
/// ModalSimulator and the steady state it resets to. Reset is a copy of a state taken at
/// construction, so it is real-time safe; time and frame go on across it.

#include <memory>

#include "core/sim/modal_simulator.hpp"
#include "node/loop/simulator_host.hpp"

namespace aar::node {

/// Hosts the modal simulator of a configuration for the loop.
class ModalHost final : public SimulatorHost {
 public:
  /// Builds the simulator of `config` and remembers its steady state. Throws what the
  /// ModalSimulator constructor throws. Not real-time safe.
  explicit ModalHost(const Config& config);
  ~ModalHost() override;
  ModalHost(const ModalHost&) = delete;
  ModalHost& operator=(const ModalHost&) = delete;

  HoseSimulator& active() noexcept override;
  void AfterStep() noexcept override {}
  CommandOutcome ResetToSteady() noexcept override;
  CommandOutcome SetHoseLength(double) noexcept override { return CommandOutcome::kUnsupported; }
  CommandOutcome LoadParameters(const char*, std::size_t) noexcept override {
    return CommandOutcome::kUnsupported;
  }

  /// The active simulator (its description is the HoseModel to publish).
  [[nodiscard]] const ModalSimulator& simulator() const noexcept { return *sim_; }

 private:
  std::unique_ptr<ModalSimulator> sim_;
  ModalSimState steady_;  // the state after construction: what a reset goes back to
};

}  // namespace aar::node
