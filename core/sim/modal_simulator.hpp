#pragma once
/// \file
/// The real-time simulator: the modal hose model of seed §2.4 with the basket rigid body, the
/// flow fields and the tanker motion, integrated by a fixed-step IMEX Runge-Kutta method
/// (core/hose/modal_model.hpp has the equations). This is the object aar_node runs.
///
/// ModalIntegratorParams::method chooses how a frame is taken with the configured tables: by
/// ARKODE's ARKStep (kArkode, core/solver/imex_integrator.hpp), by the same stages with the
/// implicit solves precomputed as dense operators and the remainder in one pass (kStages,
/// core/solver/linear_rk.hpp, core/hose/modal_remainder.hpp: the same states to round-off), or
/// with the remainder taken once per frame at the predicted midpoint and held (kHeld,
/// core/sim/modal_held_step.hpp: a different method, its accuracy in docs/validation.md §4).
///
/// Model, state and workspace are separate (as MuJoCo's mjModel/mjData): a ModalSimModel is
/// everything built from parameters and a linearisation point and never changes (matrices, steady
/// state, environment, description); a ModalSimState is only what is integrated (a copyable
/// value: snapshot, restore and replay are assignments); a ModalSimWorkspace holds every scratch
/// buffer and the integrator's memory. Any number of states and workspaces can step against one
/// model at once, each pair on its own thread. ModalSimulator bundles one of each behind the
/// HoseSimulator interface.

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/hose/modal_model.hpp"
#include "core/hose/modal_remainder.hpp"
#include "core/sim/hose_environment.hpp"
#include "core/sim/linearisation_point.hpp"
#include "core/sim/modal_held_step.hpp"
#include "core/sim/sim_docking.hpp"
#include "core/sim/sim_params.hpp"
#include "core/sim/simulator.hpp"

