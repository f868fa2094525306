#pragma once
/// \file
/// The assembled simulator (DESIGN §4.12): one object built from a validated configuration that
/// owns the physics of one hose and basket (steady state, modal hose model, basket rigid body,
/// flow fields, docking) and steps it at a fixed dt. The same object serves aar_node, aar_sim and
/// the tests, so offline and real-time runs of the same input sequence are bit-identical.
///
/// Real-time contract: construction, Reset(), Describe() and the linear-mode analysis are not
/// real-time safe; Step(), outputs(), Snapshot() and Restore() are (no allocation, no exception,
/// no I/O). A step that would make the state non-finite or leave the valid range is rejected,
/// leaves the state unchanged and reports a status.

#include <memory>

#include "core/config/config.hpp"
#include "core/sim/sim_io.hpp"

namespace aar {

/// Which hose model a simulator runs.
enum class HoseModelKind {
  kModal,      ///< the real-time modal model (seed §2.4), fixed step
  kReference,  ///< the nonlinear lumped-mass reference model (DESIGN §4.10), adaptive step
};

/// The interface every hose simulator offers (the modal one and the reference one).
class HoseSimulator {
 public:
  virtual ~HoseSimulator() = default;
  /// Advances one frame of dt() with the inputs at the start of the frame. Real-time safe for the
  /// modal model.
  virtual SimStatus Step(const SimInputs& inputs) noexcept = 0;
  /// The outputs after the last step (or the steady state after construction/Reset()).
  [[nodiscard]] virtual const SimOutputs& outputs() const noexcept = 0;
  /// Frame step [s].
  [[nodiscard]] virtual double dt() const noexcept = 0;
  /// Back to the steady state at time 0, frame 0. Not real-time safe.
  virtual void Reset() = 0;
  /// Hose positions in A [m] at `count` arc lengths evenly spaced from root to coupling.
  /// Not real-time safe.
  virtual void ShapeA(int count, Vec3* points_A) const = 0;
  /// Short name of the model ("modal", "reference").
  [[nodiscard]] virtual const char* name() const noexcept = 0;
};

/// Builds the simulator of `kind` for a validated configuration: kModal is a ModalSimulator, or a
/// RelinearisingSimulator (core/sim/relinearising_simulator.hpp) when
/// hose.relinearisation.enabled. Throws ConfigError for a combination the models cannot run,
/// std::runtime_error when the steady state cannot be found. Not real-time safe.
std::unique_ptr<HoseSimulator> MakeHoseSimulator(const Config& config, HoseModelKind kind);

}  // namespace aar
