#include "core/sim/modal_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

#include <Eigen/Eigenvalues>

#include "core/atmosphere/isa.hpp"
#include "core/common/realtime_check.hpp"
#include "core/drogue/basket_body.hpp"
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
  Eigen::Map<Eigen::VectorXd> out(g, 2 * Eigen::Index{n});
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
  Eigen::Map<Eigen::VectorXd> out(g, 2 * Eigen::Index{n});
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

/// The loads of one frame of the ARKODE or stages method at state.y: the hose at the start of
/// the frame in ws.shape, the air along it as it is then (held over the frame) and the frame's
/// loads in ws.loads.
SimStatus StageLoads(const ModalSimModel& model, const ModalSimState& state, ModalSimWorkspace& ws,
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
  return SimStatus::kOk;
}

/// The integrator's status as the simulator's.
SimStatus StatusOf(IntegratorStatus st) noexcept {
  if (st == IntegratorStatus::kOk) return SimStatus::kOk;
  return st == IntegratorStatus::kNonFinite ? SimStatus::kNonFinite : SimStatus::kSolverFailure;
}

/// One frame of the ARKODE or stages method from `y` in place, with the loads in ws.loads.
SimStatus StageStep(const ModalSimModel& model, ModalSimWorkspace& ws, double t,
                    double* y) noexcept {
  return StatusOf(ws.integrator
                      ? ws.integrator->Step(t, y)
                      : LinearRkStep(*model.stages(), *ws.stages, t, y, &OnePassRhs, &ws));
}

/// One frame of the held method from state.y into ws.y_next, with the generalised loads in
/// ws.loads.frame_forces (zero: none) held over the frame.
SimStatus HeldFrame(const ModalSimModel& model, const ModalSimState& state, ModalSimWorkspace& ws,
                    const SimInputs& in, const HoseFrame& frame) noexcept {
  FrameLoads(model, in, frame, ws.loads);
  ws.y_next = state.y;
  return model.held()->Step(*ws.held, in, frame, state.environment, ws.loads, ws.y_next.data());
}

/// A 6-vector of a force (or impulse) and a moment about the coupling point.
using Wrench = Eigen::Matrix<double, 6, 1>;

/// The root tension of the hose whose shape on `tension_model`'s rule is `shape` (coordinates
/// `q`), by the axial force balance in `loads`, with the coupling's force on the basket at the
/// coupling point in it while coupled (the frame's mean force of the last step).
double CoupledRootTension(const ModalModel& tension_model, const ModalShape& shape, const double* q,
                          ModalLoadsInput& loads, const ModalSimState& state) noexcept {
  const bool coupled = state.docking.report.phase == DockingPhase::kCoupled;
  if (coupled) loads.contact_force_A = state.docking.report.contact_force_A;
  const double tension = tension_model.RootTension(shape, q, loads);
  loads.contact_force_A.setZero();  // the frame forces carry the docking loads themselves
  return tension;
}

