#pragma once
/// \file
/// The offline reference simulator (DESIGN §4.10): the nonlinear lumped-mass hose and basket of
/// core/hose/reference_model.hpp in the same environment as the modal simulator (frame A moved by
/// the tanker, the same flow fields sampled through the shared HoseEnvironment once per frame at
/// the current shape and held over the frame, as the modal simulator does), integrated by ARKODE's
/// implicit (DIRK) method at adaptive step with a banded Newton matrix from difference quotients.
///
/// Start: the static equilibrium of the discretised model (Newton, from the continuous steady state
/// of the same parameters, SolveSteadyStateAt at the configured flight condition, which includes
/// the tanker's mean wake).
/// Outputs: those of the modal simulator; the coefficients c_k are the least-squares projection of
/// the nodes' displacement from the discrete equilibrium onto the modal model's bases and steady
/// frames (\f$\min_c \sum_i |(x_i - \bar x_i)\cdot e_d(s_i) - \sum_k c_{d,k} B_{d,k}(s_i/L)|^2\f$
/// per direction d), so both models' shapes are compared in one set of numbers.
/// Not real-time: Step() is noexcept and allocates nothing, but its cost varies with the adaptive
/// step; it is meant for offline runs (aar_sim run --model reference, aar_sim compare).

#include <memory>
#include <vector>

#include "core/sim/simulator.hpp"

namespace aar {

class ReferenceModel;
class ModalModel;
struct ReferenceLoadsInput;
struct ReferenceSimulatorImpl;

/// Work counters of the reference integrator since construction or Reset().
struct ReferenceIntegratorStats {
  long steps = 0;             ///< internal ARKODE steps [-]
  long rhs_evaluations = 0;   ///< evaluations of the implicit right-hand side [-]
  long jacobian_updates = 0;  ///< banded Jacobian evaluations [-]
};

/// The reference simulator (see the file comment).
class ReferenceSimulator final : public HoseSimulator {
 public:
  /// Builds steady state, static equilibrium, modal projection and integrator. Throws
  /// ConfigError, std::invalid_argument or std::runtime_error. Not real-time safe.
  explicit ReferenceSimulator(const HoseSimParams& params);
  ~ReferenceSimulator() override;
  ReferenceSimulator(const ReferenceSimulator&) = delete;
  ReferenceSimulator& operator=(const ReferenceSimulator&) = delete;

  SimStatus Step(const SimInputs& inputs) noexcept override;
  [[nodiscard]] const SimOutputs& outputs() const noexcept override;
  [[nodiscard]] double dt() const noexcept override;
  void Reset() override;
  void ShapeA(int count, Vec3* points_A) const override;
  [[nodiscard]] const char* name() const noexcept override { return "reference"; }

  /// The lumped-mass model.
  [[nodiscard]] const ReferenceModel& model() const noexcept;
  /// The modal model whose bases the coefficients are projected on.
  [[nodiscard]] const ModalModel& projection_model() const noexcept;
  /// The current state (ReferenceModel layout).
  [[nodiscard]] const std::vector<double>& state() const noexcept;
  /// The static equilibrium the run started from.
  [[nodiscard]] const std::vector<double>& equilibrium() const noexcept;
  /// The loads of steady, level flight at the equilibrium: the mean air (turbulence left out) at
  /// its segment midpoints and coupling point, the density, no frame motion (where
  /// ReferencePlant, core/hose/linear_plant.hpp, linearises it). Not real-time safe.
  [[nodiscard]] ReferenceLoadsInput SteadyLoads() const;
  /// Largest acceleration left by the static solve [m/s^2].
  [[nodiscard]] double static_residual() const noexcept;
  /// Integrator work since construction or Reset().
  [[nodiscard]] ReferenceIntegratorStats stats() const noexcept;

 private:
  std::unique_ptr<ReferenceSimulatorImpl> impl_;
};

}  // namespace aar
