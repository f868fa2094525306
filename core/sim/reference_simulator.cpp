#include "core/sim/reference_simulator.hpp"

#include <arkode/arkode_arkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/QR>

#include "core/atmosphere/isa.hpp"
#include "core/drogue/basket_body.hpp"
#include "core/hose/modal_model.hpp"
#include "core/hose/reference_model.hpp"
#include "core/sim/hose_environment.hpp"
#include "core/sim/modal_simulator.hpp"
#include "core/solver/sundials_handles.hpp"

namespace aar {
namespace {

/// Largest coupling-point excursion from equilibrium accepted, as a share of L (as the modal
/// simulator) [-].
constexpr double kMaxExcursionShare = 0.5;
/// Newton iterations of the static solve [-].
constexpr int kStaticIterations = 30;
/// Largest internal steps per frame [-].
constexpr long kMaxStepsPerFrame = 100000;

void SilentErrors(int, const char*, const char*, char*, void*) {}

}  // namespace

struct ReferenceSimulatorImpl {
  explicit ReferenceSimulatorImpl(const HoseSimParams& p)
      : params(p),
        environment(p.environment),
        steady(SolveSteadyStateAt(p.modal.steady, environment, SteadyFlightInputs(p.flight).tanker,
                                  p.source)),
        projection(p.modal, steady),
        model(MakeParams(p, steady)),
        n(model.size()),
        environment_workspace(std::make_unique<EnvironmentWorkspace>()) {
    // static equilibrium of the discretised model in steady level flight
    // in the mean field, as the continuous steady state: turbulence is a departure from it
    EnvironmentParams calm_params = p.environment;
    calm_params.flow.turbulence_enabled = false;
    const HoseEnvironment calm_environment(std::move(calm_params));
    const SimInputs level = SteadyFlightInputs(p.flight);
    const HoseFrame frame = calm_environment.Frame(level.tanker, calm_environment.MakeState());
    const EnvironmentState calm = calm_environment.MakeState();
    ReferenceLoadsInput in;
    in.air_A.fill(Vec3::Zero());
    in.density = p.modal.steady.air.density;
    const ReferenceAirSampler sampler = [&](const Vec3* points_A, int count, Vec3* out) {
      return calm_environment.Air(level, frame, calm, *environment_workspace,
                                  std::span<const Vec3>(points_A, static_cast<std::size_t>(count)),
                                  std::span<Vec3>(out, static_cast<std::size_t>(count)));
    };
    y_rest = model.StateOnSteadyShape(steady);
    residual = model.SolveStatic(sampler, in, y_rest, kStaticIterations);
    if (!std::isfinite(residual)) {
      throw std::runtime_error("reference model of " + p.source + ": no static equilibrium");
    }
    BuildProjection();
    y = y_rest;
    loads.air_A.fill(Vec3::Zero());
    BuildIntegrator();
    state_env = environment.MakeState();
    UpdateOutputs(HoseFrame{});
  }

  ReferenceSimulatorImpl(const ReferenceSimulatorImpl&) = delete;
  ReferenceSimulatorImpl& operator=(const ReferenceSimulatorImpl&) = delete;

  static ReferenceModelParams MakeParams(const HoseSimParams& hp, const SteadyStateResult& s) {
    ReferenceModelParams p = hp.reference;
    p.root_tangent_A = s.samples.front().tangent_A;
    return p;
  }

  static int Rhs(sunrealtype, N_Vector yv, N_Vector ydot, void* user) noexcept {
    auto* self = static_cast<ReferenceSimulatorImpl*>(user);
    self->model.Derivative(N_VGetArrayPointer(yv), self->loads, N_VGetArrayPointer(ydot));
    return 0;
  }