/// The hose of (q, v) on the rule its air was sampled on, into ws.shape without bending (r'' not
/// set): the held step's remainder rule by its remainder's kinematics, else the model's Shape.
/// What the root tension reads.
void TensionShape(const ModalSimModel& model, ModalSimWorkspace& ws, const double* q,
                  const double* v) noexcept {
  const ModalHeldStep* held = model.held();
  if (held == nullptr) {
    model.hose().Shape(q, v, ws.shape, true);
    return;
  }
  ModalRemainderWorkspace& rw = ws.held->remainder;
  held->remainder().Kinematics(q, v, rw);
  ModalShape& shape = ws.shape;
  for (int i = 0; i < held->remainder().points(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    shape.r[k] = ModalRemainder::Point(rw, i);
    shape.dr_ds[k] = Vec3(rw.dr_ds[0](i), rw.dr_ds[1](i), rw.dr_ds[2](i));
    shape.r_dot[k] = Vec3(rw.r_dot[0](i), rw.r_dot[1](i), rw.r_dot[2](i));
  }
  shape.x0 = rw.x0;
  shape.x0_dot = rw.x0_dot;
  shape.axis_D = rw.axis_D;
  shape.omega_D = rw.omega_D;
}

/// The root tension at the end of the step (state.y) on the rule the step's air was sampled on
/// (the held step's remainder rule, else the model's), the coupling's force in it while coupled;
/// leaves that hose's shape in ws.shape.
double EndRootTension(const ModalSimModel& model, const ModalSimState& state,
                      ModalSimWorkspace& ws) noexcept {
  const ModalHeldStep* held = model.held();
  const ModalModel& tension_model = held != nullptr ? held->remainder_model() : model.hose();
  ModalLoadsInput& loads = held != nullptr ? ws.held->loads : ws.loads;
  const double* q = state.y.data();
  TensionShape(model, ws, q, q + model.size());
  return CoupledRootTension(tension_model, ws.shape, q, loads, state);
}

/// Whether the frame may need the docking step: a receiver is there or the basket is not free.
/// The coordinates (q, q dot) the outputs show while `blend` is under way: the state with the
/// weighted share of its display offset, the positions' fade adding its rate to the velocities.
void ShownState(const ModalSimState& state, const DisplayBlend& blend,
                ModalStateVector& shown) noexcept {
  const Eigen::Index n = state.y.size() / 2;
  shown = state.y + blend.weight * state.display_offset;
  shown.tail(n) += blend.rate_1ps * state.display_offset.head(n);
}

/// Whether the outputs show anything but the state itself (a fade is under way).
bool Blending(const DisplayBlend& blend) noexcept {
  return blend.weight > 0.0 || blend.rate_1ps != 0.0;
}

bool DockingInPlay(const ModalSimState& state, const SimInputs& in) noexcept {
  return AnyReceiver(in) || state.docking.report.phase != DockingPhase::kFree;
}

/// The latched probe of the frame's docking step (nullptr: none latched after it).
const ProbeMotion* LatchedProbe(const ModalSimWorkspace& ws) noexcept {
  const int slot = ws.docking_out.coupled_probe;
  if (slot < 0 || slot >= kMaxDockingProbes) return nullptr;
  return &ws.docking_in.probes[static_cast<std::size_t>(slot)];
}

/// Runs the frame's docking step for every receiver of `in` (ProbesInSlots) against the basket of
/// ws.shape (the frame start). The basket's free accelerations (v_0 dot, omega dot without contact)
/// are `free_acceleration` when given (the held method's mean over its free step), else evaluated
/// at the frame start from the model's remainder in ws.loads (ws.shape is scratch then). The
/// docking state after the frame is left in ws.docking_next, the contact loads (constant over
/// the frame; the coupling spring follows the step, CouplingSpringStage) in `wrench` and the
/// first moments of the impulse in `moments`. Returns whether any load acts.
bool DockingStage(const ModalSimModel& model, const ModalSimState& state, ModalSimWorkspace& ws,
                  const SimInputs& in, const HoseFrame& frame, const Wrench* free_acceleration,
                  Wrench& wrench, Wrench& moments) noexcept {
  const ModalModel& hose = model.hose();
  const DockingParams& docking = model.docking();
  const ModalDockingState& ds = state.docking;
  const bool coupled = ds.report.phase == DockingPhase::kCoupled;
  wrench.setZero();
  moments.setZero();
  ws.docking_next = ds.docking;
  ws.docking_out.events.Clear();
  if (!DockingInPlay(state, in)) {
    ws.docking_out.phase = DockingPhase::kFree;
    ws.docking_out.coupled_receiver_id = 0;
    ws.docking_out.coupled_probe = -1;
    ws.docking_out.captured = false;
    ws.docking_out.release = LatchRelease::kNone;
    return false;
  }
  const int n = model.size();
  const double dt = model.dt();
  const ModalShape& shape = ws.shape;
  DockingInputs& di = ws.docking_in;
  BasketMotion& b = di.basket;
  b.p_AD = shape.x0;
  b.R_AD = BasketAxesA(shape.axis_D);
  b.v_AD = shape.x0_dot;
  b.w_AD_A = shape.omega_D;
  b.mobility = coupled ? model.held_mobility() : model.mobility();
  di.time_s = state.time_s;
  ProbesInSlots(in, frame, docking, SlotIds(ds.docking), ds.docking.latch, di);
  di.coupling_force_on_probe_A = ds.coupling_force_on_probe_A;
  bool near = coupled;
  for (int i = 0; !near && i < di.probe_count; ++i) {
    const ProbeMotion& probe = di.probes[static_cast<std::size_t>(i)];
    near =
        probe.active && ProbeNearBasket(docking, probe, b.p_AD, (probe.v_AP - b.v_AD).norm(), dt);
  }
  if (near && free_acceleration != nullptr) {
    b.a_free_AD = free_acceleration->head<3>();
    b.dw_free_A = free_acceleration->tail<3>();
  } else if (near) {
    // the basket's free accelerations: q ddot = M^-1 (R - K q - C q dot) (ws.shape is scratch
    // from here on)
    const double* q = state.y.data();
    const Eigen::Map<const Eigen::VectorXd> qv(q, n);
    const Eigen::Map<const Eigen::VectorXd> vv(q + n, n);
    hose.Remainder(q, q + n, ws.loads, ws.shape, ws.remainder.data());
    ws.acceleration.head(n).noalias() = ws.remainder.head(n);
    ws.acceleration.head(n).noalias() -= hose.stiffness() * qv;
    ws.acceleration.head(n).noalias() -= hose.damping() * vv;
    ws.remainder.head(n).noalias() = hose.mass_inverse() * ws.acceleration.head(n);
    const Wrench a6 = model.basket_jacobian() * ws.remainder.head(n);
    b.a_free_AD = a6.head<3>();
    b.dw_free_A = a6.tail<3>();
  } else {
    b.a_free_AD.setZero();
    b.dw_free_A.setZero();
  }
  StepDocking(docking, ws.docking_next, ws.docking, di, dt, ws.docking_out);
  const DockingOutputs& out = ws.docking_out;
  const ContactLoads& cl = out.loads;
  if (cl.impulse_A.squaredNorm() > 0.0 || cl.angular_impulse_A.squaredNorm() > 0.0) {
    wrench.head<3>() = cl.force_A;
    wrench.tail<3>() = cl.moment_A;
    moments.head<3>() = cl.impulse_moment_A;
    moments.tail<3>() = cl.angular_impulse_moment_A;
    return true;
  }
  return false;
}

/// The impulse's timing within the frame: the held mean force moves the basket by G J dt / 2 by
/// the frame's end, the sub-stepped contact by G S (docs/docking.md); added to ws.y_next.
void ImpulseTiming(const ModalSimModel& model, ModalSimWorkspace& ws,
                   const Wrench& moments) noexcept {
  const int n = model.size();
  Wrench impulse;
  impulse.head<3>() = ws.docking_out.loads.impulse_A;
  impulse.tail<3>() = ws.docking_out.loads.angular_impulse_A;
  ws.y_next.head(n).noalias() += model.basket_response() * (moments - 0.5 * model.dt() * impulse);
}

/// While the probe stays latched over the whole frame: the coupling spring's constant force over
/// the frame, solved implicitly from the frame's discrete response of the model's method
/// (core/sim/sim_docking.hpp, ModalSimModel::wrench_response) and added to ws.y_next by
/// superposition; added to `wrench` too.
void CouplingSpringStage(const ModalSimModel& model, const ModalSimState& state,
                         ModalSimWorkspace& ws, Wrench& wrench) noexcept {
  const DockingOutputs& out = ws.docking_out;
  const ProbeMotion* latched = LatchedProbe(ws);
  if (out.phase != DockingPhase::kCoupled || out.captured || latched == nullptr ||
      !latched->active) {
    return;
  }
  const ProbeMotion& probe = *latched;
  const ModalDockingState& ds = state.docking;
  const int n = model.size();
  const double dt = model.dt();
  const double t_end = state.time_s + dt;
  Vec3 offset, rate;
  CouplingOffsetAt(ds.coupling_offset_A, t_end - ds.capture_time_s, offset, rate);
  const Vec3 hold_end = probe.p_AP + probe.v_AP * dt + 0.5 * probe.a_AP * dt * dt + offset;
  const Vec3 hold_velocity_end = probe.v_AP + probe.a_AP * dt + rate;
  // the coupling point is linear in q: x_0 = x_0,steady + Phi_t q, as its rate is Phi_t q dot
  const auto phi_t = model.basket_jacobian().topRows<3>();
  const Vec3 x_free = model.hose().steady().p_drogue_A + phi_t * ws.y_next.head(n);
  const Vec3 v_free = phi_t * ws.y_next.tail(n);
  const Mat3 g_tt = model.mobility().topLeftCorner<3, 3>();
  const Vec3 force = ImplicitCouplingForce(
      CouplingSpringFor(model.docking(), g_tt), model.force_response_x(), model.force_response_v(),
      x_free, v_free, hold_end, hold_velocity_end, ds.coupling_preload_A);
  ws.y_next.noalias() += model.wrench_response().leftCols<3>() * force;
  wrench.head<3>() += force;
}

/// The hose's root less the exit for a reel at `reel`.length: the root retracted along the
/// steady root tangent by the hose taken in (zero at the model's length) [m].
Vec3 RootOffsetA(const ModalSimModel& model, const HoseReelState& reel) noexcept {
  return (reel.length - model.hose().length()) * model.root_tangent_A();
}

/// The frame the step integrates in: the exit's, or with the reel in the loop the root's, moving
/// at the reel's rate at the frame start (its change over the frame is ReelStage's).
HoseFrame StepFrame(const ModalSimModel& model, const ModalSimState& state,
                    const HoseFrame& exit_frame) noexcept {
  const ModalDockingState& ds = state.docking;
  if (!ds.reel_in_loop) return exit_frame;
  return RootFrame(exit_frame, RootOffsetA(model, ds.reel), ds.reel.rate * model.root_tangent_A(),
                   Vec3::Zero());
}

/// The root tension at the state `y` [N] on the outputs' rule (EndRootTension) with the force
/// `force_A` [N] on the basket at the coupling point; leaves that hose's shape in ws.shape.
double TensionAt(const ModalSimModel& model, ModalSimWorkspace& ws, const ModalStateVector& y,
                 const Vec3& force_A) noexcept {
  const ModalHeldStep* held = model.held();
  const ModalModel& tension_model = held != nullptr ? held->remainder_model() : model.hose();
  ModalLoadsInput& loads = held != nullptr ? ws.held->loads : ws.loads;
  TensionShape(model, ws, y.data(), y.data() + model.size());
  loads.contact_force_A = force_A;
  const double tension = tension_model.RootTension(ws.shape, y.data(), loads);
  loads.contact_force_A.setZero();
  return tension;
}

/// The reel's rate at the frame's end [m/s] after ReelStage.
struct ReelStep {
  double rate_end = 0.0;    ///< L dot at the frame's end, + paying out [m/s]
  double length_end = 0.0;  ///< L there [m]
  /// the root tension there, to first order in the reel's and the spring's loads about the
  /// tension of the frame without them (NaN: not computed) [N]
  double tension_end_N = std::numeric_limits<double>::quiet_NaN();
};

/// With the reel in the loop, in place of CouplingSpringStage: the reel's law (HoseReelRate) met
/// at the frame's end together with the coupling spring's (while latched). Over the frame the
/// reel's rate goes linearly from L dot_0 to L dot_1 = L dot_0 + beta, so the root accelerates
/// at beta / dt along its tangent, and the end state is
///   y = y_free + W F + r beta / dt
/// (W the wrench response's force columns, r the root's acceleration response); the hold point,
/// in the root's frame, moves by -(beta dt / 2) t_0 and its velocity by -beta t_0. The spring law
/// at the end gives F = F_0 - beta F_1 (ImplicitCouplingForce's system), the root tension at the
/// end is linear in (F, beta) by the model's sensitivities about the tension of y_free,
/// T = T_0' + s beta, and HoseReelRate solves L dot_1 = clamp(g (T - T_s)) with that
/// instantaneous response (a = -s >= 0). Both laws hold at the frame's end (backward Euler on the
/// integrator's own map), so the loop is stable for the stiff response of a held hose to its
/// root (the coupling spring in series with the axial modes) at every frame rate. Adds F and
/// the root's extra acceleration to y_next, F to `wrench`, and the acceleration to the loads
/// the end's tension is read in.
ReelStep ReelStage(const ModalSimModel& model, const ModalSimState& state, ModalSimWorkspace& ws,
                   Wrench& wrench) noexcept {
  const ModalDockingState& ds = state.docking;
  const DockingOutputs& out = ws.docking_out;
  const ProbeMotion* latched = LatchedProbe(ws);
  const bool spring =
      out.phase == DockingPhase::kCoupled && !out.captured && latched != nullptr && latched->active;
  const int n = model.size();
  const double dt = model.dt();
  const Vec3& t0 = model.root_tangent_A();
  const RootTensionSensitivity& ts = model.tension_sensitivity();
  const ModalStateVector& r = model.root_acceleration_response();
  const auto w_force = model.wrench_response().leftCols<3>();
  const auto phi_t = model.basket_jacobian().topRows<3>();
  // the tension's response to the spring's force through the state and directly
  const Eigen::Matrix<double, 1, 3> per_force =
      ts.per_state.transpose() * w_force + ts.per_force.transpose();
  const double per_beta_direct = (ts.per_state.dot(r) + ts.per_root_acceleration) / dt;
  const double t_free = TensionAt(model, ws, ws.y_next, Vec3::Zero());
  Vec3 f0 = Vec3::Zero();
  Vec3 f1 = Vec3::Zero();
  if (spring) {
    const ProbeMotion& probe = *latched;
    const double t_end = state.time_s + dt;
    Vec3 offset, rate;
    CouplingOffsetAt(ds.coupling_offset_A, t_end - ds.capture_time_s, offset, rate);
    const Vec3 hold_end = probe.p_AP + probe.v_AP * dt + 0.5 * probe.a_AP * dt * dt + offset;
    const Vec3 hold_velocity_end = probe.v_AP + probe.a_AP * dt + rate;
    const Vec3 x_free = model.hose().steady().p_drogue_A + phi_t * ws.y_next.head(n);
    const Vec3 v_free = phi_t * ws.y_next.tail(n);
    const Mat3 g_tt = model.mobility().topLeftCorner<3, 3>();
    const CouplingSpring cs = CouplingSpringFor(model.docking(), g_tt);
    f0 = ImplicitCouplingForce(cs, model.force_response_x(), model.force_response_v(), x_free,
                               v_free, hold_end, hold_velocity_end, ds.coupling_preload_A);
    // per unit beta: the hold point's shift less the coupling point's, into the same system
    const Vec3 x_shift = 0.5 * dt * t0 + phi_t * r.head(n) / dt;
    const Vec3 v_shift = t0 + phi_t * r.tail(n) / dt;
    const Mat3 lhs = Mat3::Identity() + cs.stiffness * model.force_response_x() +
                     cs.damping * model.force_response_v();
    f1 = lhs.partialPivLu().solve(cs.stiffness * x_shift + cs.damping * v_shift);
  }
  const double t0_prime = t_free + per_force * f0;
  const double s = per_beta_direct - per_force * f1;
  const HoseReelState& reel = ds.reel;
  const double rate_end =
      HoseReelRate(model.params().reel, reel.length, t0_prime - s * reel.rate, std::max(0.0, -s));
  const double beta = rate_end - reel.rate;
  const Vec3 force = f0 - beta * f1;
  ws.y_next += r * (beta / dt);
  if (spring) {
    ws.y_next.noalias() += w_force * force;
    wrench.head<3>() += force;
  }
  ModalLoadsInput& loads = model.held() != nullptr ? ws.held->loads : ws.loads;
  loads.a_origin_A += (beta / dt) * t0;
  const HoseReelParams& rp = model.params().reel;
  ReelStep step;
  step.rate_end = rate_end;
  step.length_end =
      std::clamp(reel.length + 0.5 * (reel.rate + rate_end) * dt, rp.min_length, rp.max_length);
  step.tension_end_N = t0_prime + s * beta;
  return step;
}

/// Takes the docking step's results into `state` after an accepted step; `shape` is the hose at
/// the frame's end, `wrench` the loads the step applied.
void CommitDocking(const ModalSimModel& model, ModalSimState& state, const ModalSimWorkspace& ws,
                   const ModalShape& shape, const Wrench& wrench) noexcept {
  ModalDockingState& ds = state.docking;
  const DockingOutputs& out = ws.docking_out;
  const double dt = model.dt();
  const bool was_coupled = ds.report.phase == DockingPhase::kCoupled;
  ds.docking = ws.docking_next;
  SimDockingReport& r = ds.report;
  r.phase = out.phase;
  r.coupled_receiver_id = out.phase == DockingPhase::kCoupled ? out.coupled_receiver_id : 0;
  r.contact_force_A = wrench.head<3>();
  r.events = out.events;
  r.counters = ds.docking.counters;
  const ProbeMotion* latched = LatchedProbe(ws);
  if (out.captured && latched != nullptr) {
    const ProbeMotion& probe = *latched;
    const Vec3 probe_end = probe.p_AP + probe.v_AP * dt + 0.5 * probe.a_AP * dt * dt;
    ds.coupling_offset_A = shape.x0 - probe_end;
    ds.capture_time_s = state.time_s + dt;
    ds.coupling_force_on_probe_A.setZero();
    ds.coupling_preload_A.setZero();
  } else if (out.phase == DockingPhase::kCoupled && was_coupled) {
    // the coupling's force on the probe: the spring's on the basket, reversed (contact of the
    // other probes acts on the basket, not on the latched one)
    const ContactLoads& cl = out.loads;
    const Vec3 spring = wrench.head<3>() - cl.force_A;
    ds.coupling_force_on_probe_A = -spring;
    if (latched != nullptr && latched->active) {
      ds.coupling_preload_A = CouplingPreloadAfter(ds.coupling_preload_A, spring, dt);
    }
  } else {
    ds.coupling_force_on_probe_A.setZero();
    ds.coupling_preload_A.setZero();
  }
}

/// The reel's length within which of the model's length it leaves the loop uncoupled [m] (the
/// root then steps by at most this).
constexpr double kReelHomeTolerance_m = 1e-6;

/// After CommitDocking: the reel's length and rate of `step` while it is in the loop; it joins
/// at a capture (from the next frame, at rest) and leaves uncoupled once back at the model's
/// length.
void ReelAfter(const ModalSimModel& model, ModalSimState& state, const ModalSimWorkspace& ws,
               const ReelStep& step) noexcept {
  ModalDockingState& ds = state.docking;
  HoseReelState& reel = ds.reel;
  if (ds.reel_in_loop) {
    reel.length = step.length_end;
    reel.rate = step.rate_end;
  }
  if (ws.docking_out.captured) {
    if (!ds.reel_in_loop) reel.rate = 0.0;
    ds.reel_in_loop = true;
  } else if (ds.reel_in_loop && ds.report.phase != DockingPhase::kCoupled &&
             reel.length >= model.hose().length() - kReelHomeTolerance_m) {
    ds.reel_in_loop = false;
    reel.length = model.hose().length();
    reel.rate = 0.0;
  }
}

/// While coupled, after CommitDocking: the hose-whip monitor (MonitorCoupledSlack) on the root
/// tension at the frame's end (EndRootTension; the coupling's force in the balance) and the latched
/// probe's push-in rate along the steady end tangent, relative to the exit (`root_velocity_A` [m/s]
/// the velocity of the frame's root relative to the exit over the frame); with the reel in the
/// loop the tension is ReelStage's first-order `tension_end_N` [N] (NaN: evaluated here).
void SlackStage(const ModalSimModel& model, ModalSimState& state, ModalSimWorkspace& ws,
                const Vec3& root_velocity_A, double tension_end_N) noexcept {
  ModalDockingState& ds = state.docking;
  if (ds.report.phase != DockingPhase::kCoupled && !ds.reel.coupled) return;
  const ModalModel& hose = model.hose();
  const double dt = model.dt();
  const int n = model.size();
  const ProbeMotion* latched = LatchedProbe(ws);
  SlackMonitorInputs si;
  si.time_s = state.time_s + dt;
  if (std::isnan(tension_end_N)) {
    si.tension_root_N = EndRootTension(model, state, ws);
    si.p_coupling_A = ws.shape.x0;
  } else {
    si.tension_root_N = tension_end_N;
    si.p_coupling_A =
        model.hose().steady().p_drogue_A + model.basket_jacobian().topRows<3>() * state.y.head(n);
  }
  // released this frame: the monitor closes the episode, no probe pushes in
  si.push_in_rate_mps = latched != nullptr
                            ? PushInRate(latched->v_AP + latched->a_AP * dt + root_velocity_A,
                                         hose.FrameVector(0, hose.length()))
                            : 0.0;
  MonitorCoupledSlack(model.params().reel, ds.reel, si, ds.report, ds.docking.counters);
  ds.report.counters = ds.docking.counters;
}

/// The filters at the model's own point (so that a new model is not re-linearised at once).
FlightConditionFilter FilterAt(const ModalSimModel& model) noexcept {
  FlightConditionValues v;
  v.a_A = model.a_steady_A();
  v.true_airspeed_mps = model.point().true_airspeed_mps;
  v.sideslip_rad = model.point().sideslip_rad;
  v.pressure_altitude_m = model.point().pressure_altitude_m;
  v.heading_rate_radps = model.point().heading_rate_radps;
  return FilterAtRest(v);
}

/// One step of the filters towards the inputs of this frame.
void UpdateFilter(const ModalSimModel& model, const AircraftKinematics& tanker,
                  const HoseFrame& frame, FlightConditionFilter& f) noexcept {
  // the exit's acceleration without w_dot x r: a rotational acceleration (a roll-in's step in
  // roll rate: 8.7 rad/s^2 over one frame at the 12.4 m of the pod) is a transient whose
  // integral is the change of rate, not a flight condition
  const Vec3 r_W = tanker.q_WB * model.environment().exit_T();
  const Vec3 a_quasi_W = tanker.a_WB + frame.w_WT_W.cross(frame.w_WT_W.cross(r_W));
  FlightConditionValues u;
  u.a_A = frame.R_WA.transpose() * a_quasi_W;
  u.true_airspeed_mps = tanker.true_airspeed_mps;
  u.sideslip_rad = tanker.beta_rad;
  u.pressure_altitude_m = tanker.pressure_altitude_m;
  u.heading_rate_radps = frame.heading_rate;
  AdvanceFilter(u, model.dt(), model.filter_time_s(), f);
}

/// True when `tension_root_N` [N] lies below the model's slack threshold (SimOutputs).
bool SlackPredicted(const ModalSimModel& model, double tension_root_N) noexcept {
  return tension_root_N <
         model.params().slack_tension_fraction * model.hose().steady().tension_root;
}

/// The lowest damped natural frequency of y' = A y [Hz] (0 when no mode oscillates).
double LowestModeHz(const Eigen::MatrixXd& a) {
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(a, false);
  double lowest = 0.0;
  for (int i = 0; i < a.rows(); ++i) {
    const double f = solver.eigenvalues()(i).imag() / (2.0 * std::numbers::pi);
    if (f > 0.0 && (lowest == 0.0 || f < lowest)) lowest = f;
  }
  return lowest;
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
      a_(hose_.FirstOrderMatrix()),
      filter_time_s_(FilterTimeConstant(params.relinearisation, LowestModeHz(a_))) {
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
  BuildBasketResponse();
  MeasureWrenchResponse();
  MeasureReelResponse();
}

void ModalSimModel::BuildBasketResponse() {
  // x_0 and theta are linear in q, so their rates at q = 0 for unit rates are Phi's columns
  auto shape = std::make_unique<ModalShape>();
  const CoordinateVector zero = CoordinateVector::Zero(n_);
  phi_ = BasketJacobian::Zero(6, n_);
  for (int j = 0; j < n_; ++j) {
    CoordinateVector rate = zero;
    rate(j) = 1.0;
    hose_.Shape(zero.data(), rate.data(), *shape, false);
    phi_.col(j).head<3>() = shape->x0_dot;
    phi_.col(j).tail<3>() = shape->omega_D;
  }
  response_ = hose_.mass_inverse() * phi_.transpose();
  mobility_ = phi_ * response_;
  const Mat3 g_tt = mobility_.topLeftCorner<3, 3>();
  const Eigen::Matrix<double, 3, 3> g_rt = mobility_.bottomLeftCorner<3, 3>();
  held_mobility_.setZero();
  held_mobility_.bottomRightCorner<3, 3>() =
      mobility_.bottomRightCorner<3, 3>() - g_rt * g_tt.inverse() * g_rt.transpose();
}

ModalStateVector ModalSimModel::EndFromRest(ModalSimWorkspace& ws,
                                            const Eigen::Matrix<double, 6, 1>& wrench,
                                            const Vec3& a_origin_A) const {
  // one frame of this model's method from rest in steady air under a constant generalised load:
  // `wrench` at the coupling point and the frame acceleration `a_origin_A` (the held step takes
  // the latter itself, the others as generalised loads at the rest shape)
  ModalLoadsInput& loads = ws.loads;
  loads = hose_.steady_air();
  loads.a_origin_A = a_origin_A;
  loads.frame_forces.head(n_).setZero();
  if (!held_ && a_origin_A.squaredNorm() > 0.0) {
    const CoordinateVector zero = CoordinateVector::Zero(n_);
    hose_.Shape(zero.data(), zero.data(), ws.shape, false);
    hose_.FrameAndContactForces(ws.shape, loads, loads.frame_forces.data());
  }
  loads.frame_forces.head(n_) += phi_.transpose() * wrench;
  ws.y_next.setZero();
  const SimStatus st = held_ ? held_->StepInSteadyAir(*ws.held, loads, ws.y_next.data())
                             : StageStep(*this, ws, 0.0, ws.y_next.data());
  if (st != SimStatus::kOk) {
    throw std::runtime_error("the modal integrator failed on a unit response at rest");
  }
  return ModalStateVector(ws.y_next);
}

void ModalSimModel::MeasureWrenchResponse() {
  // per direction, under a constant force (moment) at the coupling point; the remainder is of
  // second order in a displacement this small, so the response is the linear model's discrete
  // one (the state at rest is zero but for round-off, which the difference removes)
  constexpr double kProbeLoad = 100.0;  // [N or N m]
  ModalSimWorkspace ws(*this);
  const ModalStateVector at_rest = EndFromRest(ws, Wrench::Zero(), Vec3::Zero());
  wrench_response_ = WrenchResponse::Zero(2 * Eigen::Index{n_}, 6);
  for (int i = 0; i < 6; ++i) {
    Wrench wrench = Wrench::Zero();
    wrench(i) = kProbeLoad;
    wrench_response_.col(i) = (EndFromRest(ws, wrench, Vec3::Zero()) - at_rest) / kProbeLoad;
  }
  const auto phi_t = phi_.topRows<3>();
  force_response_x_ = phi_t * wrench_response_.topLeftCorner(n_, 3);
  force_response_v_ = phi_t * wrench_response_.bottomLeftCorner(n_, 3);
}

void ModalSimModel::MeasureReelResponse() {
  root_tangent_A_ = hose_.FrameVector(0, 0.0).normalized();
  ModalSimWorkspace ws(*this);
  constexpr double kProbeAcceleration = 1.0;  // [m/s^2]
  const ModalStateVector at_rest = EndFromRest(ws, Wrench::Zero(), Vec3::Zero());
  root_acceleration_response_ =
      (EndFromRest(ws, Wrench::Zero(), kProbeAcceleration * root_tangent_A_) - at_rest) /
      kProbeAcceleration;
  // the root tension on the outputs' rule in steady air, by central differences (the force
  // balance is linear in the force and the acceleration, smooth in the state)
  const ModalModel& tension_model = held_ ? held_->remainder_model() : hose_;
  ModalLoadsInput& loads = held_ ? ws.held->loads : ws.loads;
  const auto tension = [&](const ModalStateVector& y, const Vec3& force, double a) {
    loads = tension_model.steady_air();
    loads.a_origin_A = a * root_tangent_A_;
    loads.contact_force_A = force;
    TensionShape(*this, ws, y.data(), y.data() + n_);
    return tension_model.RootTension(ws.shape, y.data(), loads);
  };
  constexpr double kStateStep = 1e-5;  // [m, rad, m/s, rad/s]
  constexpr double kForceStep = 10.0;  // [N]
  const ModalStateVector zero = ModalStateVector::Zero(2 * Eigen::Index{n_});
  RootTensionSensitivity& ts = tension_sensitivity_;
  ts.per_state = zero;
  for (Eigen::Index j = 0; j < zero.size(); ++j) {
    ModalStateVector plus = zero;
    ModalStateVector minus = zero;
    plus(j) = kStateStep;
    minus(j) = -kStateStep;
    ts.per_state(j) =
        (tension(plus, Vec3::Zero(), 0.0) - tension(minus, Vec3::Zero(), 0.0)) / (2.0 * kStateStep);
  }
  for (int i = 0; i < 3; ++i) {
    const Vec3 step = kForceStep * Vec3::Unit(i);
    ts.per_force(i) = (tension(zero, step, 0.0) - tension(zero, -step, 0.0)) / (2.0 * kForceStep);
  }
  ts.per_root_acceleration = (tension(zero, Vec3::Zero(), kProbeAcceleration) -
                              tension(zero, Vec3::Zero(), -kProbeAcceleration)) /
                             (2.0 * kProbeAcceleration);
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

ModalSimState ModalSimModel::MakeState() const { return MakeState(turbulence_seed()); }

ModalSimState ModalSimModel::MakeState(std::uint64_t turbulence_seed) const {
  ModalSimState s;
  s.y = ModalStateVector::Zero(2 * Eigen::Index{n_});
  s.display_offset = ModalStateVector::Zero(2 * Eigen::Index{n_});
  s.environment = environment_.MakeState(turbulence_seed);
  s.filter = FilterAt(*this);
  s.frame_A = HoseFrame{};  // no step yet: the outputs place the hose in A's axes at the origin
  s.docking.reel = HoseReelAtTrail(params_.reel);
  return s;
}

LinearisationPoint ModalSimModel::Measured(const ModalSimState& state) const noexcept {
  const FlightConditionValues& f = state.filter.mean;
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
    : y_next(ModalStateVector::Zero(2 * Eigen::Index{model.size()})),
      remainder(CoordinateVector::Zero(kMaxModalCoordinates)),
      published(CoordinateVector::Zero(kMaxModalCoordinates)),
      published_rate(CoordinateVector::Zero(kMaxModalCoordinates)),
      y_display(ModalStateVector::Zero(2 * Eigen::Index{model.size()})),
      acceleration(CoordinateVector::Zero(kMaxModalCoordinates)),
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
  ModalLoadsInput& loads = held != nullptr ? workspace.held->loads : workspace.loads;
  TensionShape(model, workspace, q, v);
  // the axial force balance at the end of the step, in the air and frame motion of the step
  o.tension_root_N = CoupledRootTension(tension_model, shape, q, loads, state);
  o.least_tension_N = o.tension_root_N;  // no tension along the hose is computed per frame
  o.slack_predicted = SlackPredicted(model, o.tension_root_N);
  // what an image generator is shown: the state, or while a re-linearisation's strain fit fades
  // in, the state with what is left of the fit's correction taken out (its rate with it)
  const DisplayBlend blend = DisplayBlendAt(state);
  if (Blending(blend)) {
    ShownState(state, blend, workspace.y_display);
    q = workspace.y_display.data();
    v = q + n;
    BasketShape(model, workspace, q, v);
  }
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
  o.p_AD = frame.root_offset_A + shape.x0;  // from the exit (the hose's coordinates: the root)
  o.p_WD = frame.p_WH + frame.R_WA * shape.x0;
  o.v_WD = frame.v_WH + frame.R_WA * (shape.x0_dot + frame.w_A.cross(shape.x0));
  o.q_WD = Quat(R_WD);
  o.w_WD_D = R_WD.transpose() * (frame.R_WA * (frame.w_A + shape.omega_D));
  o.hose_length_m =
      state.docking.reel_in_loop ? state.docking.reel.length : hose.params().steady.length;
  PublishDocking(state.docking.report, o);
}

SimStatus ModalStep(const ModalSimModel& model, ModalSimState& state, ModalSimWorkspace& ws,
                    const SimInputs& in) noexcept {
  const RealTimeSection real_time;
  if (&ws.model() != &model || state.y.size() != 2 * Eigen::Index{model.size()}) {
    state.status = SimStatus::kBadInput;
    return state.status;
  }
  if (!KinematicsFinite(in.tanker) || !ReceiversFinite(in)) {
    state.status = SimStatus::kBadInput;
    return state.status;
  }
  const ModalModel& hose = model.hose();
  const HoseEnvironment& environment = model.environment();
  const int n = model.size();
  const HoseFrame exit_frame = environment.Frame(in.tanker, state.environment);
  const HoseFrame frame = StepFrame(model, state, exit_frame);
  if (!in.freeze) {
    Wrench wrench, moments;
    bool docking_loads = false;
    if (model.held() == nullptr) {
      SimStatus st = StageLoads(model, state, ws, in, frame);
      if (st == SimStatus::kOk) {
        docking_loads = DockingStage(model, state, ws, in, frame, nullptr, wrench, moments);
        if (docking_loads) {
          ws.loads.frame_forces.head(n).noalias() += model.basket_jacobian().transpose() * wrench;
        }
        ws.y_next = state.y;
        st = StageStep(model, ws, state.time_s, ws.y_next.data());
      }
      if (st != SimStatus::kOk) {
        state.status = st;
        return state.status;
      }
    } else {
      // the free frame first: the held step is linear in a load held over the frame, so the
      // contact's part is added after it from the model's response to it
      ws.loads.frame_forces.head(n).setZero();
      const SimStatus st = HeldFrame(model, state, ws, in, frame);
      if (st != SimStatus::kOk) {
        state.status = st;
        return state.status;
      }
      if (DockingInPlay(state, in)) {
        BasketShape(model, ws, state.y.data(), state.y.data() + n);
        // the basket's mean free accelerations over the frame
        ws.acceleration.head(n) = (ws.y_next.tail(n) - state.y.tail(n)) / model.dt();
        const Wrench a_free = model.basket_jacobian() * ws.acceleration.head(n);
        docking_loads = DockingStage(model, state, ws, in, frame, &a_free, wrench, moments);
        if (docking_loads) ws.y_next.noalias() += model.wrench_response() * wrench;
      } else {
        DockingStage(model, state, ws, in, frame, nullptr, wrench, moments);
      }
    }
    if (docking_loads) ImpulseTiming(model, ws, moments);
    ReelStep reel_step;
    // the root's velocity relative to the exit, in A: what a probe's velocity relative to the
    // root lacks of its velocity relative to the exit
    const Vec3 root_velocity_A = state.docking.reel_in_loop
                                     ? Vec3(state.docking.reel.rate * model.root_tangent_A())
                                     : Vec3::Zero();
    if (state.docking.reel_in_loop) {
      reel_step = ReelStage(model, state, ws, wrench);
    } else {
      CouplingSpringStage(model, state, ws, wrench);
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
    CommitDocking(model, state, ws, ws.shape, wrench);
    ReelAfter(model, state, ws, reel_step);
    SlackStage(model, state, ws, root_velocity_A, reel_step.tension_end_N);
  } else {
    state.docking.report.events.Clear();
  }
  environment.Advance(exit_frame, state.environment);
  UpdateFilter(model, in.tanker, exit_frame, state.filter);
  state.time_s += model.dt();
  ++state.frame;
  // the outputs place the hose in frame A at the end of the step, the instant they are stamped
  state.frame_A = StepFrame(model, state, FrameAfter(exit_frame, model.dt()));
  state.status = SimStatus::kOk;
  return state.status;
}

DisplayBlend DisplayBlendAt(const ModalSimState& state) noexcept {
  const double length = state.display_blend_s;
  const double tau = state.time_s - state.display_blend_start_s;
  if (!(length > 0.0) || !(tau >= 0.0) || !(tau < length)) return {};
  const double phase = std::numbers::pi * tau / length;
  return {0.5 * (1.0 + std::cos(phase)), -0.5 * std::numbers::pi / length * std::sin(phase)};
}

bool DockingEngaged(const ModalSimState& state) noexcept {
  return state.docking.report.phase != DockingPhase::kFree || state.docking.reel_in_loop;
}

void AdoptModalState(const ModalSimModel& to_model, ModalSimState& to, ModalSimWorkspace& ws,
                     const ModalSimModel& from_model, const ModalSimState& from) noexcept {
  to.time_s = from.time_s;
  to.frame = from.frame;
  to.environment = from.environment;  // same sizes: reuses the storage
  to.filter = from.filter;
  to.frame_A = from.frame_A;
  to.status = from.status;
  to.docking = from.docking;
  // a model of another length (a hose-extension command) keeps the reel's retraction: the
  // deployed length moves with the modelled one
  to.docking.reel.length += to_model.hose().length() - from_model.hose().length();
  const double* y_prev = from.y.data();
  double* y = to.y.data();
  ModalStateVector& fit = ws.y_display;
  to_model.hose().AdoptCoordinates(from_model.hose(), y_prev, y_prev + from_model.size(), y,
                                   y + to_model.size(), ws.shape, fit.data());
  // the outputs show the fit fading in: the offset is the hose where it was (the projection) less
  // the adopted state, and what is left of an earlier fade stays in it (the axial functions are
  // the same functions of u = s/L in both models, their directions a few degrees apart)
  const DisplayBlend earlier = DisplayBlendAt(from);
  to.display_offset = -fit;
  if (earlier.weight > 0.0 && from.display_offset.size() == to.display_offset.size()) {
    to.display_offset += earlier.weight * from.display_offset;
  }
  to.display_blend_start_s = from.time_s;
  to.display_blend_s = to_model.params().relinearisation.blend_s;
}

ModalSimulator::ModalSimulator(const HoseSimParams& params)
    : ModalSimulator(params, ConfiguredLinearisationPoint(params)) {}

ModalSimulator::ModalSimulator(const HoseSimParams& params, const LinearisationPoint& point,
                               std::uint32_t revision)
    : ModalSimulator(std::make_shared<const ModalSimModel>(params, point, revision)) {}

ModalSimulator::ModalSimulator(const std::shared_ptr<const ModalSimModel>& model)
    : ModalSimulator(model, model->turbulence_seed()) {}

ModalSimulator::ModalSimulator(std::shared_ptr<const ModalSimModel> model,
                               std::uint64_t turbulence_seed)
    : model_(std::move(model)),
      turbulence_seed_(turbulence_seed),
      workspace_(std::make_unique<ModalSimWorkspace>(*model_)),
      state_(model_->MakeState(turbulence_seed_)) {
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
  state_ = model_->MakeState(turbulence_seed_);
  ModalOutputs(*model_, state_, *workspace_, outputs_);
}

void ModalSimulator::Restore(const ModalSimState& state) noexcept {
  state_ = state;
  ModalOutputs(*model_, state_, *workspace_, outputs_);
}

void ModalSimulator::ShapeA(int count, Vec3* points_A) const {
  // the deployed hose, from the exit to the coupling: with the reel in the loop the first
  // (L_model - L) of the modelled hose lies behind the exit, along the root tangent
  const ModalModel& hose = model_->hose();
  const double length = hose.params().steady.length;
  const Vec3 offset = RootOffsetA(*model_, state_.docking.reel);
  const double inside = state_.docking.reel_in_loop ? length - state_.docking.reel.length : 0.0;
  // the coefficients the outputs show (ModalOutputs): the state, or during a fade the state
  // with what is left of the strain fit's correction taken out
  const DisplayBlend blend = DisplayBlendAt(state_);
  ModalStateVector shown;
  const double* q = state_.y.data();
  if (Blending(blend)) {
    ShownState(state_, blend, shown);
    q = shown.data();
  }
  for (int i = 0; i < count; ++i) {
    const double s = count > 1 ? inside + (length - inside) * i / (count - 1) : inside;
    points_A[i] = (state_.docking.reel_in_loop ? offset : Vec3::Zero()) + hose.PointAt(q, s);
  }
}

void ModalSimulator::AdoptState(const ModalSimulator& previous) noexcept {
  AdoptModalState(*model_, state_, *workspace_, *previous.model_, previous.state_);
  ModalOutputs(*model_, state_, *workspace_, outputs_);
}

}  // namespace aar
