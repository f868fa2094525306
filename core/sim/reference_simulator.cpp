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
#include "core/hose/hose_reel.hpp"
#include "core/hose/modal_model.hpp"
#include "core/hose/reference_model.hpp"
#include "core/sim/hose_environment.hpp"
#include "core/sim/modal_simulator.hpp"
#include "core/sim/sim_docking.hpp"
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

/// The reel counts as back on its full-trail stop within this [m] (its soft stop approaches it
/// exponentially with the reel's response time).
constexpr double kReelAtStop_m = 1e-3;

void SilentErrors(int, const char*, const char*, char*, void*) {}

/// One probe slot's bookkeeping between frames in the reference model's docking.
struct ProbeSlot {
  bool tracked = false;            ///< its probe was active last frame
  bool in_contact = false;         ///< touching at the last frame's end
  bool rearm_blocked = false;      ///< released: may not latch until it has left the throat
  double previous_tip_x_D = -1.0;  ///< its tip centre along the basket axis, last frame's end [m]
  double closure_start_mps = 0.0;  ///< its closure along the basket axis at the frame start [m/s]
};

}  // namespace

struct ReferenceSimulatorImpl {
  explicit ReferenceSimulatorImpl(const HoseSimParams& p)
      : params(p),
        environment(p.environment),
        steady(SolveSteadyStateAt(p.modal.steady, environment, SteadyFlightInputs(p.flight).tanker,
                                  p.source)),
        projection(p.modal, steady),
        model(MakeParams(p, steady)),
        rest_model(model),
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
    x0_rest = model.Node(y_rest.data(), model.segments());
    reel_params = p.reel;
    reel_params.max_length = std::min(p.reel.max_length, p.modal.steady.length);
    reel_params.min_length = std::min(p.reel.min_length, reel_params.max_length);
    reel = InitialReel();
    length_m = p.modal.steady.length;
    BuildProjection(0);
    // the coupling spring against the end node and the basket
    const double end_mass =
        p.modal.steady.drogue.mass + 0.5 * p.modal.steady.linear_density * model.segment_length();
    spring = CouplingSpringFor(p.docking, Mat3::Identity() / end_mass);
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

  /// The reel at the hose's configured length, at rest.
  [[nodiscard]] HoseReelState InitialReel() const noexcept {
    HoseReelState r;
    r.length = params.modal.steady.length;
    return r;
  }

  static int Rhs(sunrealtype t, N_Vector yv, N_Vector ydot, void* user) noexcept {
    auto* self = static_cast<ReferenceSimulatorImpl*>(user);
    double* v = N_VGetArrayPointer(yv);
    double* v_dot = N_VGetArrayPointer(ydot);
    const double* yy = v + self->lead;
    if (self->lead != 0) {
      if (!(v[0] > 0.0)) return 1;  // no root segment left: a smaller step
      v_dot[0] = self->ReelAt(v[0], yy);
    }
    if (self->docking_active) self->DockingLoads(t, yy);
    self->model.Derivative(yy, self->loads, v_dot + self->lead);
    return 0;
  }

  /// The reel's rate at root segment length `root_m` and state `yy` (HoseReelRate on the root
  /// tension and its response to the rate), set into the model with the root. Real-time safe.
  double ReelAt(double root_m, const double* yy) noexcept {
    model.SetRoot(root_m, 0.0);
    const double length = root_m + (model.segments() - 1) * model.segment_length();
    const double rate =
        HoseReelRate(reel_params, length, model.RootTension(yy), model.RootTensionPerReelRate(yy));
    model.SetRoot(root_m, rate);
    return rate;
  }

  /// The integrator's vector from y (and the root segment's length while the reel leads it).
  void LoadVector() noexcept {
    double* v = N_VGetArrayPointer(y_nv);
    if (lead != 0) v[0] = model.root_length();
    std::copy(y.begin(), y.end(), v + lead);
  }

  /// The basket of state `yy` as the contact model sees it (mobility unused by ContactForcesAt).
  BasketMotion BasketOf(const double* yy) const noexcept {
    BasketMotion b;
    const int segments = model.segments();
    b.p_AD = model.Node(yy, segments);
    b.v_AD = model.NodeVelocity(yy, segments);
    b.R_AD = BasketAxesA(model.Axis(yy));
    b.w_AD_A = model.AngularVelocity(yy);
    return b;
  }