  void BuildIntegrator() {
    context_owner = sundials::MakeContext();
    context = context_owner.get();
    y_owner.reset(sundials::Checked(N_VNew_Serial(n, context), "the reference state vector"));
    y_nv = y_owner.get();
    std::copy(y.begin(), y.end(), N_VGetArrayPointer(y_nv));
    arkode_owner.reset(ARKStepCreate(nullptr, &Rhs, 0.0, y_nv, context));
    arkode = arkode_owner.get();
    matrix_owner.reset(
        SUNBandMatrix(n, kReferenceUpperBandwidth, kReferenceLowerBandwidth, context));
    matrix = matrix_owner.get();
    solver_owner.reset(matrix != nullptr ? SUNLinSol_Band(y_nv, matrix, context) : nullptr);
    solver = solver_owner.get();
    const ReferenceIntegratorParams& tol = params.reference_integrator;
    if (arkode == nullptr || matrix == nullptr || solver == nullptr ||
        ARKStepSetUserData(arkode, this) != ARK_SUCCESS ||
        ARKStepSStolerances(arkode, tol.rtol, tol.atol) != ARK_SUCCESS ||
        ARKStepSetLinearSolver(arkode, solver, matrix) != ARK_SUCCESS ||
        ARKStepSetMaxNumSteps(arkode, kMaxStepsPerFrame) != ARK_SUCCESS ||
        ARKStepSetErrHandlerFn(arkode, &SilentErrors, nullptr) != ARK_SUCCESS) {
      throw std::runtime_error("cannot set up the reference model's ARKODE integrator");
    }
  }

  void BuildProjection() {
    const int segments = model.segments();
    const double length = params.modal.steady.length;
    for (int d = 0; d < 3; ++d) {
      const auto dd = static_cast<std::size_t>(d);
      const int nd = projection.functions()[dd];
      Eigen::MatrixXd b(segments, nd);
      frames[dd].resize(static_cast<std::size_t>(segments));
      for (int i = 1; i <= segments; ++i) {
        const double s = i * model.segment_length();
        frames[dd][static_cast<std::size_t>(i - 1)] = projection.FrameVector(d, s);
        for (int k = 0; k < nd; ++k) b(i - 1, k) = projection.BasisValue(d, k, s / length);
      }
      pinv[dd] = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(b).pseudoInverse();
      components[dd] = Eigen::VectorXd::Zero(segments);
      rates[dd] = Eigen::VectorXd::Zero(segments);
      coefficients[dd] = Eigen::VectorXd::Zero(nd);
      coefficient_rates[dd] = Eigen::VectorXd::Zero(nd);
    }
  }

  void UpdateOutputs(const HoseFrame& frame) noexcept {
    SimOutputs& o = outputs;
    o.sim_time_s = time_s;
    o.frame = frame_count;
    o.p_WH = frame.p_WH;
    o.q_WA = Quat(frame.R_WA);
    o.v_WH = frame.v_WH;
    const double* yy = y.data();
    const int segments = model.segments();
    for (int d = 0; d < 3; ++d) {
      const auto dd = static_cast<std::size_t>(d);
      for (int i = 1; i <= segments; ++i) {
        const Vec3& e = frames[dd][static_cast<std::size_t>(i - 1)];
        components[dd](i - 1) = e.dot(model.Node(yy, i) - model.Node(y_rest.data(), i));
        rates[dd](i - 1) = e.dot(model.NodeVelocity(yy, i));
      }
      coefficients[dd].noalias() = pinv[dd] * components[dd];
      coefficient_rates[dd].noalias() = pinv[dd] * rates[dd];
      DirectionCoefficients& c = o.coefficients[dd];
      c.n = static_cast<int>(coefficients[dd].size());
      for (int k = 0; k < c.n; ++k) {
        c.c[static_cast<std::size_t>(k)] = coefficients[dd](k);
        c.c_dot[static_cast<std::size_t>(k)] = coefficient_rates[dd](k);
      }
    }
    const Vec3 x0 = model.Node(yy, segments);
    const Vec3 x0_dot = model.NodeVelocity(yy, segments);
    const Vec3 axis = model.Axis(yy);
    const Vec3 omega = model.AngularVelocity(yy);
    const Mat3 R_WD = frame.R_WA * BasketAxesA(axis);
    o.p_AD = x0;
    o.p_WD = frame.p_WH + frame.R_WA * x0;
    o.v_WD = frame.v_WH + frame.R_WA * (x0_dot + frame.w_A.cross(x0));
    o.q_WD = Quat(R_WD);
    o.w_WD_D = R_WD.transpose() * (frame.R_WA * (frame.w_A + omega));
    o.hose_length_m = params.modal.steady.length;
    o.tension_root_N = model.RootTension(yy);
    o.coupling = CouplingState::kFree;
  }