namespace aar {

class ImexIntegrator;
class LinearRkOperators;
struct LinearRkWorkspace;
class ModalSimWorkspace;

/// The steady state at the flight condition of `tanker` (LinearisationTanker): the free stream at
/// its TAS, alpha and beta, the mean field of `environment` (vortices, slipstreams; turbulence
/// left out) at its attitude, the air relative to points fixed in A turning with its heading rate.
/// `params` carries the point's air, speed and apparent gravity; `source` names the parameters in
/// messages. Throws std::runtime_error when it cannot be found. Not real-time safe.
SteadyStateResult SolveSteadyStateAt(const SteadyStateParams& params,
                                     const HoseEnvironment& environment,
                                     const AircraftKinematics& tanker, const std::string& source);

/// Steady-state parameters at `point`: the hose and basket of `params` with the point's airspeed,
/// sideslip, air, apparent gravity (magnitude and direction) and hose length.
SteadyStateParams SteadyStateParamsAt(const HoseSimParams& params, const LinearisationPoint& point);

/// A natural mode of the linearised hose-basket system.
struct LinearMode {
  double frequency_hz = 0.0;   ///< damped natural frequency [Hz]
  double damping_ratio = 0.0;  ///< zeta [-]
  bool in_plane = true;        ///< motion mostly in the plane of the steady shape (else out of it)
  double tangent_share = 0.0;  ///< fraction of the mode's kinetic energy along the tangent [-]
};

/// The first-order state y = (q, q dot) (2n, capped) [m, rad, m/s, rad/s].
using ModalStateVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 2 * kMaxModalCoordinates, 1>;

/// The map from the coordinate rates q dot to the basket's (v_0, omega) at its coupling point, in
/// A (6 x n) [m/s or rad/s per unit rate].
using BasketJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxModalCoordinates>;
/// The coordinates' instantaneous response M^-1 Phi^T to a force and moment at the coupling point
/// (n x 6).
using BasketResponse = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxModalCoordinates, 6>;

/// The state's one-frame response to a wrench at the coupling point (2n x 6).
using WrenchResponse = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 2 * kMaxModalCoordinates, 6>;

/// The docking part of the integrated state (a copyable value).
struct ModalDockingState {
  DockingState docking;                           ///< contact, latch, episodes, counters
  SimDockingReport report;                        ///< what the last step reports
  Vec3 coupling_offset_A = Vec3::Zero();          ///< coupling point less tip centre at capture [m]
  double capture_time_s = 0.0;                    ///< when that offset was taken [s]
  Vec3 coupling_force_on_probe_A = Vec3::Zero();  ///< the spring's pull on the probe, last step [N]
  Vec3 coupling_preload_A =
      Vec3::Zero();    ///< the coupling spring's preload (CouplingPreloadAfter) [N]
  HoseReelState reel;  ///< the reel's length and rate, and the slack monitor (MonitorCoupledSlack)
  /// the reel moves the hose's root (ModalStep): from the frame after a capture until the hose
  /// is back at its full length uncoupled
  bool reel_in_loop = false;
};

/// The whole integrated state: a copyable value. Its sizes are fixed by the model that made it
/// (ModalSimModel::MakeState), so assigning between states of one configuration allocates nothing.
struct ModalSimState {
  double time_s = 0.0;           ///< simulation time at the end of the last step [s]
  std::uint64_t frame = 0;       ///< steps taken [-]
  ModalStateVector y;            ///< (q, q dot) [m, rad, m/s, rad/s]
  EnvironmentState environment;  ///< rates of the previous frame, turbulence
  FlightConditionFilter filter;  ///< the measured flight condition (filtered)
  /// frame A at the end of the last step (FrameAfter): where the outputs place the hose
  HoseFrame frame_A;
  SimStatus status = SimStatus::kOk;  ///< outcome of the last step
  ModalDockingState docking;          ///< probe contact and coupling
  /// what the outputs show beside y while a re-linearisation's strain fit fades in
  /// (AdoptModalState): (q, q dot) of the hose where it was less its re-expression, shown as
  /// y + w display_offset with the weight w of DisplayBlendAt() [m, rad, m/s, rad/s]
  ModalStateVector display_offset;
  double display_blend_start_s = 0.0;  ///< when the fade began (the swap) [s]
  double display_blend_s = 0.0;        ///< its length (0: the outputs show y itself) [s]
};

/// The weight of ModalSimState::display_offset at the state's time and its rate.
struct DisplayBlend {
  double weight = 0.0;    ///< w: 1 at the swap, 0 from display_blend_s after it [-]
  double rate_1ps = 0.0;  ///< dw/dt [1/s]
};

/// w = (1 + cos(pi tau / T)) / 2 at tau = time_s - display_blend_start_s in [0, T], T =
/// display_blend_s (C1: no velocity step where it starts or ends); zero outside. Real-time safe.
[[nodiscard]] DisplayBlend DisplayBlendAt(const ModalSimState& state) noexcept;

/// Whether docking holds the hose: a probe touches or is latched to the basket, or the reel has
/// the root (ModalDockingState::reel_in_loop). A re-linearisation waits while it does
/// (RelinearisationDue), because re-expressing the hose about another steady shape moves the
/// basket and the root by the two linearisations' difference, which a contact or the coupling
/// would feel as a load. Real-time safe.
[[nodiscard]] bool DockingEngaged(const ModalSimState& state) noexcept;

/// The root tension's first-order response at rest in steady air (on the rule the outputs take it
/// on, ModalOutputs), for the reel's implicit law (ModalStep).
struct RootTensionSensitivity {
  ModalStateVector per_state;          ///< to the state (q, q dot) (2n) [N per unit]
  Vec3 per_force = Vec3::Zero();       ///< to a force on the basket at the coupling point [-]
  double per_root_acceleration = 0.0;  ///< to the root's acceleration along its tangent [N s^2/m]
};

/// The immutable part of a modal simulator (see the file comment), with the operators of its
/// integration method that depend only on the linearisation. Construction is not real-time safe
/// (~30 ms: steady state, bases, linearisation, the method's operators); every const member is
/// thread-safe.
class ModalSimModel {
 public:
  /// Builds steady state, basis and linearisation about `point` from validated `params`. The
  /// forcing is then the departure from `point`: the exit's acceleration minus
  /// g_0 z - point.apparent_gravity_A, the air minus the steady air at the point. `revision` is
  /// the HoseModel revision of this model's description. Throws ConfigError,
  /// std::invalid_argument or std::runtime_error.
  ModalSimModel(const HoseSimParams& params, const LinearisationPoint& point,
                std::uint32_t revision = 1);
  ~ModalSimModel();
  ModalSimModel(const ModalSimModel&) = delete;
  ModalSimModel& operator=(const ModalSimModel&) = delete;