  /// The probes of the frame at time `t` into `probes` (their motion from the frame start,
  /// constant acceleration).
  void ProbesAt(double t) noexcept {
    const double tau = t - frame_start_s;
    for (std::size_t i = 0; i < probes.size(); ++i) {
      const ProbeMotion& p0 = docking_in.probes[i];
      ProbeMotion& p = probes[i];
      p = p0;
      if (!p0.active) continue;
      p.p_AP = p0.p_AP + p0.v_AP * tau + 0.5 * p0.a_AP * tau * tau;
      p.v_AP = p0.v_AP + p0.a_AP * tau;
    }
  }

  /// The latched probe's slot while it is tracked (-1: none latched, or its receiver missing).
  [[nodiscard]] int HeldSlot() const noexcept {
    if (!latch.coupled || latch.probe < 0 || latch.probe >= kMaxDockingProbes) return -1;
    return docking_in.probes[static_cast<std::size_t>(latch.probe)].active ? latch.probe : -1;
  }

  /// The hold point of the coupling and its velocity at time `t`.
  void HoldAt(double t, const ProbeMotion& p, Vec3& hold, Vec3& hold_velocity) const noexcept {
    Vec3 offset, rate;
    CouplingOffsetAt(coupling_offset_A, t - capture_time_s, offset, rate);
    hold = p.p_AP + offset;
    hold_velocity = p.v_AP + rate;
  }

  /// The loads at time `t` and state `yy` into `loads`: the coupling spring of the latched probe
  /// and the contact of every other one; evaluated at every stage, so that ARKODE's adaptive step
  /// resolves the contact.
  void DockingLoads(double t, const double* yy) noexcept {
    const BasketMotion b = BasketOf(yy);
    ProbesAt(t);
    loads.contact_force_A.setZero();
    loads.contact_moment_A.setZero();
    const int held = HeldSlot();
    if (held >= 0) {
      ProbeMotion& p = probes[static_cast<std::size_t>(held)];
      Vec3 hold, hold_velocity;
      HoldAt(t, p, hold, hold_velocity);
      loads.contact_force_A =
          CouplingForceAt(spring, b.p_AD, b.v_AD, hold, hold_velocity, coupling_preload_A);
      p.active = false;  // held: it does not touch
    }
    if (others_active) {
      const ContactForces f =
          ContactForcesAt(params.docking.contact, contact_state, b, kMaxDockingProbes, probes);
      loads.contact_force_A += f.force_A;
      loads.contact_moment_A += f.moment_A;
    }
  }

  /// Before a frame: the probes of `in` at the frame start in their slots (ProbesInSlots; a slot
  /// taken by another receiver starts afresh); docking_active when one can reach the basket
  /// within the frame or one is latched.
  void BeginDocking(const SimInputs& in, const HoseFrame& frame, double dt) noexcept {
    loads.contact_force_A.setZero();
    loads.contact_moment_A.setZero();
    report.events.Clear();
    frame_start_s = time_s;
    ProbesInSlots(in, frame, params.docking, slot_ids, latch, docking_in);
    for (std::size_t i = 0; i < slot_ids.size(); ++i) {
      if (docking_in.receiver_ids[i] == slot_ids[i]) continue;
      slot_ids[i] = docking_in.receiver_ids[i];
      slots[i] = ProbeSlot{};
      contact_state.canopy_side[i] = 0;
    }
    const BasketMotion b = BasketOf(y.data());
    const Vec3 axis = b.R_AD.col(0);
    const bool was_active = docking_active;
    docking_active = latch.coupled;
    others_active = false;
    for (int i = 0; i < kMaxDockingProbes; ++i) {
      const auto ii = static_cast<std::size_t>(i);
      const ProbeMotion& p = docking_in.probes[ii];
      ProbeSlot& slot = slots[ii];
      if (!p.active) {
        slot.tracked = false;
        continue;
      }
      docking_active = docking_active ||
                       ProbeNearBasket(params.docking, p, b.p_AD, (p.v_AP - b.v_AD).norm(), dt);
      if (!(latch.coupled && latch.probe == i)) others_active = true;
      if (!was_active || !slot.tracked) {
        slot.previous_tip_x_D = (b.R_AD.transpose() * (p.p_AP - b.p_AD)).x();
      }
      slot.tracked = true;
      // the closure before the frame's contact acts: the seat stops the tip and pushes the basket
      // within a few milliseconds of the crossing, so the closure at the frame's end is no longer
      // the one the tip crossed the latch plane with
      slot.closure_start_mps = (p.v_AP - b.v_AD).dot(axis);
    }
    others_active = others_active && docking_active;
    probes = docking_in.probes;
    UpdateCanopySides(params.docking.contact, contact_state, b, kMaxDockingProbes, probes);
  }