  SimStatus Step(const SimInputs& in) noexcept {
    if (!KinematicsFinite(in.tanker) || (in.receiver_present && !KinematicsFinite(in.receiver))) {
      outputs.status = SimStatus::kBadInput;
      return outputs.status;
    }
    const HoseFrame frame = environment.Frame(in.tanker, state_env);
    const double dt = environment.dt();
    const double t_end = time_s + dt;
    if (!in.freeze) {
      const int segments = model.segments();
      model.AirPoints(y.data(), points.data());
      const auto count = static_cast<std::size_t>(segments + 1);
      if (!environment.Air(in, frame, state_env, *environment_workspace,
                           std::span<const Vec3>(points.data(), count),
                           std::span<Vec3>(air.data(), count))) {
        outputs.status = SimStatus::kBadInput;
        return outputs.status;
      }
      for (int j = 0; j < segments; ++j) {
        loads.air_A[static_cast<std::size_t>(j)] = air[static_cast<std::size_t>(j)];
      }
      loads.air_basket_A = air[static_cast<std::size_t>(segments)];
      loads.a_origin_A = frame.R_WA.transpose() * frame.a_WH;
      loads.w_A = frame.w_A;
      loads.dw_A = frame.dw_A;
      loads.density = Isa(params.atmosphere, in.tanker.pressure_altitude_m).density;
      double* yv = N_VGetArrayPointer(y_nv);
      std::copy(y.begin(), y.end(), yv);
      double t_reached = time_s;
      const bool ok = ARKStepSetStopTime(arkode, t_end) == ARK_SUCCESS &&
                      ARKStepEvolve(arkode, t_end, y_nv, &t_reached, ARK_NORMAL) >= 0;
      SimStatus status = SimStatus::kOk;
      if (!ok) {
        status = SimStatus::kSolverFailure;
      } else if (!std::all_of(yv, yv + n, [](double v) { return std::isfinite(v); })) {
        status = SimStatus::kNonFinite;
      } else {
        const Vec3 x0(yv[6 * (segments - 1)], yv[6 * (segments - 1) + 1],
                      yv[6 * (segments - 1) + 2]);
        if (!((x0 - model.Node(y_rest.data(), segments)).norm() <
              kMaxExcursionShare * params.modal.steady.length)) {
          status = SimStatus::kOutOfRange;
        }
      }
      if (status != SimStatus::kOk) {
        std::copy(y.begin(), y.end(), yv);
        ARKStepReset(arkode, time_s, y_nv);
        outputs.status = status;
        return status;
      }
      std::copy(yv, yv + n, y.begin());
    } else {
      std::copy(y.begin(), y.end(), N_VGetArrayPointer(y_nv));
      ARKStepReset(arkode, t_end, y_nv);
    }
    environment.Advance(frame, state_env);
    time_s = t_end;
    ++frame_count;
    UpdateOutputs(frame);
    outputs.status = SimStatus::kOk;
    return outputs.status;
  }

  void Reset() {
    y = y_rest;
    time_s = 0.0;
    frame_count = 0;
    state_env = environment.MakeState();
    std::copy(y.begin(), y.end(), N_VGetArrayPointer(y_nv));
    ARKStepReset(arkode, 0.0, y_nv);
    stats_base = RawStats();
    UpdateOutputs(HoseFrame{});
    outputs.status = SimStatus::kOk;
  }

  ReferenceIntegratorStats RawStats() const noexcept {
    ReferenceIntegratorStats s;
    long fe = 0;
    ARKStepGetNumSteps(arkode, &s.steps);
    ARKStepGetNumRhsEvals(arkode, &fe, &s.rhs_evaluations);
    ARKStepGetNumJacEvals(arkode, &s.jacobian_updates);
    return s;
  }

