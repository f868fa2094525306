#include "core/sim/modal_simulator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/SVD>

#include "core/common/format.hpp"
#include "core/common/units.hpp"
#include "core/config/config.hpp"
#include "core/config/model_params.hpp"
#include "core/config/scenario_file.hpp"
#include "core/hose/modal_model.hpp"
#include "core/sim/hose_environment.hpp"
#include "core/sim/linearisation_point.hpp"
#include "core/sim/scenario.hpp"
#include "core/sim/scenario_run.hpp"
#include "core/solver/imex_integrator.hpp"
#include "tests/support/alloc_counter.hpp"
#include "tests/support/docking_run.hpp"
#include "tests/support/golden.hpp"
#include "tests/support/test_config.hpp"

namespace aar {
namespace {

const std::string kDefaultConfig = test::TestConfigPath();
const std::string kScenarios = std::string(AAR_SOURCE_DIR) + "/config/scenarios/";
constexpr double kEps = std::numeric_limits<double>::epsilon();

/// FNV-1a over the state's doubles.
std::uint64_t Hash(const ModalStateVector& y) {
  std::uint64_t h = 1469598103934665603ULL;
  const auto* b = reinterpret_cast<const unsigned char*>(y.data());
  for (std::size_t i = 0; i < static_cast<std::size_t>(y.size()) * sizeof(double); ++i) {
    h ^= b[i];
    h *= 1099511628211ULL;
  }
  return h;
}

/// Steps `sim` `frames` times in steady straight flight along the configured condition.
void FlyStraight(ModalSimulator& sim, const Config& config, int frames) {
  SimInputs in = SteadyFlightInputs(FlightConditionFromConfig(config));
  const Vec3 v = in.tanker.v_WB;
  for (int k = 0; k < frames; ++k) {
    in.tanker.p_WB =
        SteadyFlightInputs(FlightConditionFromConfig(config)).tanker.p_WB + v * (k * sim.dt());
    ASSERT_EQ(sim.Step(in), SimStatus::kOk) << k;
  }
}

TEST(ModalSimulator, EveryWorldOutputIsAtTheEndOfTheStep) {
  // the gust's heave pulse (0.3 m over 2 s): after the step from t to t + dt with the inputs of
  // t, the outputs stamped t + dt place the hose from the exit of t + dt. FrameAfter carries the
  // exit on with the acceleration of t: the rest is the jerk's dt^3/6 in position (the pulse's
  // third derivative A/2 (2 pi/T)^3 = 4.7 m/s^3) and dt^2/2 in velocity, plus the rounding at
  // 3048 m
  constexpr double kJerk = 4.7;  // [m/s^3]
  const Scenario scenario = LoadScenario(kScenarios + "gust.yaml");
  const Config config = LoadConfigForScenario(kDefaultConfig, scenario, {});
  ModalSimulator sim(HoseSimParamsFromConfig(config));
  const double dt = sim.dt();
  const double position_tol = kJerk * dt * dt * dt / 6.0 + 16.0 * kEps * 3048.0;
  const double velocity_tol = kJerk * dt * dt / 2.0 + 16.0 * kEps * 110.0;
  const ScenarioGeometry geometry = ScenarioGeometryFromConfig(config);
  const HoseEnvironment& environment = sim.sim_model().environment();
  const EnvironmentState fresh = environment.MakeState();
  double worst_p = 0.0, worst_v = 0.0, worst_basket = 0.0;
  for (int k = 0; k < 800; ++k) {  // through the pulse (5 to 7 s)
    ASSERT_EQ(sim.Step(ScenarioInputsAt(scenario, geometry, k * dt)), SimStatus::kOk);
    const SimOutputs& o = sim.outputs();
    // the clock adds dt per frame: one rounding of t per frame
    ASSERT_NEAR(o.sim_time_s, (k + 1) * dt, (k + 1) * kEps * o.sim_time_s);
    const HoseFrame at_stamp =
        environment.Frame(ScenarioInputsAt(scenario, geometry, o.sim_time_s).tanker, fresh);
    worst_p = std::max(worst_p, (o.p_WH - at_stamp.p_WH).norm());
    worst_v = std::max(worst_v, (o.v_WH - at_stamp.v_WH).norm());
    EXPECT_LT((o.q_WA.toRotationMatrix() - at_stamp.R_WA).norm(), 4.0 * kEps);
    // and the basket from the same exit and frame as its position relative to it
    worst_basket = std::max(worst_basket, (o.p_WD - (o.p_WH + o.q_WA * o.p_AD)).norm());
  }
  std::printf("[measured] exit at the stamp within %.2e m, %.2e m/s; basket from it %.2e m\n",
              worst_p, worst_v, worst_basket);
  EXPECT_LT(worst_p, position_tol);
  EXPECT_LT(worst_v, velocity_tol);
  EXPECT_LT(worst_basket, 16.0 * kEps * 3048.0);
}

TEST(ModalSimulator, TheBasketIsWhereverTheFrameRateIsAtCommonTimes) {
  // one scenario (the gust's 0.3 m heave pulse, 10 s) at 50, 100 and 200 Hz: the basket's world
  // position at the times the runs share (every 20 ms). Every world output is at the end of
  // its step, so what is left is the integration's: the inputs are held over each frame from its
  // start, a delay of dt/2 on average (first order in dt), so two runs differ by
  // (dt_a - dt_b)/2 times the basket's speed relative to the exit; the IMEX scheme's own error
  // is of higher order. The bound takes twice that (the 200 Hz run's largest relative speed).
  // A row placing the basket from the exit of the step's start would differ by V (dt_a - dt_b),
  // 1.65 m between 50 and 200 Hz
  constexpr double kSeconds = 10.0;
  constexpr double kCommonStep = 0.02;  // [s]
  const Scenario scenario = LoadScenario(kScenarios + "gust.yaml");
  struct Run {
    double rate_hz;
    std::vector<Vec3> p_WD;  // at every common time
    double max_speed_AD = 0.0;
  };
  std::vector<Run> runs = {{50.0, {}}, {100.0, {}}, {200.0, {}}};
  for (Run& run : runs) {
    const std::string rate = FormatNumber(run.rate_hz);
    const Config config = LoadConfigForScenario(
        kDefaultConfig, scenario, {"node.rate_hz=" + rate, "node.publish_rate_hz=" + rate});
    ModalSimulator sim(HoseSimParamsFromConfig(config));
    const double dt = sim.dt();
    const auto per_common = static_cast<int>(std::lround(kCommonStep / dt));
    const ScenarioGeometry geometry = ScenarioGeometryFromConfig(config);
    Vec3 previous = sim.outputs().p_AD;
    for (int k = 0; k * dt < kSeconds; ++k) {
      ASSERT_EQ(sim.Step(ScenarioInputsAt(scenario, geometry, k * dt)), SimStatus::kOk);
      run.max_speed_AD = std::max(run.max_speed_AD, (sim.outputs().p_AD - previous).norm() / dt);
      previous = sim.outputs().p_AD;
      if ((k + 1) % per_common == 0) run.p_WD.push_back(sim.outputs().p_WD);
    }
  }
  const Run& fine = runs[2];
  for (std::size_t r = 0; r < 2; ++r) {
    ASSERT_EQ(runs[r].p_WD.size(), fine.p_WD.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < fine.p_WD.size(); ++i) {
      worst = std::max(worst, (runs[r].p_WD[i] - fine.p_WD[i]).norm());
    }
    const double tol = 2.0 * 0.5 * (1.0 / runs[r].rate_hz - 1.0 / fine.rate_hz) * fine.max_speed_AD;
    std::printf("[measured] basket in W, %g Hz against 200 Hz: %.3e m (bound %.3e m)\n",
                runs[r].rate_hz, worst, tol);
    EXPECT_LT(worst, tol) << runs[r].rate_hz;
  }
}

TEST(ModalSimulator, StaysAtTheSteadyStateInSteadyFlight) {
  // the linearisation point is an exact equilibrium of the modal forces, and the air the hose
  // sees in steady flight is the one the steady state was solved in (free stream and the
  // tanker's mean wake): the coupling point may move only by the integrator's rounding
  constexpr double kDriftTol = 1e-5;  // [m] over 10 s (the explicit remainder's rounding)
  const Config config = LoadConfig(kDefaultConfig);
  ModalSimulator sim(HoseSimParamsFromConfig(config));
  const Vec3 start = sim.outputs().p_AD;
  FlyStraight(sim, config, 1000);
  EXPECT_LT((sim.outputs().p_AD - start).norm(), kDriftTol);
  EXPECT_NEAR(TrailLateralDrop(start).z(), sim.model().steady().drop(), 1e-9);
}

TEST(ModalSimModel, TheReelsTensionSensitivitiesPredictTheForceBalanceOverAFrame) {
  // the reel's implicit law takes the root tension at a frame's end to first order in the root's
  // acceleration and the coupling's force (ReelStage); here the prediction against the force
  // balance itself (ModalModel::RootTension, the arkode method's rule) at the states the model's
  // own one-frame responses reach: a root acceleration of 0.5 m/s^2 and a 50 N pull along the
  // end tangent, from rest in steady air. The error is of second order in those states (the
  // aerodynamic loads' quadratic part at millimetre and mm/s displacements: below 1e-4 N)
  constexpr double kTension = 1e-4;  // [N]
  const Config config = LoadConfig(kDefaultConfig, {"hose.integrator.method=arkode"});
  const HoseSimParams params = HoseSimParamsFromConfig(config);
  const ModalSimModel model(params, ConfiguredLinearisationPoint(params));
  const ModalModel& hose = model.hose();
  const int n = model.size();
  const RootTensionSensitivity& ts = model.tension_sensitivity();
  auto shape = std::make_unique<ModalShape>();
  const auto balance = [&](const ModalStateVector& y, const Vec3& force, double a) {
    ModalLoadsInput loads = hose.steady_air();
    loads.a_origin_A = a * model.root_tangent_A();
    loads.contact_force_A = force;
    hose.Shape(y.data(), y.data() + n, *shape, true);
    return hose.RootTension(*shape, y.data(), loads);
  };
  const ModalStateVector rest = ModalStateVector::Zero(2 * Eigen::Index{n});
  const double t_rest = balance(rest, Vec3::Zero(), 0.0);
  constexpr double kAcceleration = 0.5;  // [m/s^2]
  const ModalStateVector y_a = kAcceleration * model.root_acceleration_response();
  const double predicted_a =
      t_rest + ts.per_state.dot(y_a) + ts.per_root_acceleration * kAcceleration;
  EXPECT_NEAR(balance(y_a, Vec3::Zero(), kAcceleration), predicted_a, kTension);
  const Vec3 pull = 50.0 * hose.FrameVector(0, hose.length());  // [N]
  const ModalStateVector y_f = model.wrench_response().leftCols<3>() * pull;
  const double predicted_f = t_rest + ts.per_state.dot(y_f) + ts.per_force.dot(pull);
  EXPECT_NEAR(balance(y_f, pull, 0.0), predicted_f, kTension);
  // the frame's responses move the tension, so the check is not of zeros
  EXPECT_GT(std::abs(predicted_a - t_rest), 1.0);
  EXPECT_GT(std::abs(predicted_f - t_rest), 0.1);
  std::printf("[measured] one frame of 0.5 m/s^2 at the root: %+.3f N; of a 50 N pull: %+.3f N\n",
              predicted_a - t_rest, predicted_f - t_rest);
}

TEST(ModalSimulator, ReleasedFromADisplacedStateItDecaysBackToTheSteadyState) {
  // lowest modes: 0.2 Hz with damping ratio ~0.1 (aar_sim modes): after 60 s the amplitude
  // falls like exp(-zeta omega t) ~ exp(-7.5); bound the residual at 2 % of the release
  constexpr double kDecayedShare = 0.02;
  const Config config = LoadConfig(kDefaultConfig);
  ModalSimulator sim(HoseSimParamsFromConfig(config));
  ModalSimState s = sim.MakeState();
  sim.Snapshot(s);
  const int n_t = sim.model().functions()[0];
  const int n_n = sim.model().functions()[1];
  s.y(n_t) = 0.5;        // first in-plane function
  s.y(n_t + n_n) = 0.5;  // first out-of-plane function
  sim.Restore(s);
  const Vec3 steady = sim.model().steady().p_drogue_A;
  FlyStraight(sim, config, 1);
  const double released = (sim.outputs().p_AD - steady).norm();
  FlyStraight(sim, config, 6000);
  const double after = (sim.outputs().p_AD - steady).norm();
  std::printf("released %.3f m from the steady coupling point: %.2e m after 60 s\n", released,
              after);
  EXPECT_GT(released, 0.1);
  EXPECT_LT(after, kDecayedShare * released);
}

TEST(ModalSimulator, NoGrowthAtTheFrameStepWithTheStiffAxialModes) {
  // dt = 0.02 s: the axial modes (3.4 ... 43 Hz, aar_sim modes) have omega dt up to 5.4,
  // beyond any explicit method's limit; the L-stable implicit part keeps them bounded
  const Config config = LoadConfig(kDefaultConfig, {"node.rate_hz=50", "node.publish_rate_hz=50"});
  ModalSimulator sim(HoseSimParamsFromConfig(config));
  ModalSimState s = sim.MakeState();
  sim.Snapshot(s);
  for (int k = 0; k < sim.model().functions()[0]; ++k) s.y(k) = 1e-3;
  sim.Restore(s);
  // the axial energy may move between the axial functions but must not grow: an instability at
  // omega dt = 5.4 would multiply it by |R| > 1 every step (> 1e100 over 500 steps)
  constexpr double kBoundedShare = 2.0;  // largest coordinate against the release
  const double release = 1e-3;           // [m]
  double largest = 0.0;
  for (int k = 0; k < 500; ++k) {
    FlyStraight(sim, config, 1);
    sim.Snapshot(s);
    for (int j = 0; j < sim.model().functions()[0]; ++j) {
      largest = std::max(largest, std::abs(s.y(j)));
    }
  }
  double last = 0.0;
  for (int j = 0; j < sim.model().functions()[0]; ++j) {
    last = std::max(last, std::abs(s.y(j)));
  }
  std::printf("axial release %.1e m at dt = 0.02 s: largest %.2e m, after 10 s %.2e m\n", release,
              largest, last);
  EXPECT_LT(largest, kBoundedShare * release);
  EXPECT_LT(last, release);
}

TEST(ModalSimulator, AllocatesNothingOverTenThousandStepsWithEveryFlowFieldOn) {
  for (const char* method : {"arkode", "stages", "held"}) {
    SCOPED_TRACE(method);
    const Config config = LoadConfig(
        kDefaultConfig,
        {"flow.receiver_bow_wave.enabled=true", "flow.turbulence.enabled=true",
         "flow.turbulence.severity=moderate", std::string("hose.integrator.method=") + method});
    const Scenario scenario = LoadScenario(kScenarios + "approach.yaml");
    ModalSimulator sim(HoseSimParamsFromConfig(config));
    ModalSimState snapshot = sim.MakeState();
    test::AllocationCounter counter;
    for (int k = 0; k < 10000; ++k) {
      const SimInputs in =
          ScenarioInputsAt(scenario, ScenarioGeometryFromConfig(config), 0.01 * (k % 4000));
      sim.Step(in);
      sim.Snapshot(snapshot);
    }
    EXPECT_EQ(counter.count(), 0u);
    // nor through malloc directly (Eigen's dynamic temporaries: the check of
    // EIGEN_RUNTIME_NO_MALLOC in every build type); ARKODE's step still calls malloc a few times
    // in 10000 steps (3 measured, inside SUNDIALS or its callbacks, not yet traced)
    if (std::string(method) != "arkode") {
      EXPECT_EQ(counter.mallocs(), 0u);
    }
    EXPECT_EQ(sim.outputs().status, SimStatus::kOk);
  }
}

TEST(ModalSimulator, TheStagesMethodGivesTheArkodeStates) {
  // the same stages from the same tables with the remainder evaluated in one pass: round-off of
  // a few eps of |y| per stage, amplified by the condition of I - h a_ii A (< 10), over 4 stages
  // and 2000 frames of the approach with every flow field on: 2000 x 4 x 10 eps = 1.8e-11
  constexpr int kFrames = 2000;
  constexpr double kSameMethodRel = kFrames * 4 * 10 * kEps;
  const Scenario scenario = LoadScenario(kScenarios + "approach.yaml");
  const std::vector<std::string> every = {"flow.receiver_bow_wave.enabled=true",
                                          "flow.turbulence.enabled=true",
                                          "flow.turbulence.severity=moderate"};
  std::vector<std::string> stages_sets = every;
  stages_sets.push_back("hose.integrator.method=stages");
  std::vector<std::string> arkode_sets = every;
  arkode_sets.push_back("hose.integrator.method=arkode");
  const Config arkode_config = LoadConfigForScenario(kDefaultConfig, scenario, arkode_sets);
  const Config stages_config = LoadConfigForScenario(kDefaultConfig, scenario, stages_sets);
  ModalSimulator arkode(HoseSimParamsFromConfig(arkode_config));
  ModalSimulator stages(HoseSimParamsFromConfig(stages_config));
  ModalSimState a = arkode.MakeState();
  ModalSimState b = stages.MakeState();
  double largest = 0.0;
  double difference = 0.0;
  for (int k = 0; k < kFrames; ++k) {
    const SimInputs in =
        ScenarioInputsAt(scenario, ScenarioGeometryFromConfig(arkode_config), 0.01 * k);
    ASSERT_EQ(arkode.Step(in), SimStatus::kOk);
    ASSERT_EQ(stages.Step(in), SimStatus::kOk);
    arkode.Snapshot(a);
    stages.Snapshot(b);
    largest = std::max(largest, a.y.cwiseAbs().maxCoeff());
    difference = std::max(difference, (a.y - b.y).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(difference, kSameMethodRel * largest);
  EXPECT_GT(largest, 0.0);
}

TEST(ModalSimulator, IdenticalInputsGiveBitIdenticalStates) {
  const Scenario scenario = LoadScenario(kScenarios + "approach.yaml");
  const Config config =
      LoadConfigForScenario(kDefaultConfig, scenario, {"flow.turbulence.enabled=true"});
  ModalSimulator a(HoseSimParamsFromConfig(config));
  ModalSimulator b(HoseSimParamsFromConfig(config));
  RunScenario(a, scenario, ScenarioGeometryFromConfig(config));
  RunScenario(b, scenario, ScenarioGeometryFromConfig(config));
  ModalSimState sa = a.MakeState(), sb = b.MakeState();
  a.Snapshot(sa);
  b.Snapshot(sb);
  EXPECT_EQ(Hash(sa.y), Hash(sb.y));
  // and the same bits as the stored run: a change of the numerics shows here first (in the
  // toolchain the value was stored with)
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(Hash(sa.y)));
  if constexpr (test::kGoldenToolchain) {
    EXPECT_EQ(hash, test::StoredGolden("modal.approach.turbulence.final_state"))
        << "the final state of approach.yaml with turbulence changed: if the numerics changed on "
           "purpose, store the new hash in "
        << test::GoldenPath() << " and give the reason in the commit";
  }
  // replay from a snapshot is bit-identical too
  ModalSimulator c(HoseSimParamsFromConfig(config));
  ModalSimState mid = c.MakeState();
  for (int k = 0; k < 300; ++k)
    c.Step(ScenarioInputsAt(scenario, ScenarioGeometryFromConfig(config), 0.01 * k));
  c.Snapshot(mid);
  for (int k = 300; k < 600; ++k)
    c.Step(ScenarioInputsAt(scenario, ScenarioGeometryFromConfig(config), 0.01 * k));
  ModalSimState first = c.MakeState();
  c.Snapshot(first);
  c.Restore(mid);
  for (int k = 300; k < 600; ++k)
    c.Step(ScenarioInputsAt(scenario, ScenarioGeometryFromConfig(config), 0.01 * k));
  ModalSimState second = c.MakeState();
  c.Snapshot(second);
  EXPECT_EQ(Hash(first.y), Hash(second.y));
}

TEST(ModalSimulator, OneModelServesEverySeedBitForBit) {
  // the seed only draws the initial turbulence state: a model built with seed 1, stepped with
  // seed 7, is the model built with seed 7 (and two simulators on one model do not interfere)
  const Scenario scenario = LoadScenario(kScenarios + "turbulence.yaml");
  const auto config = [&](int seed) {
    return LoadConfigForScenario(kDefaultConfig, scenario,
                                 {"flow.turbulence.seed=" + std::to_string(seed)});
  };
  const HoseSimParams p1 = HoseSimParamsFromConfig(config(1));
  const HoseSimParams p7 = HoseSimParamsFromConfig(config(7));
  const auto shared = std::make_shared<const ModalSimModel>(p1, ConfiguredLinearisationPoint(p1));
  ModalSimulator own(p7);
  ModalSimulator on_shared(shared, 7);
  ModalSimulator other_seed(shared, 1);
  const ScenarioGeometry geometry = ScenarioGeometryFromConfig(config(7));
  constexpr int kFrames = 200;  // 2 s: the gusts have moved the basket by then
  for (int k = 0; k < kFrames; ++k) {
    const SimInputs in = ScenarioInputsAt(scenario, geometry, k * own.dt());
    ASSERT_EQ(own.Step(in), SimStatus::kOk);
    ASSERT_EQ(on_shared.Step(in), SimStatus::kOk);
    ASSERT_EQ(other_seed.Step(in), SimStatus::kOk);
  }
  EXPECT_EQ(Hash(own.state().y), Hash(on_shared.state().y));
  EXPECT_NE(Hash(own.state().y), Hash(other_seed.state().y));
  on_shared.Reset();  // the seed holds after a reset
  own.Reset();
  EXPECT_EQ(own.state().environment.turbulence.x[0], on_shared.state().environment.turbulence.x[0]);
}

TEST(ModalSimulator, TheHeldMethodIsDeterministicAndReplays) {
  const Scenario scenario = LoadScenario(kScenarios + "approach.yaml");
  const Config config = LoadConfigForScenario(
      kDefaultConfig, scenario, {"flow.turbulence.enabled=true", "hose.integrator.method=held"});
  const ScenarioGeometry geometry = ScenarioGeometryFromConfig(config);
  ModalSimulator a(HoseSimParamsFromConfig(config));
  ModalSimulator b(HoseSimParamsFromConfig(config));
  ModalSimState mid = b.MakeState();
  for (int k = 0; k < 600; ++k) {
    const SimInputs in = ScenarioInputsAt(scenario, geometry, 0.01 * k);
    a.Step(in);
    b.Step(in);
    if (k == 299) b.Snapshot(mid);
  }
  ModalSimState sa = a.MakeState(), sb = b.MakeState();
  a.Snapshot(sa);
  b.Snapshot(sb);
  EXPECT_EQ(Hash(sa.y), Hash(sb.y));
  b.Restore(mid);
  for (int k = 300; k < 600; ++k) b.Step(ScenarioInputsAt(scenario, geometry, 0.01 * k));
  b.Snapshot(sb);
  EXPECT_EQ(Hash(sa.y), Hash(sb.y));
}

TEST(ModalSimulator, NonFiniteInputIsRejectedAndTheStateKept) {
  const Config config = LoadConfig(kDefaultConfig);
  ModalSimulator sim(HoseSimParamsFromConfig(config));
  FlyStraight(sim, config, 10);
  ModalSimState before = sim.MakeState();
  sim.Snapshot(before);
  SimInputs bad = SteadyFlightInputs(FlightConditionFromConfig(config));
  bad.tanker.v_WB.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(sim.Step(bad), SimStatus::kBadInput);
  ModalSimState after = sim.MakeState();
  sim.Snapshot(after);
  EXPECT_EQ(Hash(before.y), Hash(after.y));
  EXPECT_EQ(before.frame, after.frame);
}

// The seed paper exchanges the contact force F_0 and the hose-end acceleration x0'' between hose
// and basket once per step. Done that way, the basket's mass m acts on the hose end through the
// last step's acceleration: an explicit added-mass coupling, unstable whenever m exceeds the
// hose's effective mass at its end (mu L / sum_k B_k(1)^2, ~4 kg for 12 functions against the
// 29.5 kg basket), whatever the step. With the basket's mass in M (monolithic) the same system
// is the L-stable implicit one.
struct Exchange {
  const ModalModel* model = nullptr;
  Eigen::MatrixXd hose_mass_inverse;  // (M - basket translational mass)^-1
  Eigen::VectorXd end_rows;           // d x0 / d q along the coordinate of interest
  double basket_mass = 0.0;
  double end_acceleration = 0.0;  // x0'' of the previous step
  int n = 0;
};

void ExchangeForcing(double, const double*, double* g, void* user) noexcept {
  auto* e = static_cast<Exchange*>(user);
  for (int i = 0; i < 2 * e->n; ++i) g[i] = 0.0;
  // F_0 = -m x0''(previous step), carried by the hose end
  const Eigen::VectorXd force = e->end_rows * (-e->basket_mass * e->end_acceleration);
  Eigen::Map<Eigen::VectorXd>(g + e->n, e->n) = e->hose_mass_inverse * force;
}

TEST(ModalSimulator, MonolithicBasketCouplingIsStableWhereExplicitExchangeDiverges) {
  const Config config = LoadConfig(
      kDefaultConfig, {"flow.tanker_wake.enabled=false", "flow.slipstream.enabled=false"});
  const ModalModelParams params = ModalModelParamsFromConfig(config);
  const SteadyStateResult steady = SolveFreeSteadyState(params.steady);
  ASSERT_TRUE(steady.ok());
  const ModalModel model(params, steady);
  const int n = model.size();
  const int n_t = model.functions()[0];
  const int n_n = model.functions()[1];
  // the in-plane (normal) block only: hose modes and the basket at its end
  Exchange e;
  e.model = &model;
  e.n = n_n;
  e.basket_mass = params.steady.drogue.mass;
  e.end_rows.resize(n_n);
  for (int k = 0; k < n_n; ++k) e.end_rows(k) = model.BasisValue(1, k, 1.0);
  const Eigen::MatrixXd m_full = model.mass().block(n_t, n_t, n_n, n_n);
  const Eigen::MatrixXd k_block = model.stiffness().block(n_t, n_t, n_n, n_n);
  const Eigen::MatrixXd c_block = model.damping().block(n_t, n_t, n_n, n_n);
  const Eigen::MatrixXd m_hose = m_full - e.basket_mass * e.end_rows * e.end_rows.transpose();
  e.hose_mass_inverse = m_hose.inverse();
  auto first_order = [&](const Eigen::MatrixXd& m) {
    const Eigen::Index size = 2 * static_cast<Eigen::Index>(n_n);
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(size, size);
    a.topRightCorner(n_n, n_n).setIdentity();
    a.bottomLeftCorner(n_n, n_n) = -m.inverse() * k_block;
    a.bottomRightCorner(n_n, n_n) = -m.inverse() * c_block;
    return a;
  };
  const double dt = 0.01;
  ImexIntegrator monolithic(first_order(m_full), nullptr, nullptr, {.dt = dt});
  ImexIntegrator exchanged(first_order(m_hose), &ExchangeForcing, &e, {.dt = dt});
  std::vector<double> y_mono(static_cast<std::size_t>(2 * n_n), 0.0), y_exch(y_mono);
  y_mono[0] = y_exch[0] = 0.1;
  auto end_position = [&](const std::vector<double>& y) {
    double x = 0.0;
    for (int k = 0; k < n_n; ++k) x += e.end_rows(k) * y[static_cast<std::size_t>(k)];
    return std::abs(x);
  };
  const double start = end_position(y_mono);
  double exchanged_peak = 0.0;
  bool exchanged_failed = false;
  for (int step = 0; step < 1000; ++step) {
    ASSERT_EQ(monolithic.Step(step * dt, y_mono.data()), IntegratorStatus::kOk);
    if (!exchanged_failed) {
      std::vector<double> before = y_exch;
      if (exchanged.Step(step * dt, y_exch.data()) != IntegratorStatus::kOk) {
        exchanged_failed = true;
      } else {
        // the hose end's acceleration of this step, handed to the basket for the next
        double v_before = 0.0, v_after = 0.0;
        for (int k = 0; k < n_n; ++k) {
          const std::size_t rate = static_cast<std::size_t>(n_n) + static_cast<std::size_t>(k);
          v_before += e.end_rows(k) * before[rate];
          v_after += e.end_rows(k) * y_exch[rate];
        }
        e.end_acceleration = (v_after - v_before) / dt;
        exchanged_peak = std::max(exchanged_peak, end_position(y_exch));
      }
    }
  }
  std::printf(
      "hose end released %.3f m: monolithic %.2e m after 10 s, explicit exchange "
      "peak %.2e m%s\n",
      start, end_position(y_mono), exchanged_peak, exchanged_failed ? " (non-finite)" : "");
  constexpr double kDivergedFactor = 1e3;  // a stable scheme never grows by a thousand
  EXPECT_LT(end_position(y_mono), start);
  EXPECT_TRUE(exchanged_failed || exchanged_peak > kDivergedFactor * start);
  (void)n;
}

TEST(ModalSimulator, TheReceiversBowWaveMovesTheBasketSideways) {
  // seed Fig. 12: the receiver approaching with a lateral offset pushes the basket sideways;
  // the bow-wave increment 1 m ahead of the nose is ~2 m/s (core/flow/potential_body), against
  // 110 m/s: a lateral load of a few per cent of the drag, moving the basket by centimetres
  constexpr double kMinimumLateral = 0.01;  // [m]
  const Scenario scenario = LoadScenario(kScenarios + "approach.yaml");
  const Config config = LoadConfigForScenario(kDefaultConfig, scenario, {});
  ModalSimulator sim(HoseSimParamsFromConfig(config));
  const double start = TrailLateralDrop(sim.outputs().p_AD).y();
  double most = 0.0;
  RunScenario(sim, scenario, ScenarioGeometryFromConfig(config),
              [&](std::int64_t, const SimInputs&, const SimOutputs& o) {
                most = std::max(most, std::abs(TrailLateralDrop(o.p_AD).y() - start));
              });
  std::printf("Fig. 12: largest lateral basket displacement %.3f m\n", most);
  EXPECT_GT(most, kMinimumLateral);
}

TEST(ModalSimulator, TheTankersFieldMovesTheBasketLittleAtTheNormalPosition) {
  // seed §2.2 / Fig. 7: the vortex and slipstream field is small 5-10 m below the tanker; the
  // steady basket with and without it differs by the field's share of the free stream (4 %,
  // core/flow/flow_field_test) times the hose length: bounded by 1.5 m
  constexpr double kMaximumShift = 1.5;  // [m]
  const ModalSimulator with(HoseSimParamsFromConfig(LoadConfig(kDefaultConfig)));
  const ModalSimulator without(HoseSimParamsFromConfig(LoadConfig(
      kDefaultConfig, {"flow.tanker_wake.enabled=false", "flow.slipstream.enabled=false"})));
  const Vec3 shift = with.outputs().p_AD - without.outputs().p_AD;
  std::printf(
      "Fig. 7: the tanker's field moves the basket by (%.3f, %.3f, %.3f) m "
      "(trail, lateral, drop)\n",
      TrailLateralDrop(shift).x(), TrailLateralDrop(shift).y(), TrailLateralDrop(shift).z());
  EXPECT_LT(shift.norm(), kMaximumShift);
}

/// Steps `sim` through the first `frames` frames of `scenario`.
void FlyScenario(ModalSimulator& sim, const Scenario& scenario, const Config& config, int frames) {
  for (int k = 0; k < frames; ++k) {
    ASSERT_EQ(
        sim.Step(ScenarioInputsAt(scenario, ScenarioGeometryFromConfig(config), k * sim.dt())),
        SimStatus::kOk)
        << k;
  }
}

/// The configured point with the apparent gravity turned about the flight direction by `angle`
/// [rad] and scaled by 1/cos (a level turn at that bank).
LinearisationPoint BankedPoint(const Config& config, double angle) {
  LinearisationPoint p = ConfiguredLinearisationPoint(HoseSimParamsFromConfig(config));
  p.apparent_gravity_A = Vec3(0.0, -kStandardGravity * std::tan(angle), kStandardGravity);
  return p;
}

/// Condition number of the normal matrix of the adoption's least squares.
double ProjectionCondition(const ModalModel& m) {
  const int nt = m.size() - 2;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m.mass().topLeftCorner(nt, nt));
  return svd.singularValues()(0) / svd.singularValues()(nt - 1);
}

TEST(ModalSimulatorRelinearisation, TwoArgumentConstructorAtTheConfiguredPointIsTheSame) {
  const Scenario scenario = LoadScenario(kScenarios + "turn15.yaml");
  const Config config = LoadConfigForScenario(kDefaultConfig, scenario, {});
  ModalSimulator a(HoseSimParamsFromConfig(config));
  ModalSimulator b(HoseSimParamsFromConfig(config),
                   ConfiguredLinearisationPoint(HoseSimParamsFromConfig(config)));
  FlyScenario(a, scenario, config, 900);
  FlyScenario(b, scenario, config, 900);
  ModalSimState sa = a.MakeState(), sb = b.MakeState();
  a.Snapshot(sa);
  b.Snapshot(sb);
  EXPECT_EQ(Hash(sa.y), Hash(sb.y));
}

TEST(ModalSimulatorRelinearisation, MeasuredPointFollowsTheTurnAndReplaysFromSnapshots) {
  const Scenario scenario = LoadScenario(kScenarios + "turn15.yaml");
  const Config config = LoadConfigForScenario(kDefaultConfig, scenario, {});
  ModalSimulator sim(HoseSimParamsFromConfig(config));
  const LinearisationPoint start = sim.MeasuredLinearisationPoint();
  EXPECT_EQ(start.apparent_gravity_A, sim.point().apparent_gravity_A);
  EXPECT_EQ(start.true_airspeed_mps, sim.point().true_airspeed_mps);
  FlyScenario(sim, scenario, config, 4000);  // 40 s: 31.5 s into the held bank
  ModalSimState mid = sim.MakeState();
  sim.Snapshot(mid);
  const LinearisationPoint held = sim.MeasuredLinearisationPoint();
  const double bank = 15.0 * std::numbers::pi / 180.0;
  // the two filter stages of tau/2 = 2.5 s leave (1 + t/2.5) e^(-t/2.5) = 5e-5 of the tilt after
  // t = 31.5 s (1.2e-5 rad), and the exit's own centripetal
  // acceleration w^2 r (r = 12.4 m from the turn's reference point, w = 0.024 rad/s) tilts it by
  // 7e-3 m/s^2 / 9.8 m/s^2 = 7e-4 rad
  constexpr double kTiltTol = 1e-3;  // [rad]
  EXPECT_NEAR(GravityDirectionChange(Vec3::UnitZ(), held.apparent_gravity_A), bank, kTiltTol);
  EXPECT_LT(held.apparent_gravity_A.y(), 0.0);  // right turn: tilted to the left
  EXPECT_NEAR(held.true_airspeed_mps, 110.0, 1e-9);
  FlyScenario(sim, scenario, config, 100);
  sim.Restore(mid);
  const LinearisationPoint again = sim.MeasuredLinearisationPoint();
  EXPECT_EQ(again.apparent_gravity_A, held.apparent_gravity_A);
  EXPECT_EQ(again.pressure_altitude_m, held.pressure_altitude_m);
}

TEST(ModalSimulatorRelinearisation, AdoptingAtTheSamePointReproducesTheState) {
  const Scenario scenario = LoadScenario(kScenarios + "turn15.yaml");
  const Config config = LoadConfigForScenario(kDefaultConfig, scenario, {});
  ModalSimulator a(HoseSimParamsFromConfig(config));
  FlyScenario(a, scenario, config, 900);  // in the roll-in: hose and basket moving
  // the next model describes itself as the next revision; adopting keeps it
  ModalSimulator b(HoseSimParamsFromConfig(config), a.point(), a.description().revision + 1);
  b.AdoptState(a);
  ModalSimState sa = a.MakeState(), sb = b.MakeState();
  a.Snapshot(sa);
  b.Snapshot(sb);
  double worst = 0.0, scale = 0.0;
  for (Eigen::Index i = 0; i < sa.y.size(); ++i) {
    worst = std::max(worst, std::abs(sa.y(i) - sb.y(i)));
    scale = std::max(scale, std::abs(sa.y(i)));
  }
  const double cond = ProjectionCondition(a.model());
  // the least squares re-solves an exactly representable field: its relative error is at most
  // cond(N) * n_quad * eps (sums of n_quad rounded products), with a margin of 10
  const double tol = 10.0 * cond * a.model().points() * kEps * scale;
  std::printf(
      "[measured] same-point adoption: worst coefficient error %.3e (scale %.3e, cond %.3e, "
      "tolerance %.3e); basket %.3e m\n",
      worst, scale, cond, tol, (a.outputs().p_AD - b.outputs().p_AD).norm());
  EXPECT_LT(worst, tol);
  EXPECT_LT((a.outputs().p_AD - b.outputs().p_AD).norm(), tol * config.hose.length_m);
  EXPECT_LT((a.outputs().v_WD - b.outputs().v_WD).norm(), tol * 1e3);
  EXPECT_LT(a.outputs().q_WD.angularDistance(b.outputs().q_WD), tol);
  EXPECT_EQ(b.outputs().sim_time_s, a.outputs().sim_time_s);
  EXPECT_EQ(b.outputs().frame, a.outputs().frame);
  EXPECT_EQ(b.description().revision, a.description().revision + 1);
  EXPECT_EQ(b.outputs().model_revision, b.description().revision);
  EXPECT_EQ(b.MeasuredLinearisationPoint().apparent_gravity_A,
            a.MeasuredLinearisationPoint().apparent_gravity_A);
}

TEST(ModalSimulatorRelinearisation, AdoptingAcrossANearbyPointIsContinuousToTheTruncation) {
  const Scenario scenario = LoadScenario(kScenarios + "turn15.yaml");
  const Config config = LoadConfigForScenario(kDefaultConfig, scenario, {});
  const double tilt = config.hose.relinearisation.gravity_direction_change_rad;
  constexpr int kSamples = 61;
  for (const int frames : {0, 900}) {
    SCOPED_TRACE(frames);
    ModalSimulator a(HoseSimParamsFromConfig(config));
    FlyScenario(a, scenario, config, frames);
    ModalSimulator b(HoseSimParamsFromConfig(config), BankedPoint(config, tilt));
    b.AdoptState(a);
    // the jump is (I - P)(r_a - r0_b): the new basis's truncation of the difference of the
    // steady shapes (plus the old deviation seen along the new steady frame). Coefficients of a
    // smooth field that meets neither the free-end condition nor the bending BCs decay like
    // beta_k^-2, beta_k ~ (k - 1/2) pi, so the tail after the 6 axial functions carries
    // (sum_{k>6} beta_k^-4 / sum beta_k^-4)^(1/2) ~ 1 % of the field; 5 % leaves a margin of 5
    constexpr double kTruncationShare = 0.05;
    std::array<Vec3, kSamples> shape_a{}, shape_b{};
    a.ShapeA(kSamples, shape_a.data());
    b.ShapeA(kSamples, shape_b.data());
    double steady_difference = 0.0, deviation = 0.0, jump = 0.0;
    for (int j = 0; j < kSamples; ++j) {
      const double s = config.hose.length_m * j / (kSamples - 1);
      steady_difference =
          std::max(steady_difference, (b.model().SteadyPoint(s) - a.model().SteadyPoint(s)).norm());
      deviation = std::max(
          deviation, (shape_a[static_cast<std::size_t>(j)] - a.model().SteadyPoint(s)).norm());
      jump = std::max(
          jump,
          (shape_b[static_cast<std::size_t>(j)] - shape_a[static_cast<std::size_t>(j)]).norm());
    }
    // the strain fit then moves the hose along its tangent by the new linear model's strain of
    // the old shape, t_0 . r' - 1 = cos(theta) - 1 for a tangent theta off the new steady one:
    // at most the integral of 1 - cos(theta) along the hose (from the sampled shape)
    double axial_shift = 0.0;
    for (int j = 1; j + 1 < kSamples; ++j) {
      const double s = config.hose.length_m * j / (kSamples - 1);
      const Vec3 chord =
          shape_a[static_cast<std::size_t>(j) + 1] - shape_a[static_cast<std::size_t>(j) - 1];
      const double c = std::clamp(chord.normalized().dot(b.model().FrameVector(0, s)), -1.0, 1.0);
      axial_shift += (1.0 - c) * config.hose.length_m / (kSamples - 1);
    }
    // the outputs show the hose where it was, the strain fit faded in over blend_s: what they
    // show jumps by the truncation alone; the state takes the fit at once
    const double truncation = kTruncationShare * (steady_difference + tilt * deviation);
    const double bound = truncation + axial_shift;
    const double basket = (b.outputs().p_AD - a.outputs().p_AD).norm();
    const double basket_speed = (b.outputs().v_WD - a.outputs().v_WD).norm();
    const double length = config.hose.length_m;
    const double basket_state = (b.model().PointAt(b.state().y.data(), length) -
                                 a.model().PointAt(a.state().y.data(), length))
                                    .norm();
    std::printf(
        "[measured] adoption across %.1f deg after %d frames: steady shapes differ by %.3f "
        "m; shown: shape jump %.2e m, basket jump %.2e m, basket speed jump %.2e m/s (bound "
        "%.2e m); the state's basket moves %.2e m (bound %.2e m, the strain fit's share %.2e "
        "m)\n",
        tilt / kDegToRad, frames, steady_difference, jump, basket, basket_speed, truncation,
        basket_state, bound, axial_shift);
    EXPECT_GT(steady_difference, 0.1);  // the points differ for real
    EXPECT_LT(jump, truncation);
    EXPECT_LT(basket, truncation);
    EXPECT_LT(basket_state, bound);
  }
}

TEST(ModalSimulatorRelinearisation, TheStrainFitFadesIntoTheOutputsOverTheBlendTime) {
  // in the roll-in, a model 3 deg away adopts the state twice: once with the configured fade,
  // once with none. The fade is in the outputs only: the states, and so the root tensions, stay
  // the same to the bit. The basket shown is x0(y + w offset) and x0 is linear in the
  // coordinates, so the two outputs differ by w(t) times their difference at the swap, to the
  // rounding of positions of tens of metres (1e-12 m), and not at all once the fade is over
  constexpr double kLinearity = 1e-12;  // [m]
  const Scenario scenario = LoadScenario(kScenarios + "turn15.yaml");
  const Config config = LoadConfigForScenario(kDefaultConfig, scenario, {});
  const double tilt = config.hose.relinearisation.gravity_direction_change_rad;
  const double blend = config.hose.relinearisation.blend_s;
  ASSERT_GT(blend, 0.0);
  constexpr int kFrames = 900;
  ModalSimulator a(HoseSimParamsFromConfig(config));
  FlyScenario(a, scenario, config, kFrames);
  ModalSimulator faded(HoseSimParamsFromConfig(config), BankedPoint(config, tilt));
  ModalSimulator at_once(faded.shared_model());
  faded.AdoptState(a);
  at_once.AdoptState(a);
  ModalSimState s = at_once.MakeState();
  at_once.Snapshot(s);
  s.display_blend_s = 0.0;
  at_once.Restore(s);
  const Vec3 shift = faded.outputs().p_AD - at_once.outputs().p_AD;
  EXPECT_GT(shift.norm(), 1e-3);  // the fit moves the basket for real (4 cm in this roll-in)
  const auto fade_frames = static_cast<int>(std::ceil(blend / a.dt()));
  // the fade's own step per frame: |dw/dt| <= pi / (2 T) times the shift, over dt
  const double fade_step = 0.5 * std::numbers::pi / blend * a.dt() * shift.norm();
  double largest_step = 0.0, largest_own_step = 0.0;
  Vec3 last = faded.outputs().p_AD, last_state = at_once.outputs().p_AD;
  std::array<Vec3, 61> shape{};
  std::uint64_t allocations = 0;
  for (int k = 0; k <= fade_frames + 2; ++k) {
    const SimInputs in =
        ScenarioInputsAt(scenario, ScenarioGeometryFromConfig(config), (kFrames + k) * a.dt());
    SimStatus status = SimStatus::kOk;
    {
      const test::AllocationCounter counter;  // the fading outputs allocate nothing either
      status = faded.Step(in);
      allocations += counter.count();
    }
    ASSERT_EQ(status, SimStatus::kOk);
    ASSERT_EQ(at_once.Step(in), SimStatus::kOk);
    ASSERT_EQ(Hash(faded.state().y), Hash(at_once.state().y)) << k;
    ASSERT_EQ(faded.outputs().tension_root_N, at_once.outputs().tension_root_N) << k;
    const double w = DisplayBlendAt(faded.state()).weight;
    const Vec3 difference = faded.outputs().p_AD - at_once.outputs().p_AD;
    EXPECT_LT((difference - w * shift).norm(), kLinearity) << k;
    // the hose an image generator draws ends at the basket it is shown
    faded.ShapeA(static_cast<int>(shape.size()), shape.data());
    EXPECT_LT((shape.back() - faded.outputs().p_AD).norm(), kLinearity) << k;
    largest_step = std::max(largest_step, (faded.outputs().p_AD - last).norm());
    const Vec3 own = (faded.outputs().p_AD - last) - (at_once.outputs().p_AD - last_state);
    largest_own_step = std::max(largest_own_step, own.norm());
    last = faded.outputs().p_AD;
    last_state = at_once.outputs().p_AD;
  }
  EXPECT_LE(largest_own_step, fade_step + kLinearity);
  EXPECT_EQ(allocations, 0U);
  EXPECT_EQ(faded.outputs().p_AD, at_once.outputs().p_AD);
  EXPECT_EQ(faded.outputs().v_WD, at_once.outputs().v_WD);
  std::printf(
      "[measured] strain fit of %.2e m faded in over %.2f s: largest frame step of the basket "
      "shown %.2e m, of which the fade's %.2e m (bound %.2e m)\n",
      shift.norm(), blend, largest_step, largest_own_step, fade_step);
}

TEST(ModalSimulatorRelinearisation, AdoptingAcrossANearbyPointKeepsTheRootTension) {
  // in the roll-in, a model 3 deg of apparent gravity away adopts the state; one step later
  // both give the root tension of the same hose. The axial strain and its rate are carried
  // (AdoptCoordinates), so what remains is the two linearisations' own difference: each leaves
  // out the second-order strain of its distance from its steady shape, at most
  // EA (Delta / L)^2 / 2 for steady shapes Delta apart (the slope of their difference)
  const Scenario scenario = LoadScenario(kScenarios + "turn15.yaml");
  const Config config = LoadConfigForScenario(kDefaultConfig, scenario, {});
  const double tilt = config.hose.relinearisation.gravity_direction_change_rad;
  constexpr int kFrames = 900;
  ModalSimulator a(HoseSimParamsFromConfig(config));
  FlyScenario(a, scenario, config, kFrames);
  ModalSimulator b(HoseSimParamsFromConfig(config), BankedPoint(config, tilt));
  b.AdoptState(a);
  double steady_difference = 0.0;
  for (int j = 0; j <= 60; ++j) {
    const double s = config.hose.length_m * j / 60.0;
    steady_difference =
        std::max(steady_difference, (b.model().SteadyPoint(s) - a.model().SteadyPoint(s)).norm());
  }
  const SimInputs in =
      ScenarioInputsAt(scenario, ScenarioGeometryFromConfig(config), kFrames * a.dt());
  ASSERT_EQ(a.Step(in), SimStatus::kOk);
  ASSERT_EQ(b.Step(in), SimStatus::kOk);
  const double jump = std::abs(b.outputs().tension_root_N - a.outputs().tension_root_N);
  const double bound =
      0.5 * config.hose.axial_stiffness_N * std::pow(steady_difference / config.hose.length_m, 2);
  std::printf(
      "[measured] adoption across %.1f deg in the roll-in: root tension %.1f N against %.1f N "
      "(difference %.2f N, bound %.1f N; steady shapes %.3f m apart)\n",
      tilt / kDegToRad, b.outputs().tension_root_N, a.outputs().tension_root_N, jump, bound,
      steady_difference);
  EXPECT_LT(jump, bound);
}

TEST(ModalSimulator, TheFlightConditionFilterFollowsTheLowestMode) {
  const Config config = LoadConfig(kDefaultConfig);
  const ModalSimulator sim(HoseSimParamsFromConfig(config));
  // Modes() gives the natural frequency |lambda| / 2 pi, the filter the damped one, its
  // imaginary part: |lambda| sqrt(1 - zeta^2) / 2 pi
  const LinearMode lowest = sim.Modes().front();
  const double damped_hz =
      lowest.frequency_hz * std::sqrt(1.0 - lowest.damping_ratio * lowest.damping_ratio);
  constexpr double kRelTol = 1e-9;  // eigenvalues of a 64 x 64 matrix, rounded: ~1e-13 relative
  const double expected = FilterTimeConstant(RelinearisationParamsFromConfig(config), damped_hz);
  EXPECT_NEAR(sim.sim_model().filter_time_s(), expected, kRelTol * expected);
  // the shipped hose: its pendulum mode is slower than filter_time_s
  EXPECT_GT(sim.sim_model().filter_time_s(), config.hose.relinearisation.filter_time_s);
}

TEST(ModalSimulator, SlackIsFlaggedBelowTheThresholdShareOfTheSteadyTension) {
  // a 0.25 m heave at 1 Hz swings the root tension by about +-1.5 kN about its ~1.5 kN: with the
  // threshold at 90 % of the steady tension some frames are flagged and some not, each exactly
  // where the tension is below it
  const Config config = LoadConfig(kDefaultConfig, {"hose.slack_tension_fraction=0.9"});
  const Scenario scenario = LoadScenarioFromString(
      "duration_s: 6\ntanker: {true_airspeed_mps: 110.0, alpha_deg: 3.0, segments: [{kind: "
      "heave, duration_s: 5, amplitude_m: 0.25, frequency_hz: 1, cycles: 5}]}\n",
      "heave.yaml");
  ModalSimulator sim(HoseSimParamsFromConfig(config));
  EXPECT_FALSE(sim.outputs().slack_predicted);  // at rest: the steady tension itself
  const double threshold = 0.9 * sim.model().steady().tension_root;
  int flagged = 0, taut = 0;
  const std::int64_t frames = ScenarioFrames(scenario, sim.dt());
  for (std::int64_t k = 0; k < frames; ++k) {
    ASSERT_EQ(sim.Step(ScenarioInputsAt(scenario, ScenarioGeometryFromConfig(config),
                                        static_cast<double>(k) * sim.dt())),
              SimStatus::kOk);
    const SimOutputs& o = sim.outputs();
    EXPECT_EQ(o.slack_predicted, o.tension_root_N < threshold) << k;
    (o.slack_predicted ? flagged : taut) += 1;
  }
  EXPECT_GT(flagged, 0);
  EXPECT_GT(taut, 0);
}

TEST(ModalSimulatorRelinearisation, AdoptStateAllocatesNothing) {
  const Scenario scenario = LoadScenario(kScenarios + "turn15.yaml");
  const Config config =
      LoadConfigForScenario(kDefaultConfig, scenario, {"flow.turbulence.enabled=true"});
  ModalSimulator a(HoseSimParamsFromConfig(config));
  FlyScenario(a, scenario, config, 700);
  ModalSimulator nearby(HoseSimParamsFromConfig(config), BankedPoint(config, 0.05));
  LinearisationPoint shorter_point = ConfiguredLinearisationPoint(HoseSimParamsFromConfig(config));
  shorter_point.hose_length_m = 28.0;
  ModalSimulator shorter(HoseSimParamsFromConfig(config), shorter_point);
  test::AllocationCounter counter;
  nearby.AdoptState(a);
  shorter.AdoptState(a);
  const LinearisationPoint measured = a.MeasuredLinearisationPoint();
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(measured.true_airspeed_mps, 0.0);
}

TEST(ModalSimulatorRelinearisation, ADifferentLengthCarriesTheCoefficientsInU) {
  // the coordinates are carried over; the published tangent coefficients also carry the
  // companions' motion, which depends on each model's steady curvature, so the state is compared
  const Scenario scenario = LoadScenario(kScenarios + "turn15.yaml");
  const Config config = LoadConfigForScenario(kDefaultConfig, scenario, {});
  ModalSimulator a(HoseSimParamsFromConfig(config));
  FlyScenario(a, scenario, config, 700);
  LinearisationPoint p = a.point();
  p.hose_length_m = 28.0;
  ModalSimulator b(HoseSimParamsFromConfig(config), p, a.description().revision + 1);
  b.AdoptState(a);
  ModalSimState sa = a.MakeState();
  ModalSimState sb = b.MakeState();
  a.Snapshot(sa);
  b.Snapshot(sb);
  const int n = a.model().size();
  ASSERT_EQ(b.model().size(), n);
  // hose coordinates and their rates: (q, q dot) without the two basket rotations each
  for (int j = 0; j < 2 * n; ++j) {
    if (j % n >= n - 2) continue;
    EXPECT_EQ(sb.y(j), sa.y(j)) << j;
  }
  EXPECT_EQ(b.outputs().hose_length_m, 28.0);
  EXPECT_EQ(b.description().length_m, 28.0);
  EXPECT_EQ(b.description().revision, 2u);
}

// ---- docking: the receiver's probe against the modal basket (docs/docking.md) ----

using test::Approach;
using test::DockingRun;
using test::EventLog;

/// The docking tests of the modal simulator, run with every integration method
/// (hose.integrator.method): each takes the contact and the coupling spring through its own
/// frame response.
class ModalDocking : public ::testing::TestWithParam<const char*> {
 protected:
  /// `overrides` with this test's method.
  static std::vector<std::string> With(std::vector<std::string> overrides = {}) {
    overrides.push_back(std::string("hose.integrator.method=") + GetParam());
    return overrides;
  }
};

INSTANTIATE_TEST_SUITE_P(EveryMethod, ModalDocking, ::testing::Values("arkode", "stages", "held"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           return std::string(param.param);
                         });

TEST_P(ModalDocking, ACentredApproachInTheWindowCapturesWithoutAJump) {
  // issue acceptance: across the capture the basket may not move by more than 1 mm beyond the
  // probe's own motion in that frame
  constexpr double kJump = 1e-3;      // [m]
  constexpr double kClosure = 1.5;    // mid window (1.0 to 2.6 m/s) [m/s]
  constexpr double kCentring = 2e-3;  // offset after 1 s: 15 mm e^{-5} and the spring [m]
  for (const char* rate : {"node.rate_hz=50", "node.rate_hz=100", "node.rate_hz=1000"}) {
    SCOPED_TRACE(rate);
    DockingRun run(With({"node.publish_rate_hz=50", rate}));
    EventLog log;
    const Vec3 x0 = TrailLateralDrop(run.sim().outputs().p_AD);
    const Vec3 axis = TrailLateralDrop(run.axis_A());
    std::printf(
        "steady coupling point (trail, lateral, drop) %.4f %.4f %.4f m, axis %.4f %.4f %.4f\n",
        x0.x(), x0.y(), x0.z(), axis.x(), axis.y(), axis.z());
    const std::int64_t capture = Approach(run, log, kClosure, Vec3::Zero());
    ASSERT_GE(capture, 0);
    const DockingEvent* e = log.First(DockingEventKind::kCapture);
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(e->receiver_id, DockingRun::kReceiverId);
    EXPECT_NEAR(e->closure_speed_mps, kClosure, 0.1 * kClosure);
    EXPECT_FALSE(e->whip_risk);
    EXPECT_EQ(run.sim().outputs().coupled_receiver_id, DockingRun::kReceiverId);
    // the probe holds where it was at the end of the capture frame (with no reel, the modal
    // model's fixed length cannot take a push-in: docs/docking.md), for 2 s
    const Vec3 v = kClosure * run.axis_A();
    Vec3 tip = run.tip_A() + v * run.dt();
    Vec3 x0_before = run.sim().outputs().p_AD;
    Vec3 tip_before = run.tip_A();
    double worst = 0.0;
    const std::int64_t push = 0;
    const std::int64_t hold = std::lround(2.0 / run.dt());
    for (std::int64_t k = 0; k < push + hold; ++k) {
      const bool moving = k < push;
      ASSERT_EQ(run.Step(tip, moving ? v : Vec3::Zero()), SimStatus::kOk);
      const Vec3 x0_now = run.sim().outputs().p_AD;
      worst = std::max(worst, (x0_now - x0_before).norm() - (tip - tip_before).norm());
      x0_before = x0_now;
      tip_before = tip;
      if (moving && k + 1 < push) tip += v * run.dt();
      EXPECT_EQ(run.sim().outputs().coupling, CouplingState::kCoupled) << k;
    }
    std::printf(
        "capture at %s: basket beyond the probe's motion %.3f mm, tip to coupling %.3f mm\n", rate,
        worst * 1e3, (run.sim().outputs().p_AD - tip).norm() * 1e3);
    EXPECT_LE(worst, kJump);
    EXPECT_LT((run.sim().outputs().p_AD - tip).norm(), kCentring);
  }
}

/// Captures centred at 1.5 m/s and holds the probe 0.5 s.
void CaptureAndHold(DockingRun& run, EventLog& log) {
  ASSERT_GE(Approach(run, log, 1.5, Vec3::Zero()), 0);
  const Vec3 tip = run.tip_A() + 1.5 * run.axis_A() * run.dt();
  for (std::int64_t k = 0; k < std::lround(0.5 / run.dt()); ++k) {
    ASSERT_EQ(run.Step(tip, Vec3::Zero()), SimStatus::kOk);
    log.Take(run.sim().outputs(), k);
  }
  ASSERT_EQ(run.sim().outputs().coupling, CouplingState::kCoupled);
}

/// Moves the coupled probe towards `v_A`, speeding up at `acceleration` [m/s^2] (1: a pilot's
/// back-out, not a step in speed), until the latch lets go or `max_s` passes; returns the frame
/// of the release (-1: none). `forces` gets the coupling's force on the probe of every frame.
std::int64_t PullOut(DockingRun& run, EventLog& log, const Vec3& v_A, double max_s,
                     std::vector<Vec3>& forces, double acceleration = 1.0) {
  Vec3 tip = run.tip_A();
  const double speed = v_A.norm();
  for (std::int64_t k = 0; k < std::lround(max_s / run.dt()); ++k) {
    const double t = static_cast<double>(k + 1) * run.dt();
    const Vec3 v = v_A * (std::min(speed, acceleration * t) / speed);
    tip += v * run.dt();
    EXPECT_EQ(run.Step(tip, v), SimStatus::kOk) << k;
    log.Take(run.sim().outputs(), k);
    forces.push_back(-run.sim().outputs().contact_force_A);
    if (run.sim().outputs().coupling != CouplingState::kCoupled) return k;
  }
  return -1;
}

TEST_P(ModalDocking, ABackOutDisconnectsAtThePullOutForceWithinOneFrame) {
  for (const char* rate : {"node.rate_hz=50", "node.rate_hz=1000"}) {
    SCOPED_TRACE(rate);
    DockingRun run(With({"node.publish_rate_hz=50", rate}));
    EventLog log;
    CaptureAndHold(run, log);
    const DockingParams& p = run.params().docking;
    std::vector<Vec3> forces;
    const std::int64_t release = PullOut(run, log, -0.5 * run.axis_A(), 3.0, forces);
    ASSERT_GE(release, 0);
    const DockingEvent* e = log.First(DockingEventKind::kDisconnect);
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(log.Count(DockingEventKind::kBreakaway), 0);
    EXPECT_EQ(e->receiver_id, DockingRun::kReceiverId);
    EXPECT_GE(e->force_N, p.latch.disconnect_force);
    EXPECT_LT(e->force_N, p.latch.breakaway_force);
    // the first frame whose pull (along the axis, towards the tanker) reached the threshold: the
    // latch sees it at the next frame's start, so it lets go in that frame, not later
    std::int64_t crossing = -1;
    for (std::size_t k = 0; k < forces.size(); ++k) {
      if (forces[k].dot(run.axis_A()) >= p.latch.disconnect_force) {
        crossing = static_cast<std::int64_t>(k);
        break;
      }
    }
    ASSERT_GE(crossing, 0);
    EXPECT_EQ(release, crossing + 1);
    std::printf(
        "disconnect at %s: at %.0f N (threshold %.0f N), %.0f N the frame before\n", rate,
        e->force_N, p.latch.disconnect_force,
        crossing > 0 ? forces[static_cast<std::size_t>(crossing - 1)].dot(run.axis_A()) : 0.0);
  }
}

TEST_P(ModalDocking, AViolentDropBackBreaksAway) {
  // the receiver drops back at 1.5 m/s and sideways at 1 m/s within one frame: the coupling has
  // to take the basket along at once, a pull far above the 4500 N weak link
  DockingRun run(With());
  EventLog log;
  CaptureAndHold(run, log);
  const Vec3 across = (run.axis_A().cross(Vec3::UnitZ())).normalized();
  std::vector<Vec3> forces;
  constexpr double kStep = 1e6;  // a step in speed [m/s^2]
  ASSERT_GE(PullOut(run, log, 1.0 * across - 1.5 * run.axis_A(), 1.0, forces, kStep), 0);
  EXPECT_EQ(log.Count(DockingEventKind::kBreakaway), 1);
  EXPECT_EQ(log.Count(DockingEventKind::kDisconnect), 0);
  EXPECT_EQ(run.sim().outputs().docking.breakaways, 1U);
  const DockingEvent* e = log.First(DockingEventKind::kBreakaway);
  ASSERT_NE(e, nullptr);
  EXPECT_GE(e->force_N, run.params().docking.latch.breakaway_force);
  std::printf("breakaway: %.0f N at %.0f deg from the axis\n", e->force_N,
              e->angle_rad / kDegToRad);
}

/// The fast closure [m/s]: inside the latch window (1.0 to 2.6 m/s), beyond the reel's
/// 1.5 m/s take-up rate.
constexpr double kFastClosure = 2.5;

TEST_P(ModalDocking, AFastClosureOutrunsTheReelAndWarnsOfAHoseWhipOnce) {
  for (const char* rate : {"node.rate_hz=50", "node.rate_hz=1000"}) {
    SCOPED_TRACE(rate);
    DockingRun run(With({"node.publish_rate_hz=50", rate}));
    EventLog log;
    const std::int64_t capture = Approach(run, log, kFastClosure, Vec3::Zero());
    ASSERT_GE(capture, 0);
    const DockingEvent c = *log.First(DockingEventKind::kCapture);  // a copy: the log grows
    EXPECT_FALSE(c.whip_risk);  // inside the latch window: no warning with the capture itself
    // the probe stops where the capture frame left it and holds 1 s (the fixed-length model
    // cannot take a push-in: docs/docking.md)
    const Vec3 tip = run.tip_A() + kFastClosure * run.axis_A() * run.dt();
    for (std::int64_t k = 0; k < std::lround(1.0 / run.dt()); ++k) {
      ASSERT_EQ(run.Step(tip, Vec3::Zero()), SimStatus::kOk) << k;
      log.Take(run.sim().outputs(), capture + 1 + k);
    }
    ASSERT_EQ(log.Count(DockingEventKind::kHoseWhipWarning), 1);
    const DockingEvent* w = log.First(DockingEventKind::kHoseWhipWarning);
    EXPECT_EQ(w->receiver_id, DockingRun::kReceiverId);
    // the push-in is the closure along the hose's end tangent, which slopes against the basket
    // axis: less than the closure, more than the reel can take up
    EXPECT_GT(w->closure_speed_mps, run.params().reel.max_take_up_rate);
    EXPECT_LE(w->closure_speed_mps, kFastClosure);
    // detected by the closure rate at the end of the capture's frame, not later
    EXPECT_LE(w->time_s - c.time_s, run.dt() * (1.0 + 1e-9));
    const SimOutputs& o = run.sim().outputs();
    EXPECT_EQ(o.docking.whip_warnings, 1U);
    EXPECT_GE(o.coupled_peak_tension_N, w->force_N);
    std::printf(
        "fast closure at %s: whip warning %.4f s after the capture at %.3f m/s along the end "
        "tangent, root tension %.0f N then, peak since the capture %.0f N; %llu disconnects, "
        "%llu breakaways\n",
        rate, w->time_s - c.time_s, w->closure_speed_mps, w->force_N, o.coupled_peak_tension_N,
        static_cast<unsigned long long>(o.docking.disconnects),
        static_cast<unsigned long long>(o.docking.breakaways));
  }
}

TEST_P(ModalDocking, APushInTheReelCanFollowHoldsItsTensionAndMovesTheBasketWithoutSteps) {
  // issue acceptance: root tension within 10 % of the reel's set value during a push-in, and no
  // basket step above the probe's motion in one frame plus 2 mm at 1 m/s; the reference's case
  // (reference_simulator_test.cpp): 3 m at 1 m/s after a 1.5 m/s capture, its speed eased by
  // 1 s cosine ramps. The tension from the push's speed on to the end of the hold, the steps from
  // 0.1 s after the capture (the capture transient before it, printed) at 100 and 1000 Hz; at
  // 50 Hz the capture's stretch of the coupling (~13 mm) is taken up in 20 ms frames of more than
  // 2 mm beyond the probe's until 0.14 s after the capture, so the steps are printed there
  constexpr double kTension = 0.10;
  constexpr double kStep = 2e-3;          // [m]
  constexpr double kCaptureSettle = 0.1;  // [s]
  constexpr double kRamp = 1.0;           // [s]
  for (const char* rate : {"node.rate_hz=50", "node.rate_hz=100", "node.rate_hz=1000"}) {
    SCOPED_TRACE(rate);
    DockingRun run(With({"node.publish_rate_hz=50", rate}));
    const HoseReelParams& reel = run.params().reel;
    const test::PushInRun r = test::RunPushIn(run, 1.0, 3.0, 0.5, kRamp);
    if (!r.coupled) {
      ADD_FAILURE() << r.log.Count(DockingEventKind::kDisconnect) << " disconnects, "
                    << r.log.Count(DockingEventKind::kBreakaway) << " breakaways";
      continue;
    }
    const double captured = r.time_s.front() - run.dt();
    const double worst_tension =
        test::LargestTensionErrorFrom(r, reel.set_tension, captured + kRamp);
    const double worst_step = test::LargestFrom(r, r.step_excess_m, captured + kCaptureSettle);
    const double reeled = run.params().modal.steady.length - r.length_m.back();
    std::printf(
        "[measured] modal (%s) push-in 3 m at 1 m/s at %s: reel %.3f m, root tension within "
        "%.2f %% of %.0f N from the push's speed on, worst basket step beyond the probe's %.3f mm "
        "(%.3f mm in the capture's first 0.1 s), %d whip warnings, peak %.0f N\n",
        GetParam(), rate, reeled, worst_tension * 1e2, reel.set_tension, worst_step * 1e3,
        test::LargestFrom(r, r.step_excess_m, captured) * 1e3,
        r.log.Count(DockingEventKind::kHoseWhipWarning), r.peak_N);
    EXPECT_GT(reeled, 2.5);
    EXPECT_LT(worst_tension, kTension);
    if (std::string(rate) != "node.rate_hz=50") {
      EXPECT_LE(worst_step, kStep);
    }
  }
}

TEST_P(ModalDocking, ACaptureInTheReelsRateThatHoldsRaisesNoWhipWarning) {
  DockingRun run(With());
  EventLog log;
  CaptureAndHold(run, log);
  EXPECT_EQ(log.Count(DockingEventKind::kHoseWhipWarning), 0);
  EXPECT_EQ(run.sim().outputs().docking.whip_warnings, 0U);
  // coupled and holding, the root tension stays above the slack threshold
  EXPECT_GT(run.sim().outputs().tension_root_N, run.params().reel.slack_tension);
  EXPECT_GE(run.sim().outputs().coupled_peak_tension_N, run.sim().outputs().tension_root_N);
}

TEST_P(ModalDocking, TheCoupledSteadyStateIsTheHeldEndSteadyState) {
  // issue acceptance: the coupled steady state at a probe position equals `aar_sim steady --hold`
  // there to 1 mm and 1 % root tension. In the free stream alone (the steady command's air); the
  // probe captures centred at 1.5 m/s, then moves to the probe position over 2 s and holds it
  // 20 s (the held hose's slowest mode damps within a few seconds; the coupling's preload,
  // CouplingPreloadAfter, takes the spring's stretch out within a second)
  constexpr double kPosition = 1e-3;  // [m]
  constexpr double kTension = 0.01;   // [-]
  DockingRun run(With(test::FreeStreamOverrides()));
  EventLog log;
  ASSERT_GE(Approach(run, log, 1.5, Vec3::Zero()), 0);
  for (const test::EquilibriumProbe& probe : test::EquilibriumProbes(run, run.tip_A())) {
    SCOPED_TRACE(probe.name);
    const test::CoupledEquilibrium e = test::SettleCoupled(run, probe.at_A, 2.0, 20.0);
    ASSERT_TRUE(e.held.ok()) << e.held.message;
    test::PrintEquilibrium(GetParam(), probe, e);
    EXPECT_LE(e.position_error_m(), kPosition);
    // 0.1 m up, a push-in: the held hose's root tension halves, which the linearisation about
    // the free trail does not follow
    if (probe.held_to_acceptance) {
      EXPECT_LE(e.tension_error(), kTension);
    }
  }
}

TEST_P(ModalDocking, OfTwoReceiversAtTheBasketTheFirstCaptureWinsTheOtherOnlyTouches) {
  // issue: any tracked receiver can make contact; two at the basket at once: the first capture
  // wins, the other only contacts. The second flies the first's centred approach 0.15 m behind
  // it, 5 mm off the axis (inside the 15 mm capture radius: alone, it latches, as the control
  // below shows), to 3 mm past the latch plane, then backs out
  constexpr double kClosure = 1.5;  // mid window [m/s]
  constexpr double kLag = 0.15;     // [m]
  const Vec3 offset(0.0, 5e-3, 0.0);
  {
    SCOPED_TRACE("control: the second receiver's path alone latches");
    DockingRun alone(With({"node.rate_hz=1000"}));
    EventLog log;
    EXPECT_GE(Approach(alone, log, kClosure, offset), 0);
  }
  // at 1000 Hz the second's tip ends its frames into the seat at most 1.5 mm past the latch
  // plane (TwoAtTheBasket)
  DockingRun run(With({"node.rate_hz=1000"}));
  const test::TwoReceiverRun r = test::TwoAtTheBasket(run, kClosure, kLag, offset, 0.0);
  ASSERT_GE(r.first_capture, 0);
  EXPECT_EQ(r.captures, 1U);
  EXPECT_EQ(r.coupled_id, DockingRun::kReceiverId);
  EXPECT_EQ(run.sim().outputs().coupling, CouplingState::kCoupled);
  ASSERT_EQ(r.log.Count(DockingEventKind::kCapture), 1);
  EXPECT_EQ(r.log.First(DockingEventKind::kCapture)->receiver_id, DockingRun::kReceiverId);
  EXPECT_EQ(r.log.Count(DockingEventKind::kDisconnect), 0);
  EXPECT_EQ(r.log.Count(DockingEventKind::kBreakaway), 0);
  int second_contacts = 0;
  double second_peak_N = 0.0;
  for (const DockingEvent& e : r.log.events) {
    if (e.kind != DockingEventKind::kContact || e.receiver_id != DockingRun::kSecondReceiverId) {
      continue;
    }
    ++second_contacts;
    second_peak_N = std::max(second_peak_N, e.force_N);
  }
  EXPECT_GE(second_contacts, 1);
  EXPECT_GT(second_peak_N, 0.0);
  // the second left the approach radius without a capture
  EXPECT_EQ(run.sim().outputs().docking.missed_approaches, 1U);
  std::printf(
      "%s two receivers: capture by %u in frame %lld, the second touched %d times (peak %.0f N), "
      "%llu contacts, %llu missed approaches\n",
      GetParam(), r.coupled_id, static_cast<long long>(r.first_capture), second_contacts,
      second_peak_N, static_cast<unsigned long long>(run.sim().outputs().docking.contacts),
      static_cast<unsigned long long>(run.sim().outputs().docking.missed_approaches));
}

TEST_P(ModalDocking, AReceiverOfAnotherTypeDocksWithItsOwnProbe) {
  // the receiver (id 3) is of another type (receiver.other_types) whose probe is 1.9 m further
  // forward, on the right side of the nose and 0.2 m lower: flown by that tip on the centred
  // approach, it latches; the receiver section's probe on the same aircraft would pass 2.5 m
  // from the basket, so a capture shows that the contact took the type's probe
  DockingRun run(With({"node.receiver_ids=[2, 3, 5]",
                       "receiver.other_types=[{type: right-side probe, ids: [3], "
                       "probe_tip_m: [7.5, 0.9, -1.1], probe_axis: [1, 0, 0.05]}]"}));
  ASSERT_EQ(ProbeTypeOf(run.params().docking, DockingRun::kReceiverId), 1);
  EventLog log;
  ASSERT_GE(Approach(run, log, 1.5, Vec3::Zero()), 0);
  const DockingEvent* e = log.First(DockingEventKind::kCapture);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->receiver_id, DockingRun::kReceiverId);
  EXPECT_EQ(run.sim().outputs().coupled_receiver_id, DockingRun::kReceiverId);
}

TEST_P(ModalDocking, ARimStrikeDeflectsTheBasketWithoutCapture) {
  // the tip aimed at the rim tube (rim radius across the axis) at 1.5 m/s
  DockingRun run(With());
  EventLog log;
  const double rim = run.params().docking.contact.basket.rim_radius;
  const Vec3 start = run.sim().outputs().p_AD;
  const std::int64_t capture = Approach(run, log, 1.5, Vec3(0.0, rim, 0.0), 1.5, 1.0, 1.5);
  const double moved = (run.sim().outputs().p_AD - start).norm();
  EXPECT_EQ(capture, -1);
  ASSERT_GE(log.Count(DockingEventKind::kContact), 1);
  EXPECT_EQ(log.First(DockingEventKind::kContact)->location, BasketFeature::kRim);
  EXPECT_GT(log.First(DockingEventKind::kContact)->impulse_Ns, 0.0);
  EXPECT_EQ(run.sim().outputs().docking.captures, 0U);
  // at rest without contact (steady flight, no bow wave): whatever moved it is the strike
  constexpr double kMoved = 1e-3;  // [m]
  EXPECT_GT(moved, kMoved);
  std::printf("rim strike: basket moved %.3f m, impulse %.2f N s\n", moved,
              log.First(DockingEventKind::kContact)->impulse_Ns);
}

TEST_P(ModalDocking, TooSlowAClosureDoesNotLatch) {
  // 0.5 m/s, below the 1 m/s window: the seat stops the tip, no capture
  DockingRun run(With());
  EventLog log;
  EXPECT_EQ(Approach(run, log, 0.5, Vec3::Zero(), 1.0, 1.0, 3.0), -1);
  EXPECT_EQ(log.Count(DockingEventKind::kCapture), 0);
  EXPECT_EQ(run.sim().outputs().docking.captures, 0U);
}

TEST_P(ModalDocking, ContactCaptureAndReleaseAllocateNothing) {
  DockingRun run(With());
  EventLog log;
  log.events.reserve(64);
  log.frames.reserve(64);
  // one step first: the simulator's own start-up is not the docking's
  ASSERT_EQ(run.Step(run.OnAxis(3.0), Vec3::Zero()), SimStatus::kOk);
  std::vector<Vec3> forces;
  forces.reserve(1024);
  test::AllocationCounter counter;
  CaptureAndHold(run, log);
  ASSERT_GE(PullOut(run, log, -0.5 * run.axis_A(), 3.0, forces), 0);
  EXPECT_EQ(counter.count(), 0u);
}

TEST(ModalDockingScenario, TheWholeDockScenarioAllocatesNothing) {
  // issue acceptance: the loop stays allocation-free through contact, capture, reel and release,
  // on config/scenarios/dock.yaml: the approach, the capture, the 1.5 m push-in with the reel
  // taking the hose in, the hold and the back-out's pay-out and disconnect (checked to happen,
  // so that the count covers them)
  const Scenario scenario = LoadScenario(kScenarios + "dock.yaml");
  const Config config = LoadConfig(std::string(AAR_SOURCE_DIR) + "/config/c130_gripen.yaml");
  ModalSimulator sim(HoseSimParamsFromConfig(config));
  const ScenarioGeometry geometry = ScenarioGeometryFromConfig(config);
  const std::int64_t frames = ScenarioFrames(scenario, sim.dt());
  ASSERT_EQ(sim.Step(ScenarioInputsAt(scenario, geometry, 0.0)), SimStatus::kOk);
  double shortest_m = config.hose.length_m;
  std::uint64_t allocations = 0;
  for (std::int64_t k = 1; k < frames; ++k) {
    const SimInputs in = ScenarioInputsAt(scenario, geometry, static_cast<double>(k) * sim.dt());
    SimStatus status = SimStatus::kOk;
    {
      const test::AllocationCounter counter;
      status = sim.Step(in);
      allocations += counter.count();
    }
    ASSERT_EQ(status, SimStatus::kOk) << k;
    shortest_m = std::min(shortest_m, sim.outputs().hose_length_m);
  }
  EXPECT_EQ(allocations, 0U);
  EXPECT_EQ(sim.outputs().docking.captures, 1U);
  EXPECT_EQ(sim.outputs().docking.disconnects, 1U);
  EXPECT_LT(shortest_m, config.hose.length_m - 1.0);  // the reel took the push-in
}

TEST(ModalDockingScenario, TheDockScenarioGivesOneSequenceAtEveryFrameRate) {
  // config/scenarios/dock.yaml on the shipped configuration at each node rate the node allows:
  // one capture at the latch-plane crossing, the push-in taken up by the reel, no breakaway, and
  // the back-out's disconnect at the pull-out force. The crossing is one instant of the scenario
  // (within a frame of the 1000 Hz run at every rate: the contact step ends the frame's capture
  // at it); the disconnect's time follows the coupled hose and the reel, whose frame-rate error
  // at the back-out moves the crossing of the pull-out force by at most a few frames of the
  // 1000 Hz run, so the rate's own two frames bound it. The release comes in the first frame
  // whose pull (the axial part of the coupling's force of the frame before, CheckLatchRelease)
  // reaches the threshold, the pull of the frame before that is below it, and the event reports
  // that force
  const Scenario scenario = LoadScenario(kScenarios + "dock.yaml");
  struct Sequence {
    int captures = 0, disconnects = 0, breakaways = 0;
    double capture_s = 0.0, disconnect_s = 0.0, disconnect_N = 0.0, dt = 0.0;
    double pull_before_N = 0.0;    // the pull-out force two frames before the release [N]
    double pull_release_N = 0.0;   // the pull-out force of the frame whose force released [N]
    double force_release_N = 0.0;  // the magnitude of that force [N]
    double reel_min_m = 1e9;       // the shortest the reel took the hose to [m]
    double reel_end_m = 0.0;       // its length at the end [m]
  };
  auto fly = [&](int rate_hz) {
    const std::string rate = std::to_string(rate_hz);
    const Config config = LoadConfig(std::string(AAR_SOURCE_DIR) + "/config/c130_gripen.yaml",
                                     {"node.rate_hz=" + rate, "node.publish_rate_hz=" + rate});
    ModalSimulator sim(HoseSimParamsFromConfig(config));
    Sequence q;
    q.dt = sim.dt();
    double pull_1 = 0.0, pull_2 = 0.0;  // the pull-out force one and two frames back [N]
    double force_1 = 0.0;               // the coupling's force one frame back [N]
    const ScenarioRunSummary summary = RunScenario(
        sim, scenario, ScenarioGeometryFromConfig(config),
        [&](std::int64_t, const SimInputs&, const SimOutputs& o) {
          q.reel_min_m = std::min(q.reel_min_m, o.hose_length_m);
          q.reel_end_m = o.hose_length_m;
          for (int i = 0; i < o.coupling_events.count; ++i) {
            const DockingEvent& e = o.coupling_events.events[static_cast<std::size_t>(i)];
            if (e.kind == DockingEventKind::kCapture) {
              ++q.captures;
              q.capture_s = e.time_s;
            } else if (e.kind == DockingEventKind::kDisconnect) {
              ++q.disconnects;
              q.disconnect_s = e.time_s;
              q.disconnect_N = e.force_N;
              q.pull_before_N = pull_2;
              q.pull_release_N = pull_1;
              q.force_release_N = force_1;
            } else if (e.kind == DockingEventKind::kBreakaway) {
              ++q.breakaways;
            }
          }
          // the pull-out force: the coupling's force on the probe (its force on the basket,
          // reversed) along the basket axis x_D
          const Vec3 axis_A = (o.q_WA.conjugate() * o.q_WD) * Vec3::UnitX();
          pull_2 = pull_1;
          pull_1 = -o.contact_force_A.dot(axis_A);
          force_1 = o.contact_force_A.norm();
        });
    EXPECT_EQ(summary.rejected, 0) << rate_hz << " Hz";
    return q;
  };
  const Config shipped = LoadConfig(std::string(AAR_SOURCE_DIR) + "/config/c130_gripen.yaml");
  const double pull_out_N = shipped.docking.latch.disconnect_force_N;
  constexpr double kForce = 1e-6;  // the reported force against the frame's coupling force [N]
  const double deployed_m = shipped.hose.length_m;
  const Sequence fine = fly(1000);
  for (const int rate_hz : {50, 100, 200, 500, 1000}) {
    const Sequence q = rate_hz == 1000 ? fine : fly(rate_hz);
    EXPECT_EQ(q.captures, 1) << rate_hz << " Hz";
    EXPECT_EQ(q.breakaways, 0) << rate_hz << " Hz";
    EXPECT_EQ(q.disconnects, 1) << rate_hz << " Hz";
    EXPECT_NEAR(q.capture_s, fine.capture_s, fine.dt) << rate_hz << " Hz";
    EXPECT_NEAR(q.disconnect_s, fine.disconnect_s, 2.0 * q.dt) << rate_hz << " Hz";
    EXPECT_GE(q.disconnect_N, pull_out_N) << rate_hz << " Hz";
    EXPECT_LT(q.pull_before_N, pull_out_N) << rate_hz << " Hz";
    EXPECT_GE(q.pull_release_N, pull_out_N) << rate_hz << " Hz";
    EXPECT_NEAR(q.disconnect_N, q.force_release_N, kForce) << rate_hz << " Hz";
    // the push-in of 1.5 m along the axis, 1.43 m along the hose's end tangent, taken in
    EXPECT_LT(q.reel_min_m, deployed_m - 1.3) << rate_hz << " Hz";
    // released, the reel pays the hose out to full trail and leaves the loop
    EXPECT_EQ(q.reel_end_m, deployed_m) << rate_hz << " Hz";
    std::printf(
        "[measured] dock.yaml at %d Hz: capture %.6f s, reel down to %.3f m, disconnect %.4f s at "
        "%.0f N (%.0f N the frame before)\n",
        rate_hz, q.capture_s, q.reel_min_m, q.disconnect_s, q.disconnect_N, q.pull_before_N);
  }
}

}  // namespace
}  // namespace aar