  /// The parameters it was built from.
  [[nodiscard]] const HoseSimParams& params() const noexcept { return params_; }
  /// The point it is linearised about.
  [[nodiscard]] const LinearisationPoint& point() const noexcept { return point_; }
  /// The environment (flow field, exit, frame step).
  [[nodiscard]] const HoseEnvironment& environment() const noexcept { return environment_; }
  /// The linearised hose-basket model (matrices, steady state).
  [[nodiscard]] const ModalModel& hose() const noexcept { return hose_; }
  /// The description an image generator needs (the DDS HoseModel contents).
  [[nodiscard]] const HoseDescriptionData& description() const noexcept { return description_; }
  /// First-order matrix A of y' = A y + g (2n x 2n).
  [[nodiscard]] const Eigen::MatrixXd& first_order_matrix() const noexcept { return a_; }
  /// Frame step [s].
  [[nodiscard]] double dt() const noexcept { return environment_.dt(); }
  /// Number of generalised coordinates n [-].
  [[nodiscard]] int size() const noexcept { return n_; }
  /// Time constant tau of the flight-condition filter [s]: FilterTimeConstant() of the
  /// relinearisation parameters and the lowest damped natural frequency of this model.
  [[nodiscard]] double filter_time_s() const noexcept { return filter_time_s_; }
  /// Steady exit acceleration contained in the point's apparent gravity, in A [m/s^2].
  [[nodiscard]] const Vec3& a_steady_A() const noexcept { return a_steady_A_; }
  /// Docking parameters.
  [[nodiscard]] const DockingParams& docking() const noexcept { return params_.docking; }
  /// Phi: q dot to the basket's (v_0, omega) (exact: x_0 and theta are linear in q).
  [[nodiscard]] const BasketJacobian& basket_jacobian() const noexcept { return phi_; }
  /// P = M^-1 Phi^T (n x 6).
  [[nodiscard]] const BasketResponse& basket_response() const noexcept { return response_; }
  /// The basket's mobility G = Phi M^-1 Phi^T at the coupling point, the exact instantaneous
  /// response of the modal basket (its mass and the hose's participation at the end are in M).
  [[nodiscard]] const BasketMobility& mobility() const noexcept { return mobility_; }
  /// The mobility with the coupling point held (zero translation; rotation about x_0: the Schur
  /// complement G_rr - G_rt G_tt^-1 G_tr).
  [[nodiscard]] const BasketMobility& held_mobility() const noexcept { return held_mobility_; }
  /// The state's one-frame response to a constant unit force at the coupling point along A's
  /// x, y, z and a unit moment about it (2n x 6), measured with this model's own method() from
  /// rest in steady air: the linear model's exact discrete response [m/N, m/(s N), per N m].
  [[nodiscard]] const WrenchResponse& wrench_response() const noexcept { return wrench_response_; }
  /// D_x: the coupling point's position after one frame per unit force (from wrench_response())
  /// [m/N].
  [[nodiscard]] const Mat3& force_response_x() const noexcept { return force_response_x_; }
  /// D_v: its velocity after one frame per unit force [m/(s N)].
  [[nodiscard]] const Mat3& force_response_v() const noexcept { return force_response_v_; }
  /// The steady hose's unit tangent at the root, in A: a reel that has taken hose in retracts
  /// the root against it (ModalStep) [-].
  [[nodiscard]] const Vec3& root_tangent_A() const noexcept { return root_tangent_A_; }
  /// The state's one-frame response to a constant unit acceleration of the root along
  /// root_tangent_A() (2n), measured like wrench_response() [m, m/s per m/s^2].
  [[nodiscard]] const ModalStateVector& root_acceleration_response() const noexcept {
    return root_acceleration_response_;
  }
  /// The root tension's first-order response at rest (central differences at the model's
  /// construction).
  [[nodiscard]] const RootTensionSensitivity& tension_sensitivity() const noexcept {
    return tension_sensitivity_;
  }
  /// How a frame is integrated (params().integrator.method).
  [[nodiscard]] ModalIntegratorMethod method() const noexcept { return params_.integrator.method; }
  /// The precomputed stage operators of the stages method (null for the others).
  [[nodiscard]] const LinearRkOperators* stages() const noexcept { return stages_.get(); }
  /// The one-pass remainder of the stages method (null for the others).
  [[nodiscard]] const ModalRemainder* remainder() const noexcept { return remainder_.get(); }
  /// The held step's maps and remainder (null for the other methods).
  [[nodiscard]] const ModalHeldStep* held() const noexcept { return held_.get(); }