  HoseSimParams params;
  HoseEnvironment environment;
  SteadyStateResult steady;
  ModalModel projection;
  ReferenceModel model;
  int n = 0;
  std::unique_ptr<EnvironmentWorkspace> environment_workspace;  // scratch of the air sampling
  std::vector<double> y_rest, y;
  double residual = 0.0;
  double time_s = 0.0;
  std::uint64_t frame_count = 0;
  EnvironmentState state_env;
  ReferenceLoadsInput loads;
  std::array<Vec3, kMaxFlowPoints> points{};
  std::array<Vec3, kMaxFlowPoints> air{};
  std::array<std::vector<Vec3>, 3> frames;
  std::array<Eigen::MatrixXd, 3> pinv;
  std::array<Eigen::VectorXd, 3> components, rates, coefficients, coefficient_rates;
  SimOutputs outputs;
  ReferenceIntegratorStats stats_base;
  // owners in creation order: members die in reverse order, so ARKStep goes first and the
  // context, which everything was made from, last
  sundials::Context context_owner;
  sundials::Vector y_owner;
  sundials::Matrix matrix_owner;
  sundials::LinearSolver solver_owner;
  sundials::ArkStep arkode_owner;
  SUNContext context = nullptr;
  N_Vector y_nv = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  void* arkode = nullptr;
};

ReferenceSimulator::ReferenceSimulator(const HoseSimParams& params)
    : impl_(std::make_unique<ReferenceSimulatorImpl>(params)) {}

ReferenceSimulator::~ReferenceSimulator() = default;

SimStatus ReferenceSimulator::Step(const SimInputs& inputs) noexcept { return impl_->Step(inputs); }

const SimOutputs& ReferenceSimulator::outputs() const noexcept { return impl_->outputs; }

double ReferenceSimulator::dt() const noexcept { return impl_->environment.dt(); }

void ReferenceSimulator::Reset() { impl_->Reset(); }

void ReferenceSimulator::ShapeA(int count, Vec3* points_A) const {
  const double length = impl_->params.modal.steady.length;
  for (int i = 0; i < count; ++i) {
    const double s = count > 1 ? length * i / (count - 1) : 0.0;
    points_A[i] = impl_->model.PointAt(impl_->y.data(), s);
  }
}

const ReferenceModel& ReferenceSimulator::model() const noexcept { return impl_->model; }

const ModalModel& ReferenceSimulator::projection_model() const noexcept {
  return impl_->projection;
}

const std::vector<double>& ReferenceSimulator::state() const noexcept { return impl_->y; }

const std::vector<double>& ReferenceSimulator::equilibrium() const noexcept {
  return impl_->y_rest;
}

double ReferenceSimulator::static_residual() const noexcept { return impl_->residual; }

ReferenceLoadsInput ReferenceSimulator::SteadyLoads() const {
  const ReferenceSimulatorImpl& r = *impl_;
  EnvironmentParams calm_params = r.params.environment;
  calm_params.flow.turbulence_enabled = false;
  const HoseEnvironment calm(std::move(calm_params));
  const SimInputs level = SteadyFlightInputs(r.params.flight);
  const HoseFrame frame = calm.Frame(level.tanker, calm.MakeState());
  const int segments = r.model.segments();
  std::vector<Vec3> points(static_cast<std::size_t>(segments + 1));
  std::vector<Vec3> air(points.size());
  r.model.AirPoints(r.y_rest.data(), points.data());
  const auto scratch = std::make_unique<EnvironmentWorkspace>();
  if (!calm.Air(level, frame, calm.MakeState(), *scratch, points, air)) {
    throw std::runtime_error("reference model of " + r.params.source +
                             ": the flow field failed at the equilibrium");
  }
  ReferenceLoadsInput in;
  in.air_A.fill(Vec3::Zero());
  for (int j = 0; j < segments; ++j) {
    in.air_A[static_cast<std::size_t>(j)] = air[static_cast<std::size_t>(j)];
  }
  in.air_basket_A = air[static_cast<std::size_t>(segments)];
  in.density = r.params.modal.steady.air.density;
  return in;
}

ReferenceIntegratorStats ReferenceSimulator::stats() const noexcept {
  ReferenceIntegratorStats now = impl_->RawStats();
  now.steps -= impl_->stats_base.steps;
  now.rhs_evaluations -= impl_->stats_base.rhs_evaluations;
  now.jacobian_updates -= impl_->stats_base.jacobian_updates;
  return now;
}

}  // namespace aar
