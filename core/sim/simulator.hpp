#pragma once
/// \file
/// The assembled simulator (DESIGN §4.12): one object built from a validated configuration that
/// owns the physics of one hose and basket (steady state, modal hose model, basket rigid body,
/// flow fields, docking) and steps it at a fixed dt. The same object serves aar_node, aar_sim and
/// the tests, so offline and real-time runs of the same input sequence are bit-identical.
///
/// Real-time contract, in the types: every HoseSimulator steps without exceptions and reports a
/// status (a step that would make the state non-finite or leave the valid range is rejected and
/// leaves the state unchanged), but only a RealTimeSimulator promises that Step() costs the same
/// every frame and never allocates, blocks or does I/O, so only it may be stepped on the node's
/// loop thread. The re-linearising simulator (rebuilds on some frames) and the reference
/// simulator (adaptive step) are offline simulators. Construction, Reset() and ShapeA() are
/// never real-time safe.

#include <memory>

#include "core/sim/sim_io.hpp"
#include "core/sim/sim_params.hpp"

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
  /// Advances one frame of dt() with the inputs at the start of the frame. Real-time safe only
  /// for a RealTimeSimulator.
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

/// A simulator whose Step() may run on a real-time thread: the same cost every frame, no
/// allocation, no exception, no lock, no I/O (checked by the zero-allocation tests and, in debug
/// builds of single-threaded programs, by Eigen's run-time allocation guard).
class RealTimeSimulator : public HoseSimulator {};

/// Builds the simulator of `kind` from validated parameters: kModal is a ModalSimulator, or a
/// RelinearisingSimulator (core/sim/relinearising_simulator.hpp) when
/// params.relinearisation.enabled; kReference a ReferenceSimulator. Throws ConfigError for a
/// combination the models cannot run, std::runtime_error when the steady state cannot be found.
/// Not real-time safe.
std::unique_ptr<HoseSimulator> MakeHoseSimulator(const HoseSimParams& params, HoseModelKind kind);

}  // namespace aar