  /// A state at rest at the steady state, time 0, filters at this model's point (allocates: the
  /// turbulence history). Not real-time safe.
  [[nodiscard]] ModalSimState MakeState() const;
  /// The same with the turbulence drawn from `turbulence_seed` instead of the parameters' seed
  /// (the only place the seed enters: one model serves runs over many seeds, each bit-identical
  /// to a run of a model built with that seed). Not real-time safe.
  [[nodiscard]] ModalSimState MakeState(std::uint64_t turbulence_seed) const;
  /// The turbulence seed of the parameters (flow.turbulence.seed) [-].
  [[nodiscard]] std::uint64_t turbulence_seed() const noexcept {
    return environment_.flow().turbulence.params().seed;
  }
  /// The flight condition `state` measured, from its filter's mean (AdvanceFilter with
  /// filter_time_s()): apparent gravity g_0 z - a_A, TAS, sideslip, heading rate and pressure
  /// altitude (ISA density, viscosity), this model's hose length. Real-time safe.
  [[nodiscard]] LinearisationPoint Measured(const ModalSimState& state) const noexcept;
  /// Natural frequencies and damping ratios of the linearised system, lowest first. Not real-time
  /// safe.
  [[nodiscard]] std::vector<LinearMode> Modes() const;

 private:
  void BuildDescription(std::uint32_t revision);
  void BuildBasketResponse();
  void MeasureWrenchResponse();
  void MeasureReelResponse();
  [[nodiscard]] ModalStateVector EndFromRest(ModalSimWorkspace& workspace,
                                             const Eigen::Matrix<double, 6, 1>& wrench,
                                             const Vec3& a_origin_A) const;

  HoseSimParams params_;
  LinearisationPoint point_;
  HoseEnvironment environment_;
  ModalModel hose_;
  int n_ = 0;
  Vec3 a_steady_A_ = Vec3::Zero();
  Eigen::MatrixXd a_;
  double filter_time_s_ = 0.0;
  HoseDescriptionData description_;
  BasketJacobian phi_;
  BasketResponse response_;
  BasketMobility mobility_ = BasketMobility::Zero();
  BasketMobility held_mobility_ = BasketMobility::Zero();
  WrenchResponse wrench_response_;
  Mat3 force_response_x_ = Mat3::Zero();
  Mat3 force_response_v_ = Mat3::Zero();
  Vec3 root_tangent_A_ = Vec3::UnitX();
  ModalStateVector root_acceleration_response_;
  RootTensionSensitivity tension_sensitivity_;
  std::unique_ptr<const LinearRkOperators> stages_;  // stages method
  std::unique_ptr<const ModalRemainder> remainder_;  // stages method
  std::unique_ptr<const ModalHeldStep> held_;        // held method
};

/// Scratch of one stepping thread for one model: the integrator's memory (of the model's method)
/// and every buffer of a step, sized at construction. Not copyable (owns ARKODE memory).
class ModalSimWorkspace {
 public:
  /// Sets the integrator up for `model` (which must outlive the workspace) and takes its
  /// throw-away first step, so that no factorisation happens in real time. Throws
  /// std::invalid_argument or std::runtime_error. Not real-time safe.
  explicit ModalSimWorkspace(const ModalSimModel& model);
  ~ModalSimWorkspace();
  ModalSimWorkspace(const ModalSimWorkspace&) = delete;
  ModalSimWorkspace& operator=(const ModalSimWorkspace&) = delete;

