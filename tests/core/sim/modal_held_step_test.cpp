#include "core/sim/modal_held_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/config/config.hpp"
#include "core/config/model_params.hpp"
#include "core/config/scenario_file.hpp"
#include "core/sim/modal_simulator.hpp"
#include "core/sim/scenario.hpp"
#include "core/sim/scenario_run.hpp"
#include "tests/support/alloc_counter.hpp"
#include "tests/support/test_config.hpp"

namespace aar {
namespace {

const std::string kDefaultConfig = test::TestConfigPath();
const std::string kScenarios = std::string(AAR_SOURCE_DIR) + "/config/scenarios/";
constexpr double kEps = std::numeric_limits<double>::epsilon();

/// The default configuration with every flow field on (bow wave, moderate turbulence).
Config EveryFlowField(std::vector<std::string> sets = {}) {
  sets.push_back("flow.receiver_bow_wave.enabled=true");
  sets.push_back("flow.turbulence.enabled=true");
  sets.push_back("flow.turbulence.severity=moderate");
  return LoadConfig(kDefaultConfig, sets);
}

/// A model, its environment and the frame inputs of the approach at `time` (the receiver close).
struct ApproachFrame {
  explicit ApproachFrame(const Config& c, double time = 20.0)
      : config(c),
        params(HoseSimParamsFromConfig(config)),
        geometry(ScenarioGeometryFromConfig(config)),
        scenario(LoadScenario(kScenarios + "approach.yaml")),
        sim(params),
        environment(params.environment),
        state(environment.MakeState()),
        inputs(ScenarioInputsAt(scenario, geometry, time)),
        frame(environment.Frame(inputs.tanker, state)) {
    integrator.dt = sim.dt();
    integrator.implicit_table = params.integrator.implicit_table;
    integrator.explicit_table = params.integrator.explicit_table;
  }
  Config config;
  HoseSimParams params;
  ScenarioGeometry geometry;
  Scenario scenario;
  ModalSimulator sim;
  HoseEnvironment environment;
  EnvironmentState state;
  SimInputs inputs;
  HoseFrame frame;
  ImexParams integrator;
};

/// A displaced, moving state: the ARKODE integration of the gust scenario at the peak of its
/// swing (8.7 s, the basket 2.4 m from its steady position, docs/validation.md §2).
std::vector<double> DisplacedState(const Config& config) {
  const Scenario gust = LoadScenario(kScenarios + "gust.yaml");
  ModalSimulator sim(HoseSimParamsFromConfig(config));
  const ScenarioGeometry geometry = ScenarioGeometryFromConfig(config);
  for (int k = 0; k < 870; ++k) sim.Step(ScenarioInputsAt(gust, geometry, 0.01 * k));
  ModalSimState state = sim.MakeState();
  sim.Snapshot(state);
  return std::vector<double>(state.y.data(), state.y.data() + state.y.size());
}

TEST(ModalHeldStep, AirAtEveryPointIsTheEnvironmentsAir) {
  // every term at every point (no stations) on the model's own rule: the same sums as
  // HoseEnvironment::Air in another order, a few eps of |air| ~ 110 m/s
  constexpr double kSameSumsTol = 64 * kEps * 120.0;  // [m/s]
  ApproachFrame s(EveryFlowField());
  ASSERT_TRUE(s.inputs.receiver_present);
  const ModalModel& model = s.sim.model();
  const ModalHeldStep held(model, s.environment, s.integrator, {0, 0});
  ModalHeldStepWorkspace ws(held);
  // at rest in A, so that the positions the air is taken at are those of the coordinates
  std::vector<double> y = DisplacedState(s.config);
  std::fill(y.begin() + model.size(), y.end(), 0.0);
  held.remainder().Kinematics(y.data(), y.data() + model.size(), ws.remainder);
  ASSERT_TRUE(held.SampleAir(ws, s.inputs, s.frame, s.state, y.data()));
  const int points = held.remainder().points();
  std::vector<Vec3> p(static_cast<std::size_t>(points + 1));
  for (int i = 0; i < points; ++i)
    p[static_cast<std::size_t>(i)] = ModalRemainder::Point(ws.remainder, i);
  p.back() = ws.remainder.x0;
  std::vector<Vec3> air(p.size());
  EnvironmentWorkspace scratch;
  ASSERT_TRUE(s.environment.Air(s.inputs, s.frame, s.state, scratch, p, air));
  for (int i = 0; i < points; ++i) {
    EXPECT_LT(
        (ws.loads.air_A[static_cast<std::size_t>(i)] - air[static_cast<std::size_t>(i)]).norm(),
        kSameSumsTol)
        << "point " << i;
  }
  EXPECT_LT((ws.loads.air_basket_A - air.back()).norm(), kSameSumsTol);
  // the bow wave takes part: without it the air near the basket differs
  const HoseEnvironment no_bow(
      test::TestSimParams({"flow.turbulence.enabled=true", "flow.turbulence.severity=moderate"})
          .environment);
  std::vector<Vec3> calm(p.size());
  ASSERT_TRUE(no_bow.Air(s.inputs, s.frame, s.state, scratch, p, calm));
  constexpr double kBowWaveSeen = 0.1;  // [m/s], a small part of its ~1-5 m/s near the nose
  double bow = 0.0;
  for (std::size_t i = 0; i < air.size(); ++i) bow = std::max(bow, (air[i] - calm[i]).norm());
  EXPECT_GT(bow, kBowWaveSeen);
}

/// Largest difference [m/s] between the air of `stations` mean-field stations and the air with
/// the mean field at every point, at a displaced state.
double StationAirError(const ApproachFrame& s, int stations) {
  const ModalModel& model = s.sim.model();
  const ModalHeldStep exact(model, s.environment, s.integrator, {28, 0});
  const ModalHeldStep approx(model, s.environment, s.integrator, {28, stations});
  ModalHeldStepWorkspace we(exact), wa(approx);
  // the hose at the predicted middle of the frame, as Step() takes it
  const std::vector<double> y = DisplacedState(s.config);
  const Eigen::VectorXd y_hat =
      exact.predictor() * Eigen::Map<const Eigen::VectorXd>(y.data(), 2 * model.size());
  exact.remainder().Kinematics(y_hat.data(), y_hat.data() + model.size(), we.remainder);
  approx.remainder().Kinematics(y_hat.data(), y_hat.data() + model.size(), wa.remainder);
  exact.SampleAir(we, s.inputs, s.frame, s.state, y.data());
  approx.SampleAir(wa, s.inputs, s.frame, s.state, y.data());
  double worst = (we.loads.air_basket_A - wa.loads.air_basket_A).norm();
  for (int i = 0; i < exact.remainder().points(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    worst = std::max(worst, (we.loads.air_A[k] - wa.loads.air_A[k]).norm());
  }
  return worst;
}

TEST(ModalHeldStep, MeanFieldStationsConverge) {
  // the wake is analytic along the hose (the nearest vortex core 3.9 m away, cores 0.5 m), but
  // a displaced hose samples it along its own shape, whose high functions the polynomial
  // through the stations does not follow: at the gust's swing the error falls by more than 2x
  // per two stations and at the default 11 is below 1 % of the smallest wake increment along
  // the hose (1.9 m/s at the root); docs/validation.md §4 has what it does to the basket
  constexpr double kConvergencePerTwoStations = 2.0;
  constexpr double kDefaultStationsTol = 0.01 * 1.9;  // [m/s]
  ApproachFrame s(EveryFlowField());
  const double e7 = StationAirError(s, 7);
  const double e9 = StationAirError(s, 9);
  const double e11 = StationAirError(s, 11);
  EXPECT_GT(e7, kConvergencePerTwoStations * e9);
  EXPECT_GT(e9, kConvergencePerTwoStations * e11);
  EXPECT_LT(e11, kDefaultStationsTol);
}

TEST(ModalHeldStep, StepIsTheCollapsedMethod) {
  // y_1 = R(hA) y + h S(hA) [0; M^-1 R_c(y_hat)], y_hat = (I + hA/2) y, R_c the coarse model's
  // remainder with its frame loads: the same products regrouped (Phi folds K_a^c, C^c), a few
  // eps of the largest term h S M^-1 Q_a0 ~ 1e-3 relative to |y| ~ 0.5: 1e3 eps of |y|
  constexpr double kRegroupedRel = 1e3 * kEps;
  ApproachFrame s(EveryFlowField());
  const ModalModel& model = s.sim.model();
  const int n = model.size();
  HeldStepParams p;
  p.single_precision = false;
  const ModalHeldStep held(model, s.environment, s.integrator, p);
  ModalHeldStepWorkspace ws(held);
  ModalLoadsInput frame_loads;
  frame_loads.a_origin_A = Vec3(0.2, -0.4, 0.8);
  frame_loads.w_A = Vec3(0.0, 0.0, 0.02);
  frame_loads.dw_A = Vec3(0.0, 0.0, 0.01);
  frame_loads.density = model.params().steady.air.density;
  std::vector<double> y = DisplacedState(s.config);
  const std::vector<double> y0 = y;
  ASSERT_EQ(held.Step(ws, s.inputs, s.frame, s.state, frame_loads, y.data()), SimStatus::kOk);

  // the same step from its definition, with the coarse model's own functions
  const ModalModel& coarse = held.remainder_model();
  const LinearRkOperators ops(model.FirstOrderMatrix(), s.integrator);
  const Eigen::Map<const Eigen::VectorXd> yv(y0.data(), 2 * n);
  const Eigen::VectorXd y_hat = held.predictor() * yv;
  ModalShape shape;
  coarse.Shape(y_hat.data(), y_hat.data() + n, shape, false);
  ModalLoadsInput loads = ws.loads;  // the air the step sampled
  coarse.FrameAndContactForces(shape, loads, loads.frame_forces.data());
  CoordinateVector r(n);
  coarse.Remainder(y_hat.data(), y_hat.data() + n, loads, shape, r.data());
  Eigen::VectorXd g = Eigen::VectorXd::Zero(2 * n);
  g.tail(n) = model.mass_inverse() * r;
  const Eigen::VectorXd expected = ops.propagator() * yv + ops.dt() * ops.forcing_response() * g;
  const Eigen::Map<const Eigen::VectorXd> got(y.data(), 2 * n);
  EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), kRegroupedRel * yv.cwiseAbs().maxCoeff());
  EXPECT_GT((got - yv).norm(), 1e3 * kRegroupedRel);  // it moved
}

TEST(ModalHeldStep, SinglePrecisionStaysWithinAMicrometreOfDouble) {
  // the products in float round the state's increment over a frame (|delta y| < 0.1 in the gust
  // swing) to 6e-8 of itself: 6e-9 per frame, 3e-6 over 500 frames if every rounding added up
  // in one direction, far less as they do not and the hose's damping forgets them; the
  // remainder's kinematics in float move its points by 6e-8 of their departures (1e-7 m), a
  // load change of K_a 1e-7 m that the step's compliance turns into less than that; 1e-6 m or m/s
  constexpr double kFloatTol = 1e-6;
  ApproachFrame s(EveryFlowField());
  const Scenario gust = LoadScenario(kScenarios + "gust.yaml");
  const ModalModel& model = s.sim.model();
  HeldStepParams dual;
  dual.single_precision = false;
  const ModalHeldStep a(model, s.environment, s.integrator, {});
  const ModalHeldStep b(model, s.environment, s.integrator, dual);
  ModalHeldStepWorkspace wa(a), wb(b);
  ModalLoadsInput frame_loads;
  frame_loads.density = model.params().steady.air.density;
  std::vector<double> ya = DisplacedState(s.config);
  std::vector<double> yb = ya;
  EnvironmentState state = s.environment.MakeState();
  double worst = 0.0;
  for (int k = 0; k < 500; ++k) {
    const SimInputs in = ScenarioInputsAt(gust, s.geometry, 8.7 + 0.01 * k);
    const HoseFrame frame = s.environment.Frame(in.tanker, state);
    ASSERT_EQ(a.Step(wa, in, frame, state, frame_loads, ya.data()), SimStatus::kOk);
    ASSERT_EQ(b.Step(wb, in, frame, state, frame_loads, yb.data()), SimStatus::kOk);
    s.environment.Advance(frame, state);
    for (std::size_t i = 0; i < ya.size(); ++i) worst = std::max(worst, std::abs(ya[i] - yb[i]));
  }
  EXPECT_LT(worst, kFloatTol);
}

/// The largest basket distance [m] between the held and the ARKODE integrations of the first
/// `seconds` of the gust scenario at `rate_hz`.
double HeldAgainstArkode(double rate_hz, double seconds) {
  const Scenario scenario = LoadScenario(kScenarios + "gust.yaml");
  const std::string rate = "node.rate_hz=" + std::to_string(rate_hz);
  const Config arkode_config =
      LoadConfigForScenario(kDefaultConfig, scenario, {rate, "hose.integrator.method=arkode"});
  const Config held_config =
      LoadConfigForScenario(kDefaultConfig, scenario, {rate, "hose.integrator.method=held"});
  ModalSimulator arkode(HoseSimParamsFromConfig(arkode_config));
  ModalSimulator held(HoseSimParamsFromConfig(held_config));
  const ScenarioGeometry geometry = ScenarioGeometryFromConfig(arkode_config);
  const auto frames = static_cast<int>(std::lround(seconds * rate_hz));
  double worst = 0.0;
  for (int k = 0; k < frames; ++k) {
    const SimInputs in = ScenarioInputsAt(scenario, geometry, k / rate_hz);
    arkode.Step(in);
    held.Step(in);
    worst = std::max(worst, (arkode.outputs().p_AD - held.outputs().p_AD).norm());
  }
  return worst;
}

TEST(ModalHeldStep, ApproachesTheArkodeIntegrationAtFirstOrderInTheFrameStep) {
  // the prediction (I + hA/2) y_n misses the remainder's own part of the half frame, O(h), so the
  // held remainder errs by O(h) times its own dependence on the state: first order. Over the
  // gust's pulse (5-9 s) halving the frame step must cut the distance from the ARKODE
  // integration (third order, its own error far below) by 2, less 0.3 in the exponent for the
  // next term; and at the default 100 Hz it stays within a tenth of the modal model's distance
  // from the reference in this scenario (7.4 cm RMS, docs/validation.md §2)
  constexpr double kMinOrder = 1.0 - 0.3;
  constexpr double kHeldBudget = 0.1 * 0.074;  // [m]
  constexpr double kSeconds = 9.0;
  const double coarse = HeldAgainstArkode(100.0, kSeconds);
  const double fine = HeldAgainstArkode(200.0, kSeconds);
  EXPECT_GT(std::log2(coarse / fine), kMinOrder) << coarse << " m at 100 Hz, " << fine << " m";
  EXPECT_LT(coarse, kHeldBudget);
}

TEST(ModalHeldStep, StepsAllocateNothing) {
  ApproachFrame s(EveryFlowField());
  const ModalModel& model = s.sim.model();
  const ModalHeldStep held(model, s.environment, s.integrator, {});
  ModalHeldStepWorkspace ws(held);
  ModalLoadsInput frame_loads;
  frame_loads.density = model.params().steady.air.density;
  std::vector<double> y = DisplacedState(s.config);
  EnvironmentState state = s.environment.MakeState();
  test::AllocationCounter counter;
  for (int k = 0; k < 1000; ++k) {
    const SimInputs in = ScenarioInputsAt(s.scenario, s.geometry, 0.04 * k);
    const HoseFrame frame = s.environment.Frame(in.tanker, state);
    held.Step(ws, in, frame, state, frame_loads, y.data());
    s.environment.Advance(frame, state);
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(counter.mallocs(), 0u);  // Eigen's temporaries included
}

TEST(ModalHeldStep, ATurbulenceStateOfAnotherGeneratorIsBadInput) {
  ApproachFrame s(EveryFlowField());
  const ModalModel& model = s.sim.model();
  const ModalHeldStep held(model, s.environment, s.integrator, {});
  ModalHeldStepWorkspace ws(held);
  EnvironmentState other;  // an empty gust history
  std::vector<double> y = DisplacedState(s.config);
  const std::vector<double> kept = y;
  ModalLoadsInput frame_loads;
  EXPECT_EQ(held.Step(ws, s.inputs, s.frame, other, frame_loads, y.data()), SimStatus::kBadInput);
  EXPECT_EQ(y, kept);
}

TEST(ModalHeldStep, RejectsCountsOutOfRange) {
  ApproachFrame s(EveryFlowField());
  const ModalModel& model = s.sim.model();
  EXPECT_THROW(ModalHeldStep(model, s.environment, s.integrator, {5, 11}), std::invalid_argument);
  EXPECT_THROW(ModalHeldStep(model, s.environment, s.integrator, {28, 2}), std::invalid_argument);
  EXPECT_THROW(ModalHeldStep(model, s.environment, s.integrator, {28, kMaxMeanFieldStations + 1}),
               std::invalid_argument);
}

}  // namespace
}  // namespace aar
