#include "core/sim/modal_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <utility>

#include <Eigen/Eigenvalues>

#include "core/atmosphere/isa.hpp"
#include "core/common/realtime_check.hpp"
#include "core/solver/imex_integrator.hpp"
#include "core/solver/linear_rk.hpp"

namespace aar {
namespace {

/// Largest coupling-point excursion from the steady position accepted, as a share of L [-].
constexpr double kMaxExcursionShare = 0.5;
/// Largest basket rotation from trim accepted [rad].
constexpr double kMaxBasketRotation = 1.2;

/// Explicit part of y' = A y + g(t, y): g = (0, M^-1 R(q, q dot)), for ARKODE (`user` is the
/// workspace).
void ModalRhs(double, const double* y, double* g, void* user) noexcept {
  auto* ws = static_cast<ModalSimWorkspace*>(user);
  const ModalModel& hose = ws->model().hose();
  const int n = hose.size();
  hose.Remainder(y, y + n, ws->loads, ws->shape, ws->remainder.data());
  Eigen::Map<Eigen::VectorXd> out(g, 2 * n);
  out.head(n).setZero();
  out.tail(n).noalias() = hose.mass_inverse() * ws->remainder.head(n);
}

/// The same g with the remainder in one pass (ModalRemainder), for LinearRkStep.
void OnePassRhs(double, const double* y, double* g, void* user) noexcept {
  auto* ws = static_cast<ModalSimWorkspace*>(user);
  const ModalSimModel& model = ws->model();
  const ModalRemainder& remainder = *model.remainder();
  const int n = model.size();
  double* r = ws->remainder.data();
  remainder.Kinematics(y, y + n, *ws->one_pass);
  remainder.Forces(*ws->one_pass, ws->loads, false, r);
  remainder.AddLinearPart(y, y + n, r);
  Eigen::Map<Eigen::VectorXd> rv(r, n);
  rv += ws->loads.frame_forces.head(n);
  Eigen::Map<Eigen::VectorXd> out(g, 2 * n);
  out.head(n).setZero();
  out.tail(n).noalias() = model.hose().mass_inverse() * rv;
}

/// The step and tables of `model`'s integration.
ImexParams IntegratorParams(const HoseSimParams& params) {
  ImexParams ip;
  ip.dt = params.environment.dt_s;
  ip.implicit_table = params.integrator.implicit_table;
  ip.explicit_table = params.integrator.explicit_table;
  return ip;
}

/// The basket of (q, q dot) into shape.x0, x0_dot, axis_D, omega_D: with the whole hose for the
/// ARKODE and stages methods, the basket alone for the held one.
void BasketShape(const ModalSimModel& model, ModalSimWorkspace& ws, const double* q,
                 const double* v) noexcept {
  const ModalHeldStep* held = model.held();
  if (held == nullptr) {
    model.hose().Shape(q, v, ws.shape);
    return;
  }
  ModalRemainderWorkspace& rw = ws.held->remainder;
  held->remainder().Coupling(q, v, rw);
  ws.shape.x0 = rw.x0;
  ws.shape.x0_dot = rw.x0_dot;
  ws.shape.axis_D = rw.axis_D;
  ws.shape.omega_D = rw.omega_D;
}

/// The frame's loads of `in`, `frame` that every method takes: the exit's motion and the density.
void FrameLoads(const ModalSimModel& model, const SimInputs& in, const HoseFrame& frame,
                ModalLoadsInput& loads) noexcept {
  // the steady part of the exit's acceleration is in the steady state (apparent gravity)
  loads.a_origin_A = frame.R_WA.transpose() * frame.a_WH - model.a_steady_A();
  loads.w_A = frame.w_A;
  loads.dw_A = frame.dw_A;
  loads.density = Isa(model.params().atmosphere, in.tanker.pressure_altitude_m).density;
}

/// One frame of the ARKODE or stages method from state.y into ws.y_next: the air along the hose
/// as it is at the start of the frame, held over the frame.
SimStatus StageFrame(const ModalSimModel& model, const ModalSimState& state, ModalSimWorkspace& ws,
                     const SimInputs& in, const HoseFrame& frame) noexcept {
  const ModalModel& hose = model.hose();
  const int n = model.size();
  ModalShape& shape = ws.shape;
  ModalLoadsInput& loads = ws.loads;
  const double* q = state.y.data();
  hose.Shape(q, q + n, shape);
  const int nq = hose.points();
  for (int i = 0; i < nq; ++i) {
    ws.points[static_cast<std::size_t>(i)] = shape.r[static_cast<std::size_t>(i)];
  }
  ws.points[static_cast<std::size_t>(nq)] = shape.x0;
  const std::span<const Vec3> p(ws.points.data(), static_cast<std::size_t>(nq + 1));
  const std::span<Vec3> air(ws.air_samples.data(), static_cast<std::size_t>(nq + 1));
  if (!model.environment().Air(in, frame, state.environment, ws.environment, p, air)) {
    return SimStatus::kBadInput;
  }
  for (int i = 0; i < nq; ++i) {
    loads.air_A[static_cast<std::size_t>(i)] = ws.air_samples[static_cast<std::size_t>(i)];
  }
  loads.air_basket_A = ws.air_samples[static_cast<std::size_t>(nq)];
  FrameLoads(model, in, frame, loads);
  hose.FrameAndContactForces(shape, loads, loads.frame_forces.data());
  ws.y_next = state.y;
  const IntegratorStatus st = ws.integrator
                                  ? ws.integrator->Step(state.time_s, ws.y_next.data())
                                  : LinearRkStep(*model.stages(), *ws.stages, state.time_s,
                                                 ws.y_next.data(), &OnePassRhs, &ws);
  if (st == IntegratorStatus::kOk) return SimStatus::kOk;
  return st == IntegratorStatus::kNonFinite ? SimStatus::kNonFinite : SimStatus::kSolverFailure;
}

/// One frame of the held method from state.y into ws.y_next.
SimStatus HeldFrame(const ModalSimModel& model, const ModalSimState& state, ModalSimWorkspace& ws,
                    const SimInputs& in, const HoseFrame& frame) noexcept {
  FrameLoads(model, in, frame, ws.loads);
  ws.y_next = state.y;
  return model.held()->Step(*ws.held, in, frame, state.environment, ws.loads, ws.y_next.data());
}

/// The filters at the model's own point (so that a new model is not re-linearised at once).
FlightConditionFilter FilterAt(const ModalSimModel& model) noexcept {
  FlightConditionFilter f;
  f.a_A = model.a_steady_A();
  f.true_airspeed_mps = model.point().true_airspeed_mps;
  f.sideslip_rad = model.point().sideslip_rad;
  f.pressure_altitude_m = model.point().pressure_altitude_m;
  f.heading_rate_radps = model.point().heading_rate_radps;
  return f;
}

/// One backward-Euler step of the filters towards the inputs of this frame.
void UpdateFilter(const ModalSimModel& model, const AircraftKinematics& tanker,
                  const HoseFrame& frame, FlightConditionFilter& f) noexcept {
  const double dt = model.dt();
  const double gain = dt / (model.params().relinearisation.filter_time_s + dt);
  // the exit's acceleration without w_dot x r: a rotational acceleration (a roll-in's step in
  // roll rate: 8.7 rad/s^2 over one frame at the 12.4 m of the pod) is a transient whose
  // integral is the change of rate, not a flight condition
  const Vec3 r_W = tanker.q_WB * model.environment().exit_T();
  const Vec3 a_quasi_W = tanker.a_WB + frame.w_WT_W.cross(frame.w_WT_W.cross(r_W));
  f.a_A += gain * (frame.R_WA.transpose() * a_quasi_W - f.a_A);
  f.true_airspeed_mps += gain * (tanker.true_airspeed_mps - f.true_airspeed_mps);
  f.sideslip_rad += gain * (tanker.beta_rad - f.sideslip_rad);
  f.pressure_altitude_m += gain * (tanker.pressure_altitude_m - f.pressure_altitude_m);
  f.heading_rate_radps += gain * (frame.heading_rate - f.heading_rate_radps);
}

/// Modal parameters at `point` (those of `params`, with the point's steady-state parameters).
ModalModelParams ModalModelParamsAt(const HoseSimParams& params, const LinearisationPoint& point) {
  ModalModelParams p = params.modal;
  p.steady = SteadyStateParamsAt(params, point);
  return p;
}

}  // namespace

SteadyStateResult SolveSteadyStateAt(const SteadyStateParams& params,
                                     const HoseEnvironment& configured,
                                     const AircraftKinematics& tanker, const std::string& source) {
  // the steady state sees the mean field: turbulence is a departure from it
  EnvironmentParams calm_params = configured.params();
  calm_params.flow.turbulence_enabled = false;
  const HoseEnvironment environment(std::move(calm_params));
  SimInputs level;
  level.tanker = tanker;
  const HoseFrame frame = environment.Frame(level.tanker, environment.MakeState());
  const EnvironmentState calm;
  const Vec3 free_A = frame.R_TA.transpose() *
                      (-tanker.true_airspeed_mps *
                       Vec3(std::cos(level.tanker.alpha_rad) * std::cos(level.tanker.beta_rad),
                            std::sin(level.tanker.beta_rad),
                            std::sin(level.tanker.alpha_rad) * std::cos(level.tanker.beta_rad)));
  // the solver adds the free stream -V (cos beta, sin beta, 0); in a bank with an angle of attack
  // frame A (the nose's levelled heading) is yawed against the flight path by
  // atan(sin(phi) tan(alpha)) (0.78 deg at 15 deg and 3 deg), so the air has a share across A's x
  // axis that the wind increment must carry (zero to round-off in level flight, where it is left
  // out so that the configured steady state keeps its bits)
  const Vec3 u_solver =
      -params.airspeed * Vec3(std::cos(params.sideslip), std::sin(params.sideslip), 0.0);
  constexpr double kFreeStreamShare = 1e-9;  // far above the round-off of free_A [-]
  const Vec3 free_offset = (free_A - u_solver).norm() > kFreeStreamShare * params.airspeed
                               ? Vec3(free_A - u_solver)
                               : Vec3::Zero();
  auto scratch = std::make_unique<EnvironmentWorkspace>();
  const SteadyWind wind = [&](const Vec3& p_A) {
    Vec3 air = Vec3::Zero();
    environment.Air(level, frame, calm, *scratch, std::span<const Vec3>(&p_A, 1),
                    std::span<Vec3>(&air, 1), false);
    // a point fixed in the turning frame A moves through the air at w_A x p
    if (frame.w_A.z() != 0.0) air -= frame.w_A.cross(p_A);
    return Vec3(air - free_A + free_offset);
  };
  SteadyStateResult r = SolveFreeSteadyState(params, wind);
  if (!r.ok()) throw std::runtime_error("steady state of " + source + ": " + r.message);
  return r;
}

SteadyStateParams SteadyStateParamsAt(const HoseSimParams& params,
                                      const LinearisationPoint& point) {
  SteadyStateParams p = params.modal.steady;
  p.length = point.hose_length_m;
  p.airspeed = point.true_airspeed_mps;
  p.sideslip = point.sideslip_rad;
  p.air = {point.density_kg_per_m3, point.viscosity_Pa_s};
  // the steady state is free of turbulence and contact but turns with A (SolveSteadyStateAt)
  const Vec3& g = point.apparent_gravity_A;
  if (g.x() == 0.0 && g.y() == 0.0 && g.z() > 0.0) {
    // straight along z: exactly the scalar gravity of the configured point
    p.gravity = g.z();
    p.gravity_direction_A = Vec3::UnitZ();
  } else {
    p.gravity = g.norm();
    p.gravity_direction_A = g / p.gravity;
  }
  return p;
}

ModalSimModel::ModalSimModel(const HoseSimParams& params, const LinearisationPoint& point,
                             std::uint32_t revision)
    : params_(params),
      point_(point),
      environment_(params.environment),
      hose_([&] {
        const ModalModelParams p = ModalModelParamsAt(params, point);
        return ModalModel(
            p, SolveSteadyStateAt(p.steady, environment_, LinearisationTanker(params.flight, point),
                                  params.source));
      }()),
      n_(hose_.size()),
      a_steady_A_(Vec3(0.0, 0.0, kStandardGravity) - point.apparent_gravity_A),
      a_(hose_.FirstOrderMatrix()) {
  BuildDescription(revision);
  const ModalIntegratorParams& integrator = params.integrator;
  switch (integrator.method) {
    case ModalIntegratorMethod::kArkode:
      break;
    case ModalIntegratorMethod::kStages:
      stages_ = std::make_unique<const LinearRkOperators>(a_, IntegratorParams(params));
      remainder_ = std::make_unique<const ModalRemainder>(hose_);
      break;
    case ModalIntegratorMethod::kHeld:
      held_ = std::make_unique<const ModalHeldStep>(
          hose_, environment_, IntegratorParams(params),
          HeldStepParams{integrator.remainder_points, integrator.mean_field_stations});
      break;
  }
}

ModalSimModel::~ModalSimModel() = default;

void ModalSimModel::BuildDescription(std::uint32_t revision) {
  HoseDescriptionData& d = description_;
  const ModalModel& m = hose_;
  d.revision = revision;
  d.length_m = m.params().steady.length;
  d.normal_mode_basis = m.params().basis == ModalBasisKind::kNormalModes;
  d.root_condition = m.params().root;
  d.drogue_radius_m = m.params().steady.drogue.radius;
  d.n_samples = kMaxDescriptionSamples;
  for (int dir = 0; dir < 3; ++dir) {
    const auto dd = static_cast<std::size_t>(dir);
    d.n_modes[dd] = m.functions()[dd];
    for (int k = 0; k < d.n_modes[dd]; ++k) {
      d.beta[dd][static_cast<std::size_t>(k)] = m.bases()[dd].beta(k);
    }
  }
  for (int j = 0; j < d.n_samples; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    const double u = static_cast<double>(j) / (d.n_samples - 1);
    const double s = u * d.length_m;
    d.s_m[jj] = s;
    d.p_ref_A[jj] = m.SteadyPoint(s);
    for (int dir = 0; dir < 3; ++dir) {
      const auto dd = static_cast<std::size_t>(dir);
      d.frame_A[dd][jj] = m.FrameVector(dir, s);
      for (int k = 0; k < d.n_modes[dd]; ++k) {
        d.basis[dd][static_cast<std::size_t>(k)][jj] = static_cast<float>(m.BasisValue(dir, k, u));
      }
    }
  }
}

ModalSimState ModalSimModel::MakeState() const {
  ModalSimState s;
  s.y = ModalStateVector::Zero(2 * n_);
  s.environment = environment_.MakeState();
  s.filter = FilterAt(*this);
  s.frame_A = HoseFrame{};  // no step yet: the outputs place the hose in A's axes at the origin
  return s;
}

LinearisationPoint ModalSimModel::Measured(const ModalSimState& state) const noexcept {
  const FlightConditionFilter& f = state.filter;
  const AirProperties air = Isa(params_.atmosphere, f.pressure_altitude_m);
  LinearisationPoint m;
  m.true_airspeed_mps = f.true_airspeed_mps;
  m.pressure_altitude_m = f.pressure_altitude_m;
  m.density_kg_per_m3 = air.density;
  m.viscosity_Pa_s = air.viscosity;
  m.sideslip_rad = f.sideslip_rad;
  m.apparent_gravity_A = Vec3(0.0, 0.0, kStandardGravity) - f.a_A;
  m.heading_rate_radps = f.heading_rate_radps;
  m.hose_length_m = hose_.params().steady.length;
  return m;
}

std::vector<LinearMode> ModalSimModel::Modes() const {
  const ModalModel& m = hose_;
  const int n = m.size();
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(a_);
  std::vector<LinearMode> modes;
  const int n_t = m.functions()[0];
  const int n_n = m.functions()[1];
  for (int i = 0; i < 2 * n; ++i) {
    const std::complex<double> lambda = solver.eigenvalues()(i);
    if (lambda.imag() < 0.0) continue;  // one of each conjugate pair
    const double omega_n = std::abs(lambda);
    if (omega_n < 1e-9) continue;  // neutral rigid motion
    LinearMode mode;
    mode.frequency_hz = omega_n / (2.0 * M_PI);
    mode.damping_ratio = -lambda.real() / omega_n;
    // kinetic-energy shares of the displacement part of the eigenvector
    const Eigen::VectorXcd v = solver.eigenvectors().col(i).head(n);
    double total = 0.0, tangent = 0.0, binormal = 0.0;
    for (int j = 0; j < n; ++j) {
      const double e = std::norm(v(j)) * m.mass()(j, j);
      total += e;
      if (j < n_t) tangent += e;
      if (j >= n_t + n_n && j < n - 2) binormal += e;
      // the basket's first rotation axis lies in the vertical plane of its axis: turning about it
      // yaws the basket out of the plane of a planar steady shape
      if (j == n - 2) binormal += e;
    }
    mode.in_plane = binormal < 0.5 * total;
    mode.tangent_share = total > 0.0 ? tangent / total : 0.0;
    modes.push_back(mode);
  }
  std::sort(modes.begin(), modes.end(), [](const LinearMode& a, const LinearMode& b) {
    return a.frequency_hz < b.frequency_hz;
  });
  return modes;
}

ModalSimWorkspace::ModalSimWorkspace(const ModalSimModel& model)
    : y_next(ModalStateVector::Zero(2 * model.size())),
      remainder(CoordinateVector::Zero(kMaxModalCoordinates)),
      published(CoordinateVector::Zero(kMaxModalCoordinates)),
      published_rate(CoordinateVector::Zero(kMaxModalCoordinates)),
      model_(&model) {
  // the loads of steady flight, so that the integrator's first (throw-away) step is at rest
  loads = model.hose().steady_air();
  switch (model.method()) {
    case ModalIntegratorMethod::kArkode:
      integrator = std::make_unique<ImexIntegrator>(model.first_order_matrix(), &ModalRhs, this,
                                                    IntegratorParams(model.params()));
      break;
    case ModalIntegratorMethod::kStages:
      stages = std::make_unique<LinearRkWorkspace>(*model.stages());
      one_pass = std::make_unique<ModalRemainderWorkspace>();
      break;
    case ModalIntegratorMethod::kHeld:
      held = std::make_unique<ModalHeldStepWorkspace>(*model.held());
      break;
  }
}

ModalSimWorkspace::~ModalSimWorkspace() = default;

void ModalOutputs(const ModalSimModel& model, const ModalSimState& state,
                  ModalSimWorkspace& workspace, SimOutputs& o) noexcept {
  const ModalModel& hose = model.hose();
  const HoseFrame& frame = state.frame_A;
  const int n = model.size();
  ModalShape& shape = workspace.shape;
  o.sim_time_s = state.time_s;
  o.frame = state.frame;
  o.model_revision = model.description().revision;
  o.status = state.status;
  const double* q = state.y.data();
  const double* v = q + n;
  // the hose on the rule its air was sampled on (the held step's remainder rule, else the
  // model's), for the root tension; the basket is the same on either rule
  const ModalHeldStep* held = model.held();
  const ModalModel& tension_model = held != nullptr ? held->remainder_model() : hose;
  const ModalLoadsInput& loads = held != nullptr ? workspace.held->loads : workspace.loads;
  tension_model.Shape(q, v, shape, held == nullptr);
  o.p_WH = frame.p_WH;
  o.q_WA = Quat(frame.R_WA);
  o.v_WH = frame.v_WH;
  // the coefficients an image generator reads (the companions' motion in the tangent ones)
  hose.PublishedCoefficients(q, workspace.published.data());
  hose.PublishedCoefficients(v, workspace.published_rate.data());
  int offset = 0;
  for (int dir = 0; dir < 3; ++dir) {
    DirectionCoefficients& c = o.coefficients[static_cast<std::size_t>(dir)];
    c.n = hose.functions()[static_cast<std::size_t>(dir)];
    for (int k = 0; k < c.n; ++k) {
      c.c[static_cast<std::size_t>(k)] = workspace.published(offset + k);
      c.c_dot[static_cast<std::size_t>(k)] = workspace.published_rate(offset + k);
    }
    offset += c.n;
  }
  // basket: trim attitude turned by the rotation coordinates
  const Vec3 theta = q[n - 2] * hose.rotation_axes()[0] + q[n - 1] * hose.rotation_axes()[1];
  Mat3 R_AD0;
  R_AD0.col(0) = hose.trim_axis();
  R_AD0.col(2) = hose.rotation_axes()[0];
  R_AD0.col(1) = R_AD0.col(2).cross(R_AD0.col(0));
  const double angle = theta.norm();
  const Mat3 turn =
      angle > 0.0 ? Mat3(Eigen::AngleAxisd(angle, theta / angle)) : Mat3(Mat3::Identity());
  const Mat3 R_WD = frame.R_WA * turn * R_AD0;
  o.p_AD = shape.x0;
  o.p_WD = frame.p_WH + frame.R_WA * shape.x0;
  o.v_WD = frame.v_WH + frame.R_WA * (shape.x0_dot + frame.w_A.cross(shape.x0));
  o.q_WD = Quat(R_WD);
  o.w_WD_D = R_WD.transpose() * (frame.R_WA * (frame.w_A + shape.omega_D));
  o.hose_length_m = hose.params().steady.length;
  // the axial force balance at the end of the step, in the air and frame motion of the step
  o.tension_root_N = tension_model.RootTension(shape, q, loads);
  o.coupling = CouplingState::kFree;
}

SimStatus ModalStep(const ModalSimModel& model, ModalSimState& state, ModalSimWorkspace& ws,
                    const SimInputs& in) noexcept {
  const RealTimeSection real_time;
  if (&ws.model() != &model || state.y.size() != 2 * model.size()) {
    state.status = SimStatus::kBadInput;
    return state.status;
  }
  if (!KinematicsFinite(in.tanker) || (in.receiver_present && !KinematicsFinite(in.receiver))) {
    state.status = SimStatus::kBadInput;
    return state.status;
  }
  const ModalModel& hose = model.hose();
  const HoseEnvironment& environment = model.environment();
  const int n = model.size();
  const HoseFrame frame = environment.Frame(in.tanker, state.environment);
  if (!in.freeze) {
    const SimStatus st = model.held() ? HeldFrame(model, state, ws, in, frame)
                                      : StageFrame(model, state, ws, in, frame);
    if (st != SimStatus::kOk) {
      state.status = st;
      return state.status;
    }
    BasketShape(model, ws, ws.y_next.data(), ws.y_next.data() + n);
    const double excursion = (ws.shape.x0 - hose.steady().p_drogue_A).norm();
    const double rotation = std::hypot(ws.y_next(n - 2), ws.y_next(n - 1));
    if (!(excursion < kMaxExcursionShare * hose.params().steady.length) ||
        !(rotation < kMaxBasketRotation)) {
      state.status = SimStatus::kOutOfRange;
      return state.status;
    }
    state.y = ws.y_next;
  }
  environment.Advance(frame, state.environment);
  UpdateFilter(model, in.tanker, frame, state.filter);
  state.time_s += model.dt();
  ++state.frame;
  state.frame_A = frame;
  state.status = SimStatus::kOk;
  return state.status;
}

void AdoptModalState(const ModalSimModel& to_model, ModalSimState& to, ModalSimWorkspace& ws,
                     const ModalSimModel& from_model, const ModalSimState& from) noexcept {
  to.time_s = from.time_s;
  to.frame = from.frame;
  to.environment = from.environment;  // same sizes: reuses the storage
  to.filter = from.filter;
  to.frame_A = from.frame_A;
  to.status = from.status;
  const double* y_prev = from.y.data();
  double* y = to.y.data();
  to_model.hose().AdoptCoordinates(from_model.hose(), y_prev, y_prev + from_model.size(), y,
                                   y + to_model.size(), ws.shape);
}

ModalSimulator::ModalSimulator(const HoseSimParams& params)
    : ModalSimulator(params, ConfiguredLinearisationPoint(params)) {}

ModalSimulator::ModalSimulator(const HoseSimParams& params, const LinearisationPoint& point,
                               std::uint32_t revision)
    : ModalSimulator(std::make_shared<const ModalSimModel>(params, point, revision)) {}

ModalSimulator::ModalSimulator(std::shared_ptr<const ModalSimModel> model)
    : model_(std::move(model)),
      workspace_(std::make_unique<ModalSimWorkspace>(*model_)),
      state_(model_->MakeState()) {
  ModalOutputs(*model_, state_, *workspace_, outputs_);
}

ModalSimulator::~ModalSimulator() = default;

SimStatus ModalSimulator::Step(const SimInputs& inputs) noexcept {
  const SimStatus status = ModalStep(*model_, state_, *workspace_, inputs);
  if (status == SimStatus::kOk) {
    ModalOutputs(*model_, state_, *workspace_, outputs_);
  } else {
    outputs_.status = status;
  }
  return status;
}

void ModalSimulator::Reset() {
  state_ = model_->MakeState();
  ModalOutputs(*model_, state_, *workspace_, outputs_);
}

void ModalSimulator::Restore(const ModalSimState& state) noexcept {
  state_ = state;
  ModalOutputs(*model_, state_, *workspace_, outputs_);
}

void ModalSimulator::ShapeA(int count, Vec3* points_A) const {
  const ModalModel& hose = model_->hose();
  const double length = hose.params().steady.length;
  for (int i = 0; i < count; ++i) {
    const double s = count > 1 ? length * i / (count - 1) : 0.0;
    points_A[i] = hose.PointAt(state_.y.data(), s);
  }
}

void ModalSimulator::AdoptState(const ModalSimulator& previous) noexcept {
  AdoptModalState(*model_, state_, *workspace_, *previous.model_, previous.state_);
  ModalOutputs(*model_, state_, *workspace_, outputs_);
}

}  // namespace aar