  /// The model this workspace steps.
  [[nodiscard]] const ModalSimModel& model() const noexcept { return *model_; }

  // the buffers of one step, used by ModalStep, ModalOutputs and AdoptModalState only
  std::unique_ptr<ImexIntegrator> integrator;         ///< ARKODE (arkode method; else null)
  std::unique_ptr<LinearRkWorkspace> stages;          ///< stage vectors (stages method; else null)
  std::unique_ptr<ModalRemainderWorkspace> one_pass;  ///< one-pass kinematics (stages; else null)
  std::unique_ptr<ModalHeldStepWorkspace> held;       ///< held step's scratch (held; else null)
  ModalStateVector y_next;                            ///< candidate state of a step
  ModalLoadsInput loads;                              ///< the air and the frame over a step
  ModalShape shape;                                   ///< the hose at the quadrature points
  CoordinateVector remainder;                         ///< explicit remainder R (n)
  CoordinateVector published;                         ///< published coefficients c (n)
  CoordinateVector published_rate;                    ///< their rates c dot (n)
  ModalStateVector y_display;  ///< what the outputs show (2n); the strain fit in AdoptModalState
  std::array<Vec3, kMaxFlowPoints> points{};       ///< where the air is sampled, in A [m]
  std::array<Vec3, kMaxFlowPoints> air_samples{};  ///< the air there, in A [m/s]
  EnvironmentWorkspace environment;                ///< the flow field's scratch
  CoordinateVector acceleration;                   ///< q ddot without contact (n)
  DockingInputs docking_in;                        ///< the docking step's inputs
  DockingState docking_next;                       ///< the docking state after the step
  DockingWorkspace docking;                        ///< its scratch
  DockingOutputs docking_out;                      ///< its outputs

 private:
  const ModalSimModel* model_;
};

/// Advances `state` (made by `model`) by one frame of model.dt() with the inputs at the start of
/// the frame, using `workspace` (made for `model`), by the model's method(). A step that would
/// make the state non-finite or leave the valid range is rejected and leaves the state unchanged
/// but for its status.
/// Real-time safe: no allocation, no exception, no I/O.
SimStatus ModalStep(const ModalSimModel& model, ModalSimState& state, ModalSimWorkspace& workspace,
                    const SimInputs& inputs) noexcept;

/// The outputs of `state`: the published coefficients (ModalModel::PublishedCoefficients, for
/// every method), basket pose and velocities in W and A, and the root tension by the axial force
/// balance (ModalModel::RootTension) in the air and frame motion of the last step, on the
/// model's rule (on the remainder's rule for the held method, whose air is sampled there).
/// Real-time safe.
void ModalOutputs(const ModalSimModel& model, const ModalSimState& state,
                  ModalSimWorkspace& workspace, SimOutputs& outputs) noexcept;

/// Continues in `to` (a state of `to_model`) from `from` (a state of `from_model`, a model of the
/// same parameters, usually at another point): time, frame, environment and filter states
/// carried over, hose and basket re-expressed in `to_model`'s coordinates
/// (ModalModel::AdoptCoordinates: same physical positions and velocities, projected; a different
/// length keeps the coefficients in u = s/L). The strain fit's correction moves the hose along
/// its tangent (the two linear models' second-order strains differ); the outputs show it faded
/// in over relinearisation.blend_s (ModalSimState::display_offset, with what is left of an
/// earlier fade), while the state and the root tension take it at once. Real-time safe when
/// `to` already has its sizes.
void AdoptModalState(const ModalSimModel& to_model, ModalSimState& to,
                     ModalSimWorkspace& to_workspace, const ModalSimModel& from_model,
                     const ModalSimState& from) noexcept;

/// The modal simulator: one model (possibly shared), one state, one workspace (see
/// core/sim/simulator.hpp for the real-time contract).
class ModalSimulator final : public RealTimeSimulator {
 public:
  /// Linearised about the configured point (ConfiguredLinearisationPoint(params)). Throws
  /// ConfigError or std::runtime_error. Not real-time safe.
  explicit ModalSimulator(const HoseSimParams& params);
  /// Linearised about `point`, describing itself as revision `revision`. Throws. Not real-time
  /// safe (~30 ms).
  ModalSimulator(const HoseSimParams& params, const LinearisationPoint& point,
                 std::uint32_t revision = 1);
  /// Steps its own state and workspace against `model`, which it shares. Throws. Not real-time
  /// safe.
  explicit ModalSimulator(const std::shared_ptr<const ModalSimModel>& model);
  /// The same with the turbulence drawn from `turbulence_seed` (ModalSimModel::MakeState(seed)),
  /// also after Reset(). Throws. Not real-time safe.
  ModalSimulator(std::shared_ptr<const ModalSimModel> model, std::uint64_t turbulence_seed);
  ~ModalSimulator() override;
  ModalSimulator(const ModalSimulator&) = delete;
  ModalSimulator& operator=(const ModalSimulator&) = delete;

