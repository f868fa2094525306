#include "core/sim/relinearising_simulator.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "core/config/model_params.hpp"
#include "core/config/scenario_file.hpp"
#include "core/hose/modal_model.hpp"
#include "core/sim/scenario.hpp"
#include "core/sim/scenario_run.hpp"
#include "tests/support/test_config.hpp"

namespace aar {
namespace {

const std::string kDefaultConfig = test::TestConfigPath();
const std::string kScenarios = std::string(AAR_SOURCE_DIR) + "/config/scenarios/";

/// The state vector of a modal simulator.
std::vector<double> StateOf(const ModalSimulator& sim) {
  const ModalStateVector& y = sim.state().y;
  return {y.data(), y.data() + y.size()};
}

TEST(RelinearisingSimulator, MakeHoseSimulatorFollowsTheSwitch) {
  const Config on = LoadConfig(kDefaultConfig);
  const Config off = LoadConfig(kDefaultConfig, {"hose.relinearisation.enabled=false"});
  const auto a = MakeHoseSimulator(HoseSimParamsFromConfig(on), HoseModelKind::kModal);
  const auto b = MakeHoseSimulator(HoseSimParamsFromConfig(off), HoseModelKind::kModal);
  EXPECT_NE(dynamic_cast<RelinearisingSimulator*>(a.get()), nullptr);
  EXPECT_NE(dynamic_cast<ModalSimulator*>(b.get()), nullptr);
  EXPECT_STREQ(a->name(), "modal");
}

TEST(RelinearisingSimulator, StraightFlightNeverRelinearisesAndMatchesTheModalSimulator) {
  const Scenario scenario = LoadScenario(kScenarios + "straight.yaml");
  const Config config = LoadConfigForScenario(kDefaultConfig, scenario, {});
  RelinearisingSimulator relin(HoseSimParamsFromConfig(config));
  ModalSimulator plain(HoseSimParamsFromConfig(config));
  for (int k = 0; k < 500; ++k) {
    const SimInputs in =
        ScenarioInputsAt(scenario, ScenarioGeometryFromConfig(config), k * plain.dt());
    ASSERT_EQ(relin.Step(in), SimStatus::kOk);
    ASSERT_EQ(plain.Step(in), SimStatus::kOk);
  }
  EXPECT_EQ(relin.relinearisations(), 0);
  EXPECT_EQ(StateOf(relin.active()), StateOf(plain));
  EXPECT_EQ(relin.outputs().model_revision, 1u);
}

TEST(RelinearisingSimulator, TheTurnRelinearisesNoMoreOftenThanTheInterval) {
  const Scenario scenario = LoadScenario(kScenarios + "turn15.yaml");
  const Config config = LoadConfigForScenario(kDefaultConfig, scenario, {});
  RelinearisingSimulator sim(HoseSimParamsFromConfig(config));
  std::uint32_t revision = sim.outputs().model_revision;
  std::uint64_t last_change = 0, shortest = ~0ULL;
  const ScenarioRunSummary run =
      RunScenario(sim, scenario, ScenarioGeometryFromConfig(config),
                  [&](std::int64_t, const SimInputs&, const SimOutputs& o) {
                    if (o.model_revision != revision) {
                      EXPECT_EQ(o.model_revision, revision + 1);
                      if (last_change > 0) shortest = std::min(shortest, o.frame - last_change);
                      last_change = o.frame;
                      revision = o.model_revision;
                    }
                  });
  std::printf("[measured] turn15: %lld re-linearisations, shortest interval %llu frames\n",
              static_cast<long long>(sim.relinearisations()),
              static_cast<unsigned long long>(shortest));
  EXPECT_EQ(run.rejected, 0);
  EXPECT_EQ(sim.failed_rebuilds(), 0);
  // roll-in, roll-out and the speed of the filter: at least one swap each way
  EXPECT_GE(sim.relinearisations(), 2);
  EXPECT_EQ(sim.outputs().model_revision, 1 + sim.relinearisations());
  EXPECT_EQ(sim.active().description().revision, sim.outputs().model_revision);
  EXPECT_GE(shortest, sim.MinIntervalFrames());
  // back in straight flight, the last model is (near) the configured point again
  EXPECT_LT(GravityDirectionChange(sim.active().point().apparent_gravity_A, Vec3::UnitZ()),
            config.hose.relinearisation.gravity_direction_change_rad);
}

/// The basket's mean over the held bank of turn15 [m], in A, and the flight condition measured
/// at its end.
struct HeldBank {
  Vec3 mean = Vec3::Zero();
  LinearisationPoint measured;
  std::int64_t swaps = 0;
};

HeldBank FlyTheHeldBank(HoseSimulator& sim, const Scenario& scenario, const Config& config) {
  // one pendulum period (2 pi / 0.64 rad/s = 9.8 s, the lowest mode of aar_sim modes) late in
  // the held bank (8 s to 47 s): the mean removes most of the decaying swing of the roll-in
  constexpr double kWindowStart = 35.2;  // [s]
  constexpr double kWindowEnd = 45.0;    // [s]
  HeldBank out;
  int count = 0;
  for (int k = 0; k < static_cast<int>(std::lround(kWindowEnd / sim.dt())); ++k) {
    EXPECT_EQ(
        sim.Step(ScenarioInputsAt(scenario, ScenarioGeometryFromConfig(config), k * sim.dt())),
        SimStatus::kOk);
    if (sim.outputs().sim_time_s > kWindowStart) {
      out.mean += sim.outputs().p_AD;
      ++count;
    }
  }
  out.mean /= count;
  const auto* relin = dynamic_cast<const RelinearisingSimulator*>(&sim);
  const ModalSimulator& modal =
      relin != nullptr ? relin->active() : dynamic_cast<const ModalSimulator&>(sim);
  out.measured = modal.MeasuredLinearisationPoint();
  out.swaps = relin != nullptr ? relin->relinearisations() : 0;
  return out;
}

TEST(RelinearisingSimulator, InTheHeldBankTheBasketSitsAtTheTurningEquilibrium) {
  // the yardstick is nonlinear and independent of both dynamic models: the steady state of the
  // measured apparent gravity, turning with A (SolveSteadyStateAt via the two-argument
  // constructor). A model linearised at a point within the thresholds of it errs by the second
  // order of the remaining steady-shape difference, (0.46 m per 3 deg)^2 / 30 m = 0.7 cm; the
  // centrifugal acceleration psi_dot^2 |p| (0.2 % of g) is left out of the steady state, ~2 cm
  // of a 10 m drop and 28 m trail; the mean of a decaying swing over one period adds ~1 cm
  constexpr double kEquilibriumTol = 0.04;  // [m]
  const Scenario scenario = LoadScenario(kScenarios + "turn15.yaml");
  const Config config = LoadConfigForScenario(kDefaultConfig, scenario, {});
  RelinearisingSimulator relin(HoseSimParamsFromConfig(config));
  const HeldBank with = FlyTheHeldBank(relin, scenario, config);
  ModalSimulator fixed(HoseSimParamsFromConfig(config));
  const HeldBank without = FlyTheHeldBank(fixed, scenario, config);
  const ModalSimulator at_bank(HoseSimParamsFromConfig(config), with.measured);
  const Vec3 equilibrium = at_bank.model().steady().p_drogue_A;
  const Vec3 straight = fixed.model().steady().p_drogue_A;
  const double error_with = (with.mean - equilibrium).norm();
  const double error_without = (without.mean - equilibrium).norm();
  std::printf(
      "[measured] held bank: equilibrium (%.3f, %.3f, %.3f) m (straight (%.3f, %.3f, "
      "%.3f)); re-linearised mean off by %.3f m after %lld swaps, fixed linearisation off "
      "by %.3f m\n",
      equilibrium.x(), equilibrium.y(), equilibrium.z(), straight.x(), straight.y(), straight.z(),
      error_with, static_cast<long long>(with.swaps), error_without);
  EXPECT_LT(error_with, kEquilibriumTol);
  EXPECT_LT(error_with, error_without);
  EXPECT_GT((equilibrium - straight).norm(), 1.0);  // the bank moved it
}

TEST(RelinearisingSimulator, AModelLinearisedInTheHeldBankStaysAtItsSteadyState) {
  // the forcing of a model linearised in the turn is the departure from its point: none in the
  // held bank, so it stays at its steady state up to the centrifugal load (0.2 % of g)
  constexpr double kDriftTol = 0.02;  // [m] over 10 s
  const Scenario scenario = LoadScenario(kScenarios + "turn15.yaml");
  const Config config = LoadConfigForScenario(kDefaultConfig, scenario, {});
  ModalSimulator probe(HoseSimParamsFromConfig(config));
  constexpr double kBankStart = 30.0;  // [s], 22 s into the held bank: filters settled
  const int start = static_cast<int>(std::lround(kBankStart / probe.dt()));
  for (int k = 0; k < start; ++k)
    probe.Step(ScenarioInputsAt(scenario, ScenarioGeometryFromConfig(config), k * probe.dt()));
  ModalSimulator sim(HoseSimParamsFromConfig(config), probe.MeasuredLinearisationPoint());
  const Vec3 steady = sim.outputs().p_AD;
  double drift = 0.0;
  for (int k = start; k < start + 1000; ++k) {
    ASSERT_EQ(
        sim.Step(ScenarioInputsAt(scenario, ScenarioGeometryFromConfig(config), k * sim.dt())),
        SimStatus::kOk);
    drift = std::max(drift, (sim.outputs().p_AD - steady).norm());
  }
  std::printf("[measured] linearised in the held bank: drift over 10 s %.3e m\n", drift);
  EXPECT_LT(drift, kDriftTol);
}

}  // namespace
}  // namespace aar
