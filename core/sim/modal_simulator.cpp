#include "core/sim/modal_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "core/atmosphere/isa.hpp"
#include "core/hose/modal_model.hpp"
#include "core/hose/modal_remainder.hpp"
#include "core/sim/modal_held_step.hpp"
#include "core/sim/reference_simulator.hpp"
#include "core/sim/relinearising_simulator.hpp"
#include "core/solver/imex_integrator.hpp"
#include "core/solver/linear_rk.hpp"

namespace aar {
namespace {

/// Largest coupling-point excursion from the steady position accepted, as a share of L [-].
constexpr double kMaxExcursionShare = 0.5;
/// Largest basket rotation from trim accepted [rad].
constexpr double kMaxBasketRotation = 1.2;

}  // namespace

SteadyStateResult SolveConfiguredSteadyState(const Config& config, const SteadyStateParams& params,
                                             const HoseEnvironment& configured) {
  return SolveSteadyStateAt(config, params, configured, SteadyFlightInputs(config).tanker);
}

SteadyStateResult SolveSteadyStateAt(const Config& config, const SteadyStateParams& params,
                                     const HoseEnvironment& configured,
                                     const AircraftKinematics& tanker) {
  // the steady state sees the mean field: turbulence is a departure from it
  Config calm_config = config;
  calm_config.flow.turbulence.enabled = false;
  const HoseEnvironment calm_environment(calm_config);
  const HoseEnvironment& environment =
      configured.flow().turbulence_enabled ? calm_environment : configured;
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
  const SteadyWind wind = [&](const Vec3& p_A) {
    Vec3 air = Vec3::Zero();
    environment.Air(level, frame, calm, std::span<const Vec3>(&p_A, 1), std::span<Vec3>(&air, 1),
                    false);
    // a point fixed in the turning frame A moves through the air at w_A x p
    if (frame.w_A.z() != 0.0) air -= frame.w_A.cross(p_A);
    return Vec3(air - free_A + free_offset);
  };
  SteadyStateResult r = SolveFreeSteadyState(params, wind);
  if (!r.ok()) {
    throw std::runtime_error("steady state of " + config.source + ": " + r.message);
  }
  return r;
}

SteadyStateParams SteadyStateParamsAt(const Config& config, const LinearisationPoint& point) {
  SteadyStateParams p = SteadyStateParamsFromConfig(config);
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

const char* SimStatusName(SimStatus status) noexcept {
  switch (status) {
    case SimStatus::kOk:
      return "ok";
    case SimStatus::kNonFinite:
      return "non_finite";
    case SimStatus::kOutOfRange:
      return "out_of_range";
    case SimStatus::kSolverFailure:
      return "solver_failure";
    case SimStatus::kBadInput:
      return "bad_input";
  }
  return "unknown";
}

/// Modal parameters at `point` (the configuration's, with the point's steady-state parameters).
ModalModelParams ModalModelParamsAt(const Config& config, const LinearisationPoint& point) {
  ModalModelParams p = ModalModelParamsFromConfig(config);
  p.steady = SteadyStateParamsAt(config, point);
  return p;
}

struct ModalSimulatorImpl {
  ModalSimulatorImpl(const Config& c, const LinearisationPoint& p)
      : config(c),
        point(p),
        params(ModalModelParamsAt(c, p)),
        environment(c),
        model(params, SolveSteadyStateAt(c, params.steady, environment, LinearisationTanker(c, p))),
        n(model.size()),
        a_steady_A(Vec3(0.0, 0.0, kStandardGravity) - p.apparent_gravity_A) {
    // the loads of steady flight, so that the integrator's first (throw-away) step is at rest
    loads = model.steady_air();
    state.y.assign(static_cast<std::size_t>(2 * n), 0.0);
    state.environment = environment.MakeState();
    ResetFilter();
    scratch_y = state.y;
    ImexParams ip;
    ip.dt = 1.0 / c.node.rate_hz;
    ip.implicit_table = c.hose.implicit_table;
    ip.explicit_table = c.hose.explicit_table;
    dt = ip.dt;
    BuildIntegrator(ip);
    BuildDescription();
    UpdateOutputs(frame_at_rest);
  }

  /// The integrator of hose.integrator.method (the steady loads are set).
  void BuildIntegrator(const ImexParams& ip) {
    switch (config.hose.integrator_method) {
      case ModalIntegratorMethod::kArkode:
        integrator = std::make_unique<ImexIntegrator>(model.FirstOrderMatrix(), &Rhs, this, ip);
        break;
      case ModalIntegratorMethod::kStages:
        stages = std::make_unique<LinearRkOperators>(model.FirstOrderMatrix(), ip);
        stages_workspace = std::make_unique<LinearRkWorkspace>(*stages);
        fast_remainder = std::make_unique<ModalRemainder>(model);
        break;
      case ModalIntegratorMethod::kHeld:
        held = std::make_unique<ModalHeldStep>(
            model, environment, ip,
            HeldStepParams{config.hose.remainder_points, config.hose.mean_field_stations});
        held_workspace = std::make_unique<ModalHeldStepWorkspace>(*held);
        break;
    }
  }

  /// Explicit part with the remainder in one pass (ModalRemainder): the same g as Rhs.
  static void StagesRhs(double, const double* y, double* g, void* user) noexcept {
    auto* self = static_cast<ModalSimulatorImpl*>(user);
    const int n = self->n;
    double* r = self->remainder.data();
    self->fast_remainder->Kinematics(y, y + n, self->remainder_workspace);
    self->fast_remainder->Forces(self->remainder_workspace, self->loads, false, r);
    self->fast_remainder->AddLinearPart(y, y + n, r);
    Eigen::Map<Eigen::VectorXd> rv(r, n);
    rv += self->loads.frame_forces.head(n);
    Eigen::Map<Eigen::VectorXd> out(g, 2 * n);
    out.head(n).setZero();
    out.tail(n).noalias() = self->model.mass_inverse() * rv;
  }

  /// The basket of (q, q dot) into shape.x0, x0_dot, axis_D, omega_D: the whole hose with the
  /// ARKODE and stage methods, the basket alone with the held one.
  void BasketShape(const double* q, const double* v) noexcept {
    if (!held) {
      model.Shape(q, v, shape);
      return;
    }
    ModalRemainderWorkspace& ws = held_workspace->remainder;
    held->remainder().Coupling(q, v, ws);
    shape.x0 = ws.x0;
    shape.x0_dot = ws.x0_dot;
    shape.axis_D = ws.axis_D;
    shape.omega_D = ws.omega_D;
  }

  /// Explicit part of y' = A y + g(t, y): g = (0, M^-1 R(q, q dot)).
  static void Rhs(double, const double* y, double* g, void* user) noexcept {
    auto* self = static_cast<ModalSimulatorImpl*>(user);
    const int n = self->n;
    self->model.Remainder(y, y + n, self->loads, self->shape, self->remainder.data());
    Eigen::Map<Eigen::VectorXd> out(g, 2 * n);
    out.head(n).setZero();
    out.tail(n).noalias() = self->model.mass_inverse() * self->remainder.head(n);
  }

  /// The filters start at the model's own point (so that a new model is not re-linearised at once).
  void ResetFilter() noexcept {
    state.filter.a_A = a_steady_A;
    state.filter.true_airspeed_mps = point.true_airspeed_mps;
    state.filter.sideslip_rad = point.sideslip_rad;
    state.filter.pressure_altitude_m = point.pressure_altitude_m;
    state.filter.heading_rate_radps = point.heading_rate_radps;
  }

  /// One backward-Euler step of the filters towards the inputs of this frame.
  void UpdateFilter(const AircraftKinematics& tanker, const HoseFrame& frame) noexcept {
    const double gain = dt / (config.hose.relinearisation.filter_time_s + dt);
    FlightConditionFilter& f = state.filter;
    // the exit's acceleration without w_dot x r: a rotational acceleration (a roll-in's step in
    // roll rate: 8.7 rad/s^2 over one frame at the 12.4 m of the pod) is a transient whose
    // integral is the change of rate, not a flight condition
    const Vec3 r_W = tanker.q_WB * environment.exit_T();
    const Vec3 a_quasi_W = tanker.a_WB + frame.w_WT_W.cross(frame.w_WT_W.cross(r_W));
    f.a_A += gain * (frame.R_WA.transpose() * a_quasi_W - f.a_A);
    f.true_airspeed_mps += gain * (tanker.true_airspeed_mps - f.true_airspeed_mps);
    f.sideslip_rad += gain * (tanker.beta_rad - f.sideslip_rad);
    f.pressure_altitude_m += gain * (tanker.pressure_altitude_m - f.pressure_altitude_m);
    f.heading_rate_radps += gain * (frame.heading_rate - f.heading_rate_radps);
  }

  LinearisationPoint Measured() const noexcept {
    const FlightConditionFilter& f = state.filter;
    const AirProperties air =
        Isa({config.atmosphere.temperature_offset_K, config.atmosphere.density_kg_per_m3},
            f.pressure_altitude_m);
    LinearisationPoint m;
    m.true_airspeed_mps = f.true_airspeed_mps;
    m.pressure_altitude_m = f.pressure_altitude_m;
    m.density_kg_per_m3 = air.density;
    m.viscosity_Pa_s = air.viscosity;
    m.sideslip_rad = f.sideslip_rad;
    m.apparent_gravity_A = Vec3(0.0, 0.0, kStandardGravity) - f.a_A;
    m.heading_rate_radps = f.heading_rate_radps;
    m.hose_length_m = model.params().steady.length;
    return m;
  }

  void Adopt(const ModalSimulatorImpl& previous) noexcept {
    state.time_s = previous.state.time_s;
    state.frame = previous.state.frame;
    state.environment = previous.state.environment;  // same sizes: reuses the storage
    state.filter = previous.state.filter;
    last_frame = previous.last_frame;
    const double* y_prev = previous.state.y.data();
    double* y = state.y.data();
    model.AdoptCoordinates(previous.model, y_prev, y_prev + previous.n, y, y + n, shape);
    description.revision = previous.description.revision + 1;
    UpdateOutputs(last_frame);
    outputs.status = previous.outputs.status;
  }

  void BuildDescription() {
    HoseDescriptionData& d = description;
    d.revision = 1;
    d.length_m = model.params().steady.length;
    d.normal_mode_basis = model.params().basis == ModalBasisKind::kNormalModes;
    d.root_condition = model.params().root;
    d.drogue_radius_m = model.params().steady.drogue.radius;
    d.n_samples = kMaxDescriptionSamples;
    for (int dir = 0; dir < 3; ++dir) {
      const auto dd = static_cast<std::size_t>(dir);
      d.n_modes[dd] = model.functions()[dd];
      for (int k = 0; k < d.n_modes[dd]; ++k) {
        d.beta[dd][static_cast<std::size_t>(k)] = model.bases()[dd].beta(k);
      }
    }
    for (int j = 0; j < d.n_samples; ++j) {
      const auto jj = static_cast<std::size_t>(j);
      const double u = static_cast<double>(j) / (d.n_samples - 1);
      const double s = u * d.length_m;
      d.s_m[jj] = s;
      d.p_ref_A[jj] = model.SteadyPoint(s);
      for (int dir = 0; dir < 3; ++dir) {
        const auto dd = static_cast<std::size_t>(dir);
        d.frame_A[dd][jj] = model.FrameVector(dir, s);
        for (int k = 0; k < d.n_modes[dd]; ++k) {
          d.basis[dd][static_cast<std::size_t>(k)][jj] =
              static_cast<float>(model.BasisValue(dir, k, u));
        }
      }
    }
  }

  void UpdateOutputs(const HoseFrame& frame) noexcept {
    SimOutputs& o = outputs;
    o.sim_time_s = state.time_s;
    o.frame = state.frame;
    o.model_revision = description.revision;
    const double* q = state.y.data();
    const double* v = q + n;
    BasketShape(q, v);
    o.p_WH = frame.p_WH;
    o.q_WA = Quat(frame.R_WA);
    o.v_WH = frame.v_WH;
    int offset = 0;
    for (int dir = 0; dir < 3; ++dir) {
      DirectionCoefficients& c = o.coefficients[static_cast<std::size_t>(dir)];
      c.n = model.functions()[static_cast<std::size_t>(dir)];
      for (int k = 0; k < c.n; ++k) {
        c.c[static_cast<std::size_t>(k)] = q[offset + k];
        c.c_dot[static_cast<std::size_t>(k)] = v[offset + k];
      }
      offset += c.n;
    }
    // basket: trim attitude turned by the rotation coordinates
    const Vec3 theta = q[n - 2] * model.rotation_axes()[0] + q[n - 1] * model.rotation_axes()[1];
    Mat3 R_AD0;
    R_AD0.col(0) = model.trim_axis();
    R_AD0.col(2) = model.rotation_axes()[0];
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
    o.hose_length_m = model.params().steady.length;
    o.tension_root_N = held ? held->RootTension(q) : model.RootTension(q);
    o.coupling = CouplingState::kFree;
  }

  SimStatus Step(const SimInputs& in) noexcept {
    if (!KinematicsFinite(in.tanker) || (in.receiver_present && !KinematicsFinite(in.receiver))) {
      outputs.status = SimStatus::kBadInput;
      return outputs.status;
    }
    const HoseFrame frame = environment.Frame(in.tanker, state.environment);
    if (!in.freeze && held) {
      const SimStatus st = HeldStep(in, frame);
      if (st != SimStatus::kOk) {
        outputs.status = st;
        return outputs.status;
      }
    } else if (!in.freeze) {
      // the air along the hose as it is at the start of the frame, held over the frame
      const double* q = state.y.data();
      model.Shape(q, q + n, shape);
      const int nq = model.points();
      for (int i = 0; i < nq; ++i)
        points[static_cast<std::size_t>(i)] = shape.r[static_cast<std::size_t>(i)];
      points[static_cast<std::size_t>(nq)] = shape.x0;
      const std::span<const Vec3> p(points.data(), static_cast<std::size_t>(nq + 1));
      const std::span<Vec3> air(air_samples.data(), static_cast<std::size_t>(nq + 1));
      if (!environment.Air(in, frame, state.environment, p, air)) {
        outputs.status = SimStatus::kBadInput;
        return outputs.status;
      }
      for (int i = 0; i < nq; ++i)
        loads.air_A[static_cast<std::size_t>(i)] = air_samples[static_cast<std::size_t>(i)];
      loads.air_basket_A = air_samples[static_cast<std::size_t>(nq)];
      // the steady part of the exit's acceleration is in the steady state (apparent gravity)
      loads.a_origin_A = frame.R_WA.transpose() * frame.a_WH - a_steady_A;
      loads.w_A = frame.w_A;
      loads.dw_A = frame.dw_A;
      model.FrameAndContactForces(shape, loads, loads.frame_forces.data());
      loads.density =
          Isa({config.atmosphere.temperature_offset_K, config.atmosphere.density_kg_per_m3},
              in.tanker.pressure_altitude_m)
              .density;
      std::copy(state.y.begin(), state.y.end(), scratch_y.begin());
      const IntegratorStatus st = integrator
                                      ? integrator->Step(state.time_s, scratch_y.data())
                                      : LinearRkStep(*stages, *stages_workspace, state.time_s,
                                                     scratch_y.data(), &StagesRhs, this);
      if (st != IntegratorStatus::kOk) {
        outputs.status =
            st == IntegratorStatus::kNonFinite ? SimStatus::kNonFinite : SimStatus::kSolverFailure;
        return outputs.status;
      }
      if (!Accept()) return outputs.status;
    }
    environment.Advance(frame, state.environment);
    UpdateFilter(in.tanker, frame);
    state.time_s += dt;
    ++state.frame;
    last_frame = frame;
    UpdateOutputs(frame);
    outputs.status = SimStatus::kOk;
    return outputs.status;
  }

  /// Takes scratch_y as the new state unless the basket left the valid range (kOutOfRange).
  bool Accept() noexcept {
    BasketShape(scratch_y.data(), scratch_y.data() + n);
    const double excursion = (shape.x0 - model.steady().p_drogue_A).norm();
    const double rotation = std::hypot(scratch_y[static_cast<std::size_t>(n - 2)],
                                       scratch_y[static_cast<std::size_t>(n - 1)]);
    if (!(excursion < kMaxExcursionShare * model.params().steady.length) ||
        !(rotation < kMaxBasketRotation)) {
      outputs.status = SimStatus::kOutOfRange;
      return false;
    }
    std::copy(scratch_y.begin(), scratch_y.end(), state.y.begin());
    return true;
  }

  /// The held method's frame: the frame's loads as the other methods take them, the step, and
  /// the range check.
  SimStatus HeldStep(const SimInputs& in, const HoseFrame& frame) noexcept {
    loads.a_origin_A = frame.R_WA.transpose() * frame.a_WH - a_steady_A;
    loads.w_A = frame.w_A;
    loads.dw_A = frame.dw_A;
    loads.density =
        Isa({config.atmosphere.temperature_offset_K, config.atmosphere.density_kg_per_m3},
            in.tanker.pressure_altitude_m)
            .density;
    std::copy(state.y.begin(), state.y.end(), scratch_y.begin());
    const SimStatus st =
        held->Step(*held_workspace, in, frame, state.environment, loads, scratch_y.data());
    if (st != SimStatus::kOk) return st;
    return Accept() ? SimStatus::kOk : outputs.status;
  }

  void Reset() {
    std::fill(state.y.begin(), state.y.end(), 0.0);
    state.time_s = 0.0;
    state.frame = 0;
    state.environment = environment.MakeState();
    ResetFilter();
    last_frame = frame_at_rest;
    UpdateOutputs(frame_at_rest);
    outputs.status = SimStatus::kOk;
  }

  Config config;
  LinearisationPoint point;
  ModalModelParams params;
  HoseEnvironment environment;
  ModalModel model;
  int n = 0;
  Vec3 a_steady_A = Vec3::Zero();  // steady exit acceleration in the apparent gravity [m/s^2]
  double dt = 0.0;                 // frame step [s]
  std::unique_ptr<ImexIntegrator> integrator;  // hose.integrator.method arkode
  std::unique_ptr<LinearRkOperators> stages;   // stages
  std::unique_ptr<LinearRkWorkspace> stages_workspace;
  std::unique_ptr<ModalRemainder> fast_remainder;
  ModalRemainderWorkspace remainder_workspace;
  std::unique_ptr<ModalHeldStep> held;  // held
  std::unique_ptr<ModalHeldStepWorkspace> held_workspace;
  ModalSimState state;
  std::vector<double> scratch_y;
  ModalLoadsInput loads;
  ModalShape shape;
  CoordinateVector remainder = CoordinateVector::Zero(kMaxModalCoordinates);
  std::array<Vec3, kMaxFlowPoints> points{};
  std::array<Vec3, kMaxFlowPoints> air_samples{};
  HoseFrame frame_at_rest;
  HoseFrame last_frame;  // frame A of the last step (outputs of an adopted state)
  SimOutputs outputs;
  HoseDescriptionData description;
};

ModalSimulator::ModalSimulator(const Config& config)
    : ModalSimulator(config, ConfiguredLinearisationPoint(config)) {}

ModalSimulator::ModalSimulator(const Config& config, const LinearisationPoint& point)
    : impl_(std::make_unique<ModalSimulatorImpl>(config, point)) {}

ModalSimulator::~ModalSimulator() = default;

SimStatus ModalSimulator::Step(const SimInputs& inputs) noexcept { return impl_->Step(inputs); }

const SimOutputs& ModalSimulator::outputs() const noexcept { return impl_->outputs; }

double ModalSimulator::dt() const noexcept { return impl_->dt; }

void ModalSimulator::Reset() { impl_->Reset(); }

void ModalSimulator::ShapeA(int count, Vec3* points_A) const {
  const double length = impl_->model.params().steady.length;
  for (int i = 0; i < count; ++i) {
    const double s = count > 1 ? length * i / (count - 1) : 0.0;
    points_A[i] = impl_->model.PointAt(impl_->state.y.data(), s);
  }
}

const HoseDescriptionData& ModalSimulator::description() const noexcept {
  return impl_->description;
}

ModalSimState ModalSimulator::MakeState() const { return impl_->state; }

void ModalSimulator::Snapshot(ModalSimState& state) const noexcept { state = impl_->state; }

void ModalSimulator::Restore(const ModalSimState& state) noexcept { impl_->state = state; }

const ModalModel& ModalSimulator::model() const noexcept { return impl_->model; }

const LinearisationPoint& ModalSimulator::point() const noexcept { return impl_->point; }

LinearisationPoint ModalSimulator::MeasuredLinearisationPoint() const noexcept {
  return impl_->Measured();
}

void ModalSimulator::AdoptState(const ModalSimulator& previous) noexcept {
  impl_->Adopt(*previous.impl_);
}

std::vector<LinearMode> ModalSimulator::Modes() const {
  const ModalModel& m = impl_->model;
  const int n = m.size();
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(m.FirstOrderMatrix());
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

std::unique_ptr<HoseSimulator> MakeHoseSimulator(const Config& config, HoseModelKind kind) {
  switch (kind) {
    case HoseModelKind::kModal:
      if (config.hose.relinearisation.enabled) {
        return std::make_unique<RelinearisingSimulator>(config);
      }
      return std::make_unique<ModalSimulator>(config);
    case HoseModelKind::kReference:
      return std::make_unique<ReferenceSimulator>(config);
  }
  throw std::invalid_argument("unknown hose model kind");
}

}  // namespace aar