  SimStatus Step(const SimInputs& inputs) noexcept override;
  [[nodiscard]] const SimOutputs& outputs() const noexcept override { return outputs_; }
  [[nodiscard]] double dt() const noexcept override { return model_->dt(); }
  void Reset() override;
  void ShapeA(int count, Vec3* points_A) const override;
  [[nodiscard]] const char* name() const noexcept override { return "modal"; }

  /// The description an image generator needs (the DDS HoseModel contents).
  [[nodiscard]] const HoseDescriptionData& description() const noexcept {
    return model_->description();
  }
  /// A state to hand to Snapshot()/Restore() (allocates: call at start-up). Not real-time safe.
  [[nodiscard]] ModalSimState MakeState() const { return state_; }
  /// Copies the current state into `state` (made by MakeState()). Real-time safe.
  void Snapshot(ModalSimState& state) const noexcept { state = state_; }
  /// Continues from `state` (made by MakeState() of this simulator). Real-time safe.
  void Restore(const ModalSimState& state) noexcept;
  /// The current state.
  [[nodiscard]] const ModalSimState& state() const noexcept { return state_; }
  /// Natural frequencies and damping ratios of the linearised system. Not real-time safe.
  [[nodiscard]] std::vector<LinearMode> Modes() const { return model_->Modes(); }
  /// The linearised hose-basket model (matrices, steady state) for analysis and tests.
  [[nodiscard]] const ModalModel& model() const noexcept { return model_->hose(); }
  /// The whole immutable model.
  [[nodiscard]] const ModalSimModel& sim_model() const noexcept { return *model_; }
  /// The model, shared.
  [[nodiscard]] const std::shared_ptr<const ModalSimModel>& shared_model() const noexcept {
    return model_;
  }
  /// The point this simulator is linearised about.
  [[nodiscard]] const LinearisationPoint& point() const noexcept { return model_->point(); }
  /// The flight condition measured now (ModalSimModel::Measured). Real-time safe.
  [[nodiscard]] LinearisationPoint MeasuredLinearisationPoint() const noexcept {
    return model_->Measured(state_);
  }
  /// Continues from the state of `previous` (AdoptModalState), the outputs recomputed; the
  /// description keeps this model's revision. Real-time safe (no allocation: the state and
  /// scratch are sized at construction).
  void AdoptState(const ModalSimulator& previous) noexcept;

 private:
  std::shared_ptr<const ModalSimModel> model_;
  std::uint64_t turbulence_seed_;
  std::unique_ptr<ModalSimWorkspace> workspace_;
  ModalSimState state_;
  SimOutputs outputs_;
};

}  // namespace aar