  /// After an accepted frame ending at `t_end`: contact phase, capture at the latch-plane
  /// crossing (DecideCapture on the crossing's offset and closure; of two crossings in one frame
  /// the earlier, by the linear interpolation of the tips' paths, wins), release by the
  /// coupling's force (CheckLatchRelease), the events and counters.
  void EndDocking(double t_end, double dt) noexcept {
    if (!docking_active) {
      report.phase = latch.coupled ? DockingPhase::kCoupled : DockingPhase::kFree;
      report.contact_force_A.setZero();
      for (ProbeSlot& slot : slots) slot.in_contact = false;
      return;
    }
    const CouplingLatchParams& lp = params.docking.latch;
    const BasketGeometry& geometry = params.docking.contact.basket;
    const BasketMotion b = BasketOf(y.data());
    ProbesAt(t_end);
    const Vec3 axis = b.R_AD.col(0);
    report.contact_force_A.setZero();
    const int held = HeldSlot();
    if (held >= 0) {
      const ProbeMotion& p = probes[static_cast<std::size_t>(held)];
      Vec3 hold, hold_velocity;
      HoldAt(t_end, p, hold, hold_velocity);
      const Vec3 force =
          CouplingForceAt(spring, b.p_AD, b.v_AD, hold, hold_velocity, coupling_preload_A);
      report.contact_force_A = force;
      ReleaseInputs r;
      r.time_s = t_end;
      r.dt = dt;
      r.force_on_probe_A = -force;
      r.axis_A = axis;
      r.closure_mps = (p.v_AP - b.v_AD).dot(axis);
      r.p_coupling_A = b.p_AD;
      const LatchRelease release = CheckLatchRelease(lp, latch, r, report.events);
      if (release == LatchRelease::kDisconnect) ++report.counters.disconnects;
      if (release == LatchRelease::kBreakaway) ++report.counters.breakaways;
      if (release != LatchRelease::kNone) {
        slots[static_cast<std::size_t>(held)].rearm_blocked = true;
        coupling_preload_A.setZero();
      } else {
        coupling_preload_A = CouplingPreloadAfter(coupling_preload_A, force, dt);
      }
      probes[static_cast<std::size_t>(held)].active = false;  // held over the frame: no contact
    }
    const ContactForces f =
        ContactForcesAt(params.docking.contact, contact_state, b, kMaxDockingProbes, probes);
    report.contact_force_A += f.force_A;
    // the earliest latch-plane crossing that latches, if nothing was latched over the frame
    int first = -1;
    double first_share = 2.0;
    bool first_whip = false;
    for (int i = 0; i < kMaxDockingProbes; ++i) {
      const auto ii = static_cast<std::size_t>(i);
      ProbeSlot& slot = slots[ii];
      const ProbeMotion& p = probes[ii];
      if (!p.active) {
        slot.in_contact = false;
        continue;
      }
      const bool touching = f.on_probe_A[ii].squaredNorm() > 0.0;
      if (touching && !slot.in_contact) ++report.counters.contacts;
      slot.in_contact = touching;
      const Vec3 tip_D = b.R_AD.transpose() * (p.p_AP - b.p_AD);
      const bool crossed = slot.previous_tip_x_D < 0.0 && tip_D.x() >= 0.0;
      const double offset = std::hypot(tip_D.y(), tip_D.z());
      if (!latch.coupled && held < 0 && crossed && !slot.rearm_blocked &&
          offset < geometry.throat_radius) {
        // the closure at the crossing: the tip's approach at the frame start
        const CaptureDecision decision =
            DecideCapture(lp, geometry.capture_radius, offset, slot.closure_start_mps);
        const double share = slot.previous_tip_x_D / (slot.previous_tip_x_D - tip_D.x());
        if (decision.latched && share < first_share) {
          first = i;
          first_share = share;
          first_whip = decision.whip_risk;
        }
      }
    }
    if (first >= 0) {
      const auto ii = static_cast<std::size_t>(first);
      const ProbeMotion& p = probes[ii];
      const Vec3 tip_D = b.R_AD.transpose() * (p.p_AP - b.p_AD);
      CaptureInputs ci;
      ci.probe = first;
      ci.receiver_id = docking_in.receiver_ids[ii];
      ci.time_s = t_end;
      ci.offset_m = std::hypot(tip_D.y(), tip_D.z());
      ci.closure_mps = slots[ii].closure_start_mps;
      ci.p_A = p.p_AP;
      ci.p_coupling_A = b.p_AD;
      LatchCapture(lp, latch, ci, first_whip, report.events);
      ++report.counters.captures;
      if (first_whip) ++report.counters.whip_warnings;
      coupling_offset_A = b.p_AD - p.p_AP;
      capture_time_s = t_end;
      coupling_preload_A.setZero();
      slots[ii].in_contact = false;
    }
    bool any_contact = false;
    for (int i = 0; i < kMaxDockingProbes; ++i) {
      const auto ii = static_cast<std::size_t>(i);
      ProbeSlot& slot = slots[ii];
      const ProbeMotion& p = probes[ii];
      if (!docking_in.probes[ii].active) continue;
      const double x_D = (b.R_AD.transpose() * (p.p_AP - b.p_AD)).x();
      if (slot.rearm_blocked && x_D < -geometry.throat_depth) slot.rearm_blocked = false;
      slot.previous_tip_x_D = x_D;
      any_contact = any_contact || slot.in_contact;
    }
    report.phase = latch.coupled ? DockingPhase::kCoupled
                                 : (any_contact ? DockingPhase::kContact : DockingPhase::kFree);
    report.coupled_receiver_id = latch.coupled ? latch.receiver_id : 0;
  }

