#pragma once
/// \file
/// The real-time simulator: the modal hose model of seed §2.4 with the basket rigid body, the
/// flow fields and the tanker motion, integrated by a fixed-step IMEX Runge-Kutta method
/// (core/hose/modal_model.hpp has the equations). This is the object aar_node runs.

#include <memory>
#include <vector>

#include "core/sim/hose_environment.hpp"
#include "core/sim/linearisation_point.hpp"
#include "core/sim/simulator.hpp"

namespace aar {

class ModalModel;
struct ModalSimulatorImpl;
struct SteadyStateParams;
struct SteadyStateResult;

/// The free-end steady state in the free stream and the tanker's mean field (vortices,
/// slipstreams; turbulence off) at the configured flight condition: the state both the modal and
/// the reference simulator start from. Throws std::runtime_error when it cannot be found. Not
/// real-time safe.
SteadyStateResult SolveConfiguredSteadyState(const Config& config, const SteadyStateParams& params,
                                             const HoseEnvironment& environment);

/// The same at the flight condition of `tanker` (LinearisationTanker): the free stream at its
/// TAS, alpha and beta, the mean field at its attitude, the air relative to points fixed in A
/// turning with its heading rate. `params` carries the point's air, speed
/// and apparent gravity. Throws std::runtime_error. Not real-time safe.
SteadyStateResult SolveSteadyStateAt(const Config& config, const SteadyStateParams& params,
                                     const HoseEnvironment& environment,
                                     const AircraftKinematics& tanker);

/// Steady-state parameters at `point`: the configuration's hose and basket with the point's
/// airspeed, sideslip, air, apparent gravity (magnitude and direction) and hose length.
SteadyStateParams SteadyStateParamsAt(const Config& config, const LinearisationPoint& point);

/// First-order low-pass filters of the flight condition (MeasuredLinearisationPoint), a value.
struct FlightConditionFilter {
  Vec3 a_A = Vec3::Zero();           ///< acceleration of the exit, in A [m/s^2]
  double true_airspeed_mps = 0.0;    ///< TAS [m/s]
  double sideslip_rad = 0.0;         ///< beta [rad]
  double pressure_altitude_m = 0.0;  ///< [m]
  double heading_rate_radps = 0.0;   ///< psi_dot of frame A [rad/s]
};

/// A natural mode of the linearised hose-basket system.
struct LinearMode {
  double frequency_hz = 0.0;   ///< damped natural frequency [Hz]
  double damping_ratio = 0.0;  ///< zeta [-]
  bool in_plane = true;        ///< motion mostly in the plane of the steady shape (else out of it)
  double tangent_share = 0.0;  ///< fraction of the mode's kinetic energy along the tangent [-]
};

/// The whole integrated state: a copyable value (snapshot, restore and replay are assignments;
/// assigning between states of one simulator reuses their storage and allocates nothing).
struct ModalSimState {
  double time_s = 0.0;           ///< simulation time [s]
  std::uint64_t frame = 0;       ///< steps taken [-]
  std::vector<double> y;         ///< (q, q dot), sized once at construction [m, rad, m/s, rad/s]
  EnvironmentState environment;  ///< rates of the previous frame, turbulence
  FlightConditionFilter filter;  ///< the measured flight condition (filtered)
};

/// The modal simulator (see core/sim/simulator.hpp for the real-time contract).
class ModalSimulator final : public HoseSimulator {
 public:
  /// Builds steady state, basis, linearisation and integrator from a validated configuration and
  /// takes the integrator's first step (factorisation) so that none happens in real time.
  /// Throws ConfigError or std::runtime_error. Not real-time safe.
  explicit ModalSimulator(const Config& config);
  /// The same, linearised about the steady state at `point` instead of the configured one
  /// (ConfiguredLinearisationPoint(config) gives the one-argument constructor's model). The
  /// forcing is then the departure from `point`: the exit's acceleration minus
  /// g_0 z - point.apparent_gravity_A, the air minus the steady air at the point. Throws
  /// ConfigError or std::runtime_error. Not real-time safe (~30 ms).
  ModalSimulator(const Config& config, const LinearisationPoint& point);
  ~ModalSimulator() override;
  ModalSimulator(const ModalSimulator&) = delete;
  ModalSimulator& operator=(const ModalSimulator&) = delete;

  SimStatus Step(const SimInputs& inputs) noexcept override;
  [[nodiscard]] const SimOutputs& outputs() const noexcept override;
  [[nodiscard]] double dt() const noexcept override;
  void Reset() override;
  void ShapeA(int count, Vec3* points_A) const override;
  [[nodiscard]] const char* name() const noexcept override { return "modal"; }

  /// The description an image generator needs (the DDS HoseModel contents).
  [[nodiscard]] const HoseDescriptionData& description() const noexcept;
  /// A state to hand to Snapshot()/Restore() (allocates: call at start-up). Not real-time safe.
  [[nodiscard]] ModalSimState MakeState() const;
  /// Copies the current state into `state` (made by MakeState()). Real-time safe.
  void Snapshot(ModalSimState& state) const noexcept;
  /// Continues from `state` (made by MakeState() of this simulator). Real-time safe.
  void Restore(const ModalSimState& state) noexcept;
  /// Natural frequencies and damping ratios of the linearised system, lowest first.
  /// Not real-time safe.
  [[nodiscard]] std::vector<LinearMode> Modes() const;
  /// The modal model (matrices, steady state) for analysis and tests.
  [[nodiscard]] const ModalModel& model() const noexcept;

  /// The point this simulator is linearised about.
  [[nodiscard]] const LinearisationPoint& point() const noexcept;
  /// The flight condition now, from the filtered exit acceleration in A (apparent gravity
  /// g_0 z - a_A), TAS, sideslip, heading rate and pressure altitude (ISA density, viscosity),
  /// this model's
  /// hose length. Filter: x += dt / (tau + dt) (u - x) per step (backward Euler of
  /// tau x' = u - x, stable for every dt; tau = hose.relinearisation.filter_time_s), started at
  /// the model's point by construction and Reset(). Real-time safe.
  [[nodiscard]] LinearisationPoint MeasuredLinearisationPoint() const noexcept;
  /// Continues from the state of `previous` (a simulator of the same configuration, usually at
  /// another point): time, frame, environment and filter states carried over, hose and basket
  /// re-expressed in this model's coordinates (ModalModel::AdoptCoordinates: same physical
  /// positions and velocities, projected; a different length keeps the coefficients in u), the
  /// outputs recomputed, description().revision = previous revision + 1. Real-time safe (no
  /// allocation: the scratch is sized at construction).
  void AdoptState(const ModalSimulator& previous) noexcept;

 private:
  std::unique_ptr<ModalSimulatorImpl> impl_;
};

}  // namespace aar
