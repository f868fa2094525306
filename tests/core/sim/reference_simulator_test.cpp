#include "core/sim/reference_simulator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <ostream>
#include <string>

#include <Eigen/Eigenvalues>

#include "core/config/model_params.hpp"
#include "core/config/scenario_file.hpp"
#include "core/hose/reference_model.hpp"
#include "core/sim/hose_environment.hpp"
#include "core/sim/modal_simulator.hpp"
#include "core/sim/relinearising_simulator.hpp"
#include "core/sim/scenario.hpp"
#include "tests/support/docking_run.hpp"
#include "tests/support/test_config.hpp"

namespace aar {
namespace {

const std::string kDefaultConfig = test::TestConfigPath();
/// Segments of the comparison runs: the static basket position is within 1.4 cm of the
/// continuous steady state at N = 20 (StaticEquilibriumConvergesAtSecondOrder), well below the
/// differences being measured, at a quarter of the cost of N = 40.
constexpr int kTestSegments = 20;

Config ConfigWithSegments(int segments, const std::vector<std::string>& overrides = {}) {
  Config c = LoadConfig(kDefaultConfig, overrides);
  c.reference.segments = segments;
  return c;
}

TEST(ReferenceSimulator, StaysPutFromItsEquilibrium) {
  const Config config = ConfigWithSegments(kTestSegments);
  ReferenceSimulator ref(HoseSimParamsFromConfig(config));
  const Vec3 start = ref.outputs().p_AD;
  const double tension = ref.outputs().tension_root_N;
  const SimInputs level = SteadyFlightInputs(FlightConditionFromConfig(config));
  double drift = 0.0;
  for (int k = 0; k < 300; ++k) {
    ASSERT_EQ(ref.Step(level), SimStatus::kOk);
    drift = std::max(drift, (ref.outputs().p_AD - start).norm());
  }
  std::printf("[measured] drift over 3 s %.3e m, static residual %.3e m/s^2\n", drift,
              ref.static_residual());
  // a residual acceleration a_r displaces the hose by a_r / omega_1^2 (omega_1 ~ 0.5 rad/s, the
  // pendulum mode) ~ 4 a_r; the adaptive steps add rtol * |x| ~ 1e-6 * 30 m per frame, damped by
  // the hose drag: 1e-4 m bounds both with a margin of 10
  constexpr double kDriftBound = 1e-4;
  EXPECT_LT(drift, kDriftBound);
  // the tension follows the strain: EA * drift / l0
  const double kTensionBound =
      config.hose.axial_stiffness_N * kDriftBound / (config.hose.length_m / kTestSegments);
  EXPECT_NEAR(ref.outputs().tension_root_N, tension, kTensionBound);
}

TEST(ReferenceSimulator, ItsWorldOutputsAreAtTheEndOfTheStep) {
  // level flight at V: the outputs stamped t + dt place the exit where the tanker's is at t + dt
  // (one frame's flight, V dt = 1.1 m, ahead of the inputs of t), to the rounding at 3048 m
  constexpr double kRoundingTol = 16.0 * std::numeric_limits<double>::epsilon() * 3048.0;
  const Config config = ConfigWithSegments(kTestSegments);
  ReferenceSimulator ref(HoseSimParamsFromConfig(config));
  const SimInputs level = SteadyFlightInputs(FlightConditionFromConfig(config));
  const HoseEnvironment environment(HoseSimParamsFromConfig(config).environment);
  const EnvironmentState fresh = environment.MakeState();
  for (int k = 0; k < 10; ++k) {
    SimInputs in = level;
    in.tanker.p_WB += level.tanker.v_WB * (k * ref.dt());
    ASSERT_EQ(ref.Step(in), SimStatus::kOk);
    SimInputs at_stamp = level;
    at_stamp.tanker.p_WB += level.tanker.v_WB * ref.outputs().sim_time_s;
    const Vec3 exit = environment.Frame(at_stamp.tanker, fresh).p_WH;
    EXPECT_NEAR((ref.outputs().p_WH - exit).norm(), 0.0, kRoundingTol) << k;
    EXPECT_NEAR(
        (ref.outputs().p_WD - (ref.outputs().p_WH + ref.outputs().q_WA * ref.outputs().p_AD))
            .norm(),
        0.0, kRoundingTol)
        << k;
  }
}

TEST(ReferenceSimulator, ItsSteadyLoadsHoldItsEquilibrium) {
  // the air of SteadyLoads() at the equilibrium is the air the static solve balanced: the
  // accelerations there are its residual (6e-10 m/s^2), with every flow field on
  constexpr double kResidualBound = 1e-8;  // [m/s^2], above the solve's 1e-10 target
  const ReferenceSimulator ref(HoseSimParamsFromConfig(ConfigWithSegments(kTestSegments)));
  const ReferenceModel& model = ref.model();
  const std::vector<double>& y = ref.equilibrium();
  std::vector<double> y_dot(y.size());
  model.Derivative(y.data(), ref.SteadyLoads(), y_dot.data());
  double worst = 0.0;
  for (int i = 1; i <= model.segments(); ++i) {
    for (int k = 0; k < 3; ++k) {
      worst = std::max(worst, std::abs(y_dot[ReferenceModel::StateIndex(i, 3 + k)]));
    }
  }
  EXPECT_LT(worst, kResidualBound);
}

TEST(ReferenceSimulator, StaticEquilibriumConvergesAtSecondOrder) {
  // the continuous steady state (fourth-order Runge-Kutta at 600 steps, 4e-9 m) is the limit
  // bending off: the continuous steady state neglects it (its boundary layer sqrt(EI/T) ~ 0.1 m
  // shifts the basket by a fixed ~3e-5 m that would mask the order)
  Config base = ConfigWithSegments(kTestSegments);
  base.hose.bending_stiffness_N_m2 = 0.0;
  const ModalSimulator modal(HoseSimParamsFromConfig(base));
  const Vec3 limit = modal.outputs().p_AD;
  std::array<double, 3> error{};
  const std::array<int, 3> segments = {10, 20, 40};
  for (std::size_t k = 0; k < 3; ++k) {
    Config c = base;
    c.reference.segments = segments[k];
    const ReferenceSimulator ref(HoseSimParamsFromConfig(c));
    error[k] = (ref.outputs().p_AD - limit).norm();
  }
  const double order = std::log2(error[1] / error[2]);
  std::printf("[measured] static basket error N=10 %.3e N=20 %.3e N=40 %.3e m, order %.3f\n",
              error[0], error[1], error[2], order);
  constexpr double kExpectedOrder = 2.0;    // chord for arc, midpoint loads: O(l0^2)
  constexpr double kOrderTolerance = 0.25;  // the aerodynamic |v_n| v_n is only C^1
  EXPECT_NEAR(order, kExpectedOrder, kOrderTolerance);
}

TEST(ReferenceSimulator, ProjectedCoefficientsVanishAtRest) {
  const ReferenceSimulator ref(HoseSimParamsFromConfig(ConfigWithSegments(kTestSegments)));
  for (const DirectionCoefficients& c : ref.outputs().coefficients) {
    ASSERT_GT(c.n, 0);
    for (int k = 0; k < c.n; ++k) EXPECT_EQ(c.c[static_cast<std::size_t>(k)], 0.0);
  }
}

/// Slowest decay rate -Re(lambda) [1/s] of the oscillatory modes of the default configuration's
/// reference model (hose aerodynamics, bending and internal damping on) with the tanker's wake
/// and slipstream off, so that the air is the uniform stream -V x_A, linearised at its static
/// equilibrium; `min_sin_alpha` receives the smallest sine of the angle between a segment and
/// the stream [-].
double SlowestDecayRate(int segments, double& min_sin_alpha) {
  Config config = ConfigWithSegments(
      segments, {"flow.tanker_wake.enabled=false", "flow.slipstream.enabled=false"});
  const ReferenceSimulator ref(HoseSimParamsFromConfig(config));
  const ReferenceModel& model = ref.model();
  const std::vector<double>& y = ref.equilibrium();
  const SteadyStateParams& sp = model.params().steady;
  ReferenceLoadsInput in;
  in.air_A.fill(Vec3(-sp.airspeed, 0.0, 0.0));
  in.air_basket_A = Vec3(-sp.airspeed, 0.0, 0.0);
  in.density = sp.air.density;
  min_sin_alpha = 1.0;
  const Vec3 stream = in.air_basket_A.normalized();
  for (int j = 1; j <= segments; ++j) {
    const Vec3 t = (model.Node(y.data(), j) - model.Node(y.data(), j - 1)).normalized();
    min_sin_alpha = std::min(min_sin_alpha, t.cross(stream).norm());
  }
  const int n = model.size();
  Eigen::MatrixXd jac(n, n);
  std::vector<double> yp = y, fp(y.size()), fm(y.size());
  constexpr double kStep = 1e-6;  // central-difference step [m, m/s]
  for (int c = 0; c < n; ++c) {
    const auto cc = static_cast<std::size_t>(c);
    yp[cc] = y[cc] + kStep;
    model.Derivative(yp.data(), in, fp.data());
    yp[cc] = y[cc] - kStep;
    model.Derivative(yp.data(), in, fm.data());
    yp[cc] = y[cc];
    for (int r = 0; r < n; ++r) {
      const auto rr = static_cast<std::size_t>(r);
      jac(r, c) = (fp[rr] - fm[rr]) / (2.0 * kStep);
    }
  }
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(jac, false);
  double slowest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const std::complex<double> lambda = solver.eigenvalues()(i);
    if (lambda.imag() > 1e-3) slowest = std::min(slowest, -lambda.real());
  }
  return slowest;
}

TEST(ReferenceSimulator, EveryModeIsDampedByTheCrossflowDrag) {
  // a hose element moving at w normal to itself and to the stream (component V sin(alpha) across
  // it) feels f = -1/2 rho d c_fn V sin(alpha) w per unit length (eq. (2) linearised; twice that
  // for motion in the plane of hose and stream), so every mode of the continuous hose decays at
  // least at sigma = rho d c_fn V sin(alpha_min) / (4 mu), whatever its wavelength. A lumped
  // model that takes the loads at the segment midpoint velocity loses this for the
  // node-to-node zig-zag (midpoint velocity zero): its decay rate fell to 0.0024 1/s at N = 40
  // against sigma ~ 0.1 1/s, and large motions left a whip in those modes.
  constexpr int kSegments = 40;  // the default N, where the zig-zag was measured
  const ReferenceModelParams p = ReferenceModelParamsFromConfig(ConfigWithSegments(kSegments));
  double min_sin_alpha = 0.0;
  const double slowest = SlowestDecayRate(kSegments, min_sin_alpha);
  const double sigma = p.steady.air.density * p.steady.hose_aero.outer_diameter *
                       p.steady.hose_aero.c_fn * p.steady.airspeed * min_sin_alpha /
                       (4.0 * p.steady.linear_density);
  std::printf("[measured] slowest decay rate %.4f 1/s, crossflow bound %.4f 1/s (sin alpha %.3f)\n",
              slowest, sigma, min_sin_alpha);
  // the basket's mass at the end node and the aerodynamic stiffness (non-symmetric) shift the
  // modal decay rates from the element bound by a factor of order one: half of it is required,
  // 40x above the midpoint rule's zig-zag
  constexpr double kBoundShare = 0.5;
  EXPECT_GT(slowest, kBoundShare * sigma);
}

/// Differences between the modal and the reference model over the first `window_s` of a
/// scenario.
struct PairResult {
  double rms = 0.0;                   ///< RMS basket position difference [m]
  double max = 0.0;                   ///< largest basket position difference [m]
  double excursion = 0.0;             ///< largest basket excursion of the reference from rest [m]
  std::int64_t relinearisations = 0;  ///< swaps of the modal model [-]
  double tension_rms = 0.0;           ///< RMS root tension difference [N]
  int steps = 0;                      ///< frames run [-]
};

PairResult RunPair(const std::string& name, double window_s) {
  const Scenario sc =
      LoadScenario(std::string(AAR_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml");
  const Config config = ConfigWithSegments(kTestSegments, sc.config_overrides);
  ReferenceSimulator ref(HoseSimParamsFromConfig(config));
  // the modal model as aar_sim has it (re-linearising when hose.relinearisation.enabled)
  const std::unique_ptr<HoseSimulator> modal_ptr =
      MakeHoseSimulator(HoseSimParamsFromConfig(config), HoseModelKind::kModal);
  HoseSimulator& modal = *modal_ptr;
  const Vec3 rest = ref.outputs().p_AD;
  const auto* relinearising = dynamic_cast<const RelinearisingSimulator*>(&modal);
  PairResult r;
  double sum2 = 0.0, tension2 = 0.0;
  const int frames = static_cast<int>(std::lround(window_s / ref.dt()));
  for (int k = 0; k < frames; ++k) {
    const SimInputs in = ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), k * ref.dt());
    EXPECT_EQ(ref.Step(in), SimStatus::kOk) << name << " frame " << k;
    EXPECT_EQ(modal.Step(in), SimStatus::kOk) << name << " frame " << k;
    if (ref.outputs().status != SimStatus::kOk || modal.outputs().status != SimStatus::kOk) break;
    const double d = (ref.outputs().p_AD - modal.outputs().p_AD).norm();
    const double dt = ref.outputs().tension_root_N - modal.outputs().tension_root_N;
    r.max = std::max(r.max, d);
    r.excursion = std::max(r.excursion, (ref.outputs().p_AD - rest).norm());
    sum2 += d * d;
    tension2 += dt * dt;
    ++r.steps;
  }
  r.relinearisations = relinearising ? relinearising->relinearisations() : 0;
  r.rms = std::sqrt(sum2 / std::max(r.steps, 1));
  r.tension_rms = std::sqrt(tension2 / std::max(r.steps, 1));
  std::printf(
      "[measured] %s %.0f s: basket diff rms %.4f max %.4f m, excursion %.3f m, "
      "%lld re-linearisations, root tension diff rms %.1f N\n",
      name.c_str(), window_s, r.rms, r.max, r.excursion, static_cast<long long>(r.relinearisations),
      r.tension_rms);
  return r;
}

/// The tolerance on the RMS basket difference for a reference excursion A [m]: the modal model
/// drops the terms of second order in the displacement from its steady state, whose effect is of
/// the order A^2 / L (the geometric nonlinearity of a hose of length L turned by an angle A / L),
/// and it differs at first order by its truncated basis, its quadrature and the reference's O(l0^2)
/// lumping, a share kLinearShare of A.
double RmsTolerance(double excursion) {
  constexpr double kLength = 30.0;       // hose.length_m of the default configuration [m]
  constexpr double kLinearShare = 0.05;  // basis/quadrature/lumping at first order [-]
  return excursion * excursion / kLength + kLinearShare * excursion;
}

struct ScenarioCase {
  const char* name;
  double window_s;
};

/// GoogleTest's name of a case's parameter (not its bytes: CTest's test names stay the same
/// from build to build).
void PrintTo(const ScenarioCase& c, std::ostream* os) { *os << c.name; }

class ModalVersusReference : public ::testing::TestWithParam<ScenarioCase> {};

TEST_P(ModalVersusReference, RmsBasketDifferenceWithinTheNonlinearBound) {
  const PairResult r = RunPair(GetParam().name, GetParam().window_s);
  ASSERT_GT(r.steps, 0);
  // not tightened for re-linearisation: in the turn the reference's own axial ringing (root
  // tension -4 ... 12 kN, docs/validation.md §5) shifts its mean basket by ~2 m, which no
  // linearisation point follows; the re-linearised model is checked against the nonlinear
  // equilibrium of the bank instead (relinearising_simulator_test.cpp)
  EXPECT_LT(r.rms, RmsTolerance(r.excursion)) << GetParam().name;
}

// windows: (a) the pulse at 5-7 s and 2 s after; (b) the roll-in at 5-8.5 s and 1.5 s of bank;
// (c) the first 4 s of the acceleration; (d) the closure at 5-10 s; (e) two correlation times
INSTANTIATE_TEST_SUITE_P(Scenarios, ModalVersusReference,
                         ::testing::Values(ScenarioCase{"gust", 9.0}, ScenarioCase{"turn15", 10.0},
                                           ScenarioCase{"speed_change", 14.0},
                                           ScenarioCase{"approach", 11.0},
                                           ScenarioCase{"turbulence", 6.0}),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

// ---- docking: the probe against the reference basket, integrated at the adaptive step ----

/// Reference docking runs at the comparison runs' segment count.
test::DockingRun ReferenceDockingRun() {
  return test::DockingRun({"reference.segments=" + std::to_string(kTestSegments)},
                          HoseModelKind::kReference);
}

TEST(ReferenceDocking, ACentredApproachCapturesAndABackOutDisconnects) {
  test::DockingRun run = ReferenceDockingRun();
  test::EventLog log;
  ASSERT_GE(test::Approach(run, log, 1.5, Vec3::Zero()), 0);
  const DockingEvent* found = log.First(DockingEventKind::kCapture);
  ASSERT_NE(found, nullptr);
  const DockingEvent capture = *found;  // a copy: the log grows below
  EXPECT_EQ(capture.receiver_id, test::DockingRun::kReceiverId);
  EXPECT_FALSE(capture.whip_risk);
  // hold 0.5 s, then back out at 0.5 m/s
  Vec3 tip = run.tip_A() + 1.5 * run.axis_A() * run.dt();
  for (int k = 0; k < 50; ++k) {
    ASSERT_EQ(run.Step(tip, Vec3::Zero()), SimStatus::kOk);
    log.Take(run.sim().outputs(), k);
    ASSERT_EQ(run.sim().outputs().coupling, CouplingState::kCoupled) << k;
  }
  const Vec3 v = -0.5 * run.axis_A();
  for (int k = 0; k < 300 && run.sim().outputs().coupling == CouplingState::kCoupled; ++k) {
    tip += v * run.dt();
    ASSERT_EQ(run.Step(tip, v), SimStatus::kOk);
    log.Take(run.sim().outputs(), k);
  }
  const DockingEvent* release = log.First(DockingEventKind::kDisconnect);
  ASSERT_NE(release, nullptr);
  EXPECT_GE(release->force_N, run.params().docking.latch.disconnect_force);
  EXPECT_EQ(run.sim().outputs().docking.disconnects, 1U);
  std::printf("reference: capture at %.3f s (%.2f m/s), disconnect at %.3f s at %.0f N\n",
              capture.time_s, capture.closure_speed_mps, release->time_s, release->force_N);
}

TEST(ReferenceDocking, AReceiverOfAnotherTypeDocksWithItsOwnProbe) {
  // as ModalDocking.AReceiverOfAnotherTypeDocksWithItsOwnProbe: the type's probe is 2.5 m from
  // where the receiver section's would be, so the capture is by the type's probe
  test::DockingRun run(
      {"reference.segments=" + std::to_string(kTestSegments), "node.receiver_ids=[2, 3, 5]",
       "receiver.other_types=[{ids: [3], probe_tip_m: [7.5, 0.9, -1.1], "
       "probe_axis: [1, 0, 0.05]}]"},
      HoseModelKind::kReference);
  ASSERT_EQ(ProbeTypeOf(run.params().docking, test::DockingRun::kReceiverId), 1);
  test::EventLog log;
  ASSERT_GE(test::Approach(run, log, 1.5, Vec3::Zero()), 0);
  const DockingEvent* capture = log.First(DockingEventKind::kCapture);
  ASSERT_NE(capture, nullptr);
  EXPECT_EQ(capture->receiver_id, test::DockingRun::kReceiverId);
}

TEST(ReferenceDocking, AFastClosureWarnsAndShowsTheSlackWaveAndItsTensionSpike) {
  // fast_closure.yaml: 2.5 m/s, inside the latch window but beyond the reel's 1.5 m/s take-up,
  // the probe stopped 3 mm past the latch plane; the seat's impact sets the basket moving, and
  // its slack runs up the hose at the axial wave speed, unloads the root, and the hose snaps
  // taut again with a tension spike
  constexpr double kWatch_s = 3.0;  // the capture at 1.8 s and 1.2 s after it [s]
  constexpr double kClosure = 2.5;  // the scenario's approach speed [m/s]
  // the closure at the crossing is the probe's speed against a basket at rest: to 10 %
  constexpr double kClosureShare = 0.1;
  const Scenario sc =
      LoadScenario(std::string(AAR_SOURCE_DIR) + "/config/scenarios/fast_closure.yaml");
  const Config config = ConfigWithSegments(kTestSegments, sc.config_overrides);
  const HoseSimParams params = HoseSimParamsFromConfig(config);
  ReferenceSimulator ref(params);
  test::EventLog log;
  const double t0 = ref.outputs().tension_root_N;
  double low = t0, high = t0, t_low = 0.0, t_high = 0.0, peak = 0.0;
  const int frames = static_cast<int>(std::lround(kWatch_s / ref.dt()));
  for (int k = 0; k < frames; ++k) {
    const SimInputs in = ScenarioInputsAt(sc, ScenarioGeometryFromConfig(config), k * ref.dt());
    ASSERT_EQ(ref.Step(in), SimStatus::kOk) << k;
    const SimOutputs& o = ref.outputs();
    log.Take(o, k);
    peak = std::max(peak, o.coupled_peak_tension_N);
    if (log.Count(DockingEventKind::kCapture) == 0) continue;
    if (o.tension_root_N < low) {
      low = o.tension_root_N;
      t_low = o.sim_time_s;
    }
    if (o.tension_root_N > high) {
      high = o.tension_root_N;
      t_high = o.sim_time_s;
    }
  }
  ASSERT_EQ(log.Count(DockingEventKind::kCapture), 1);
  const DockingEvent capture = *log.First(DockingEventKind::kCapture);
  EXPECT_NEAR(capture.closure_speed_mps, kClosure, kClosureShare * kClosure);
  ASSERT_EQ(log.Count(DockingEventKind::kHoseWhipWarning), 1);
  const DockingEvent* w = log.First(DockingEventKind::kHoseWhipWarning);
  EXPECT_GT(w->closure_speed_mps, params.reel.max_take_up_rate);
  EXPECT_LE(w->time_s - capture.time_s, ref.dt() * (1.0 + 1e-9));
  EXPECT_GE(peak, w->force_N);
  // the axial wave's travel time from the basket to the root, L sqrt(mu / EA); the root sees
  // the slack no earlier, less the two frame ends the outputs are sampled at
  const SteadyStateParams& sp = params.modal.steady;
  const double travel = sp.length * std::sqrt(sp.linear_density / sp.axial_stiffness);
  std::printf(
      "reference fast closure: capture at %.3f s at %.2f m/s, whip warning +%.3f s at %.2f "
      "m/s; root tension %.0f N before, lowest %.0f N at +%.3f s (axial travel %.3f s), highest "
      "%.0f N at +%.3f s; peak while coupled %.0f N; %d disconnects, %d breakaways\n",
      capture.time_s, capture.closure_speed_mps, w->time_s - capture.time_s, w->closure_speed_mps,
      t0, low, t_low - capture.time_s, travel, high, t_high - capture.time_s, peak,
      log.Count(DockingEventKind::kDisconnect), log.Count(DockingEventKind::kBreakaway));
  EXPECT_LT(low, params.reel.slack_tension);  // the slack reaches the root
  EXPECT_GE(t_low - capture.time_s, travel - 2.0 * ref.dt());
  EXPECT_GT(high, t0);  // and the spike follows it
  EXPECT_GT(t_high, t_low);
}

TEST(ReferenceDocking, TheCoupledSteadyStateIsTheHeldEndSteadyState) {
  // the modal model's case (modal_simulator_test.cpp): in the free stream alone, captured centred
  // at 1.5 m/s, moved to the probe position over 2 s and held 20 s; issue acceptance 1 mm and 1 %
  // root tension against `aar_sim steady --hold` there
  constexpr double kPosition = 1e-3;  // [m]
  constexpr double kTension = 0.01;   // [-]
  test::DockingRun run(
      test::FreeStreamOverrides({"reference.segments=" + std::to_string(kTestSegments)}),
      HoseModelKind::kReference);
  test::EventLog log;
  ASSERT_GE(test::Approach(run, log, 1.5, Vec3::Zero()), 0);
  for (const test::EquilibriumProbe& probe : test::EquilibriumProbes(run, run.tip_A())) {
    SCOPED_TRACE(probe.name);
    const test::CoupledEquilibrium e = test::SettleCoupled(run, probe.at_A, 2.0, 20.0);
    ASSERT_TRUE(e.held.ok()) << e.held.message;
    test::PrintEquilibrium("reference", probe, e);
    // 0.1 m up, a push-in: the reel takes in until the root tension is its set value, and the
    // held end is solved at the reel's length (the modal model, at its fixed length, does not
    // meet it)
    EXPECT_LE(e.position_error_m(), kPosition);
    EXPECT_LE(e.tension_error(), kTension);
  }
}

// ---- the reel in the loop: a push-in changes the hose's length ----

/// The reference's node count, for the push-in runs (test::RunPushIn).
std::function<int()> SegmentsOf(const test::DockingRun& run) {
  const auto& ref = dynamic_cast<const ReferenceSimulator&>(run.sim());
  return [&ref] { return ref.model().segments(); };
}

TEST(ReferenceReel, APushInTheReelCanFollowHoldsItsTensionAndMovesTheBasketWithoutSteps) {
  // issue acceptance: root tension within 10 % of the reel's set value during a push-in, and no
  // basket step above the probe's motion in one frame plus 2 mm at 1 m/s. 3 m at 1 m/s, two thirds
  // of the reel's 1.5 m/s take-up limit (at the limit itself the reel has no margin to take up
  // the slack the capture's impact leaves, and the tension stays 30-45 % low: docs/docking.md),
  // takes two of the 1.5 m segments in (merges at l_r < 0.75 m). The tension is checked from the
  // end of the speed ramp (the push at its speed) to the end of the hold, the steps from 0.1 s
  // after the capture (before, the seat's impact draws the basket onto the probe: the capture
  // transient, printed)
  constexpr double kTension = 0.10;
  constexpr double kStep = 2e-3;          // [m]
  constexpr double kCaptureSettle = 0.1;  // [s]
  constexpr double kRamp = 1.0;           // [s]
  test::DockingRun run = ReferenceDockingRun();
  const HoseReelParams& reel = run.params().reel;
  const test::PushInRun r = test::RunPushIn(run, 1.0, 3.0, 0.5, kRamp, SegmentsOf(run));
  ASSERT_TRUE(r.coupled) << r.log.Count(DockingEventKind::kDisconnect) << " disconnects, "
                         << r.log.Count(DockingEventKind::kBreakaway) << " breakaways";
  const double captured = r.time_s.front() - run.dt();
  const double worst_tension = test::LargestTensionErrorFrom(r, reel.set_tension, captured + kRamp);
  const double worst_step = test::LargestFrom(r, r.step_excess_m, captured + kCaptureSettle);
  std::printf(
      "[measured] reference push-in 3 m at 1 m/s: %d -> %d segments, reel %.3f m, root tension "
      "within %.2f %% of %.0f N from the push's speed on, worst basket step beyond the probe's "
      "%.3f mm (%.3f mm in a node change's frame; %.3f mm in the capture's first 0.1 s), %d whip "
      "warnings (the first %.3f s after the capture)\n",
      r.segments.front(), r.segments.back(), run.params().modal.steady.length - r.length_m.back(),
      worst_tension * 1e2, reel.set_tension, worst_step * 1e3, r.worst_merge_excess_m * 1e3,
      test::LargestFrom(r, r.step_excess_m, captured) * 1e3,
      r.log.Count(DockingEventKind::kHoseWhipWarning),
      r.log.First(DockingEventKind::kHoseWhipWarning) != nullptr
          ? r.log.First(DockingEventKind::kHoseWhipWarning)->time_s - captured
          : -1.0);
  EXPECT_LE(r.segments.back(), kTestSegments - 2);
  EXPECT_LT(worst_tension, kTension);
  EXPECT_LE(worst_step, kStep);
  EXPECT_LE(r.worst_merge_excess_m, kStep);
}

TEST(ReferenceReel, APushInFasterThanTheReelWarnsGoesSlackAndSnapsTaut) {
  // 2.5 m/s, beyond the reel's 1.5 m/s: one whip warning; the hose goes slack along its length
  // (its least segment tension below the reel's slack threshold once the push is at its speed),
  // and when the reel, still at its limit after the probe has stopped, has taken the slack up,
  // the hose snaps taut: a force on the probe above the set tension, here at an angle that breaks
  // the probe away (above the disconnect force more than the breakaway cone off the axis)
  constexpr double kRamp = 0.5;  // [s]
  test::DockingRun run = ReferenceDockingRun();
  const HoseReelParams& reel = run.params().reel;
  const test::PushInRun r = test::RunPushIn(run, 2.5, 3.5, 2.0, kRamp, SegmentsOf(run));
  const double captured = r.time_s.front() - run.dt();
  // the least tension along the hose once at speed, and the root's highest after it
  double slack_at = -1.0;
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < r.least_N.size(); ++k) {
    if (r.time_s[k] < captured + kRamp) continue;
    if (r.least_N[k] < lowest) {
      lowest = r.least_N[k];
      slack_at = r.time_s[k];
    }
  }
  const DockingEvent* released = r.log.First(DockingEventKind::kBreakaway);
  const double snap = std::max(test::LargestFrom(r, r.tension_N, slack_at),
                               released != nullptr ? released->force_N : 0.0);
  std::printf(
      "[measured] reference push-in 3.5 m at 2.5 m/s: %d whip warnings, least segment tension "
      "%.0f N at %.3f s, then the hose snaps taut at %.0f N (set %.0f N; push-in ends at %.3f s), "
      "peak while coupled %.0f N, reel %.3f m, %s\n",
      r.log.Count(DockingEventKind::kHoseWhipWarning), lowest, slack_at, snap, reel.set_tension,
      r.hold_start_s, r.peak_N, run.params().modal.steady.length - r.length_m.back(),
      released != nullptr ? "breakaway" : (r.coupled ? "coupled to the end" : "disconnected"));
  if (released != nullptr) {
    std::printf("[measured] breakaway at %.3f s at %.0f N (breakaway force %.0f N)\n",
                released->time_s, released->force_N, run.params().docking.latch.breakaway_force);
  }
  EXPECT_EQ(r.log.Count(DockingEventKind::kHoseWhipWarning), 1);
  EXPECT_LT(lowest, reel.slack_tension);
  EXPECT_GT(snap, reel.set_tension);
  if (released != nullptr) {  // released by the snap, after the slack and the push
    EXPECT_GT(released->time_s, r.hold_start_s);
    EXPECT_GE(released->force_N, run.params().docking.latch.disconnect_force);
  }
  EXPECT_EQ(r.log.Count(DockingEventKind::kDisconnect), 0);
}

TEST(ReferenceReel, TheCoupledSteadyStatePushedInIsTheHeldEndSteadyStateAtTheReelsLength) {
  // issue acceptance: 1 mm and 1 % root tension against `aar_sim steady --hold` at the probe
  // position 1.5 m pushed in along the basket axis, with the length the reel settled at; the
  // push-in over 10 s (a cosine ramp, at most 0.24 m/s), then 10 s held
  constexpr double kPosition = 1e-3;  // [m]
  constexpr double kTension = 0.01;   // [-]
  test::DockingRun run(
      test::FreeStreamOverrides({"reference.segments=" + std::to_string(kTestSegments)}),
      HoseModelKind::kReference);
  test::EventLog log;
  ASSERT_GE(test::Approach(run, log, 1.5, Vec3::Zero()), 0);
  const test::EquilibriumProbe probe{"1.5 m in", run.tip_A() + 1.5 * run.axis_A(), true};
  const test::CoupledEquilibrium e = test::SettleCoupled(run, probe.at_A, 10.0, 10.0);
  ASSERT_TRUE(e.held.ok()) << e.held.message;
  test::PrintEquilibrium("reference", probe, e);
  const auto& ref = dynamic_cast<const ReferenceSimulator&>(run.sim());
  std::printf("[measured] reel length %.4f m, %d segments\n", run.sim().outputs().hose_length_m,
              ref.model().segments());
  EXPECT_LT(run.sim().outputs().hose_length_m, run.params().modal.steady.length - 1.0);
  EXPECT_LT(ref.model().segments(), kTestSegments);
  EXPECT_LE(e.position_error_m(), kPosition);
  EXPECT_LE(e.tension_error(), kTension);
}

TEST(ReferenceDocking, OfTwoReceiversAtTheBasketTheFirstCaptureWinsTheOtherOnlyTouches) {
  // the modal model's two-receiver case (modal_simulator_test.cpp): the second receiver flies
  // the first's approach 0.15 m behind it, 5 mm off the axis, to 3 mm past the latch plane
  constexpr double kClosure = 1.5;  // [m/s]
  constexpr double kLag = 0.15;     // [m]
  // 1000 Hz: the second's tip ends its frames into the seat at most 1.5 mm past the latch plane
  test::DockingRun run({"reference.segments=" + std::to_string(kTestSegments), "node.rate_hz=1000"},
                       HoseModelKind::kReference);
  const test::TwoReceiverRun r =
      test::TwoAtTheBasket(run, kClosure, kLag, Vec3(0.0, 5e-3, 0.0), 0.0);
  ASSERT_GE(r.first_capture, 0);
  EXPECT_EQ(r.captures, 1U);
  EXPECT_EQ(r.coupled_id, test::DockingRun::kReceiverId);
  EXPECT_EQ(run.sim().outputs().coupling, CouplingState::kCoupled);
  ASSERT_EQ(r.log.Count(DockingEventKind::kCapture), 1);
  EXPECT_EQ(r.log.First(DockingEventKind::kCapture)->receiver_id, test::DockingRun::kReceiverId);
  EXPECT_EQ(r.log.Count(DockingEventKind::kDisconnect), 0);
  EXPECT_EQ(r.log.Count(DockingEventKind::kBreakaway), 0);
  // the reference counts contacts (no contact events): the first receiver's alone, on the same
  // approach, and one more of the second
  test::DockingRun alone(
      {"reference.segments=" + std::to_string(kTestSegments), "node.rate_hz=1000"},
      HoseModelKind::kReference);
  test::EventLog log;
  ASSERT_GE(test::Approach(alone, log, kClosure, Vec3::Zero()), 0);
  const std::uint64_t first_contacts = alone.sim().outputs().docking.contacts;
  EXPECT_GT(run.sim().outputs().docking.contacts, first_contacts);
  std::printf(
      "reference two receivers: capture by %u in frame %lld, %llu contacts (%llu of the first "
      "alone)\n",
      r.coupled_id, static_cast<long long>(r.first_capture),
      static_cast<unsigned long long>(run.sim().outputs().docking.contacts),
      static_cast<unsigned long long>(first_contacts));
}

TEST(ReferenceDocking, ARimStrikeMovesTheBasketWithoutCapture) {
  test::DockingRun run = ReferenceDockingRun();
  test::EventLog log;
  const Vec3 start = run.sim().outputs().p_AD;
  const double rim = run.params().docking.contact.basket.rim_radius;
  EXPECT_EQ(test::Approach(run, log, 1.5, Vec3(0.0, rim, 0.0), 1.5, 1.0, 1.5), -1);
  EXPECT_GE(run.sim().outputs().docking.contacts, 1U);
  EXPECT_EQ(run.sim().outputs().docking.captures, 0U);
  // at rest without contact: whatever moved it is the strike
  constexpr double kMoved = 1e-3;  // [m]
  EXPECT_GT((run.sim().outputs().p_AD - start).norm(), kMoved);
}

}  // namespace
}  // namespace aar