  /// After an accepted frame ending at `t_end`, while coupled: the hose-whip monitor
  /// (MonitorCoupledSlack) on the root tension of the end state and the probe's push-in rate
  /// along the last segment.
  void MonitorSlack(double t_end) noexcept {
    if (report.phase != DockingPhase::kCoupled && !reel.coupled) return;
    const int segments = model.segments();
    const Vec3 x0 = model.Node(y.data(), segments);
    const Vec3 tangent = (x0 - model.Node(y.data(), segments - 1)).normalized();
    SlackMonitorInputs si;
    si.time_s = t_end;
    si.tension_root_N = model.RootTension(y.data());
    const int held = HeldSlot();
    ProbesAt(t_end);
    si.push_in_rate_mps =
        held >= 0 ? PushInRate(probes[static_cast<std::size_t>(held)].v_AP, tangent) : 0.0;
    si.p_coupling_A = x0;
    MonitorCoupledSlack(params.reel, reel, si, report, report.counters);
  }

  /// After an accepted frame: while the reel runs, a node taken in or paid out when the root
  /// segment has left [l0/2, 3 l0/2]; the reel in the integrator's state from the capture until
  /// it is back on its full-trail stop uncoupled (free at full trail the fixed-length model runs
  /// alone, to the bit); the integrator rebuilt when its size changes. Not real-time safe on a
  /// change (the reference is an offline model).
  void UpdateReel() {
    bool resized = false;
    if (lead != 0) {
      const double l0 = model.segment_length();
      if (model.root_length() < 0.5 * l0) resized = model.TakeInRootNode(y);
      if (model.root_length() > 1.5 * l0) resized = model.PayOutRootNode(y);
    }
    // back on the soft full-trail stop (within kReelAtStop_m) uncoupled, the reel leaves the state
    const int want =
        latch.coupled || (lead != 0 && length_m < reel_params.max_length - kReelAtStop_m) ? 1 : 0;
    if (want == 0 && lead != 0) model.SetRoot(model.root_length(), 0.0);  // at rest on its stop
    if (resized || want != lead) {
      lead = want;
      Resize();
    }
  }

  /// UpdateReel with a failed rebuild (memory, ARKODE's set-up) reported, not thrown: the
  /// simulator then answers kSolverFailure until Reset.
  bool UpdateReelOrFail() noexcept {
    try {
      UpdateReel();
      return true;
    } catch (...) {
      rebuild_failed = true;
      return false;
    }
  }

  /// The integrator and the projection at the model's current node count and the reel's lead
  /// (y already at the new size). Not real-time safe.
  void Resize() {
    n = model.size() + lead;
    retired = RawStats();
    arkode_owner.reset();
    solver_owner.reset();
    matrix_owner.reset();
    y_owner.reset();
    CreateIntegrator(time_s);
    BuildProjection(rest_model.segments() - model.segments());
  }

  void BuildIntegrator() {
    context_owner = sundials::MakeContext();
    context = context_owner.get();
    CreateIntegrator(0.0);
  }

  /// ARKODE, its state vector, band matrix and solver at size n from time `t0` [s].
  void CreateIntegrator(double t0) {
    y_owner.reset(sundials::Checked(N_VNew_Serial(n, context), "the reference state vector"));
    y_nv = y_owner.get();
    LoadVector();
    arkode_owner.reset(ARKStepCreate(nullptr, &Rhs, t0, y_nv, context));
    arkode = arkode_owner.get();
    // the reel's equation leads the state and reads nodes 1 and 2: one more upper diagonal
    matrix_owner.reset(
        SUNBandMatrix(n, kReferenceUpperBandwidth + lead, kReferenceLowerBandwidth, context));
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

  /// The projection of nodes 1..N onto the modal bases; node i is the rest state's node
  /// i + `rest_offset` (the same material: the reel takes hose in and out at the root).
  void BuildProjection(int rest_offset) {
    const int segments = model.segments();
    const double length = params.modal.steady.length;
    rest_node_offset = rest_offset;
    for (int d = 0; d < 3; ++d) {
      const auto dd = static_cast<std::size_t>(d);
      const int nd = projection.functions()[dd];
      Eigen::MatrixXd b(segments, nd);
      frames[dd].resize(static_cast<std::size_t>(segments));
      for (int i = 1; i <= segments; ++i) {
        const double s = (i + rest_offset) * model.segment_length();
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
        components[dd](i - 1) =
            e.dot(model.Node(yy, i) - model.Node(y_rest.data(), i + rest_node_offset));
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
    o.hose_length_m = length_m;
    o.tension_root_N = model.RootTension(yy);
    o.least_tension_N = model.LeastTension(yy);
    PublishDocking(report, o);
  }

  SimStatus Step(const SimInputs& in) noexcept {
    if (rebuild_failed) {
      outputs.status = SimStatus::kSolverFailure;  // until Reset
      return outputs.status;
    }
    if (!KinematicsFinite(in.tanker) || !ReceiversFinite(in)) {
      outputs.status = SimStatus::kBadInput;
      return outputs.status;
    }
    const HoseFrame frame = environment.Frame(in.tanker, state_env);
    const double dt = environment.dt();
    const double t_end = time_s + dt;
    if (!in.freeze) {
      const int segments = model.segments();
      model.AirPoints(y.data(), points.data());
      const auto count = static_cast<std::size_t>(segments) + 1;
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
      BeginDocking(in, frame, dt);
      const DockingSnapshot before = SaveDocking();
      const double root_before = model.root_length();
      const double root_rate_before = model.root_rate();
      double* yv = N_VGetArrayPointer(y_nv);
      LoadVector();
      double t_reached = time_s;
      const bool ok = ARKStepSetStopTime(arkode, t_end) == ARK_SUCCESS &&
                      ARKStepEvolve(arkode, t_end, y_nv, &t_reached, ARK_NORMAL) >= 0;
      SimStatus status = SimStatus::kOk;
      if (!ok) {
        status = SimStatus::kSolverFailure;
      } else if (!std::all_of(yv, yv + n, [](double v) { return std::isfinite(v); })) {
        status = SimStatus::kNonFinite;
      } else {
        const double* end = yv + lead + ReferenceModel::StateIndex(segments, 0);
        const Vec3 x0(end[0], end[1], end[2]);
        if (!((x0 - x0_rest).norm() < kMaxExcursionShare * params.modal.steady.length)) {
          status = SimStatus::kOutOfRange;
        }
      }
      if (status != SimStatus::kOk) {
        model.SetRoot(root_before, root_rate_before);
        LoadVector();
        ARKStepReset(arkode, time_s, y_nv);
        RestoreDocking(before);
        outputs.status = status;
        return status;
      }
      std::copy(yv + lead, yv + n, y.begin());
      if (lead != 0) {
        reel.rate = ReelAt(yv[0], y.data());
        reel.length = model.length();
        length_m = reel.length;
      }
      EndDocking(t_end, dt);
      MonitorSlack(t_end);
    } else {
      LoadVector();
      ARKStepReset(arkode, t_end, y_nv);
      report.events.Clear();
    }
    environment.Advance(frame, state_env);
    time_s = t_end;
    ++frame_count;
    if (!in.freeze && !UpdateReelOrFail()) {
      outputs.status = SimStatus::kSolverFailure;
      return outputs.status;
    }
    // frame A at the end of the step, the instant the outputs are stamped
    UpdateOutputs(FrameAfter(frame, dt));
    outputs.status = SimStatus::kOk;
    return outputs.status;
  }

  /// What a rejected frame restores of the docking (the contact state is only read by it).
  struct DockingSnapshot {
    CouplingLatchState latch;
    std::array<ProbeSlot, kMaxDockingProbes> slots{};
    Vec3 coupling_preload_A = Vec3::Zero();
  };
  DockingSnapshot SaveDocking() const noexcept { return {latch, slots, coupling_preload_A}; }
  void RestoreDocking(const DockingSnapshot& s) noexcept {
    latch = s.latch;
    slots = s.slots;
    coupling_preload_A = s.coupling_preload_A;
    docking_active = false;
  }

  void Reset() {
    latch = CouplingLatchState{};
    contact_state = DockingContactState{};
    report = SimDockingReport{};
    reel = InitialReel();
    length_m = params.modal.steady.length;
    slots.fill(ProbeSlot{});
    coupling_preload_A.setZero();
    slot_ids.fill(0);
    docking_in = DockingInputs{};
    docking_active = false;
    others_active = false;
    y = y_rest;
    time_s = 0.0;
    frame_count = 0;
    state_env = environment.MakeState();
    const bool resized = model.segments() != rest_model.segments() || lead != 0;
    model = rest_model;
    lead = 0;
    if (resized || rebuild_failed) Resize();
    rebuild_failed = false;
    LoadVector();
    ARKStepReset(arkode, 0.0, y_nv);
    retired = ReferenceIntegratorStats{};
    stats_base = RawStats();
    UpdateOutputs(HoseFrame{});
    outputs.status = SimStatus::kOk;
  }

  /// The integrator's work counters, those of integrators retired by Resize included.
  ReferenceIntegratorStats RawStats() const noexcept {
    ReferenceIntegratorStats s;
    long fe = 0;
    ARKStepGetNumSteps(arkode, &s.steps);
    ARKStepGetNumRhsEvals(arkode, &fe, &s.rhs_evaluations);
    ARKStepGetNumJacEvals(arkode, &s.jacobian_updates);
    s.steps += retired.steps;
    s.rhs_evaluations += retired.rhs_evaluations;
    s.jacobian_updates += retired.jacobian_updates;
    return s;
  }

  HoseSimParams params;
  HoseEnvironment environment;
  SteadyStateResult steady;
  ModalModel projection;
  ReferenceModel model;
  ReferenceModel rest_model;  // the model at its configured length (N, l_r = l0)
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
  ReferenceIntegratorStats retired;  // the work of integrators Resize replaced
  bool rebuild_failed = false;       // a Resize threw: Step fails until Reset
  Vec3 x0_rest = Vec3::Zero();       // the coupling point at the static equilibrium [m]
  int rest_node_offset = 0;          // node i is the rest state's node i + this (taken in) [-]
  // the reel (core/hose/hose_reel.hpp): its travel capped at the configured hose length
  HoseReelParams reel_params;
  HoseReelState reel;     // its length and rate at the frame end, the slack monitor's episode
  double length_m = 0.0;  // unstretched hose length L at the current frame end [m]
  int lead = 0;           // 1: the root segment's length leads the integrator's state [-]
  // docking (core/sim/sim_docking.hpp): the frame's probes in their slots, the contact's canopy
  // sides, the latch
  bool docking_active = false;
  bool others_active = false;  // a probe but the latched one is tracked while docking is active
  double frame_start_s = 0.0;
  DockingInputs docking_in;                                 // the probes at the frame start
  std::array<ProbeMotion, kMaxDockingProbes> probes{};      // the probes at a stage's time
  std::array<std::uint32_t, kMaxDockingProbes> slot_ids{};  // each slot's receiver (0: none)
  std::array<ProbeSlot, kMaxDockingProbes> slots{};
  DockingContactState contact_state;
  CouplingLatchState latch;
  CouplingSpring spring;
  Vec3 coupling_offset_A = Vec3::Zero();
  Vec3 coupling_preload_A = Vec3::Zero();  // the spring's preload (CouplingPreloadAfter) [N]
  double capture_time_s = 0.0;
  SimDockingReport report;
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
  const double length = impl_->length_m;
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
  const int segments = r.rest_model.segments();
  std::vector<Vec3> points(static_cast<std::size_t>(segments + 1));
  std::vector<Vec3> air(points.size());
  r.rest_model.AirPoints(r.y_rest.data(), points.data());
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
