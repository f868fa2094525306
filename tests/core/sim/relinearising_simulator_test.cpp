#include "core/sim/relinearising_simulator.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "core/sim/scenario.hpp"
#include "core/sim/scenario_run.hpp"

namespace aar {
namespace {

const std::string kDefaultConfig = std::string(AAR_SOURCE_DIR) + "/config/c130_gripen.yaml";
const std::string kScenarios = std::string(AAR_SOURCE_DIR) + "/config/scenarios/";

/// The state vector of a modal simulator.
std::vector<double> StateOf(const ModalSimulator& sim) {
  ModalSimState s = sim.MakeState();
  sim.Snapshot(s);
  return s.y;
}

TEST(RelinearisingSimulator, MakeHoseSimulatorFollowsTheSwitch) {
  const Config on = LoadConfig(kDefaultConfig);
  const Config off = LoadConfig(kDefaultConfig, {"hose.relinearisation.enabled=false"});
  const auto a = MakeHoseSimulator(on, HoseModelKind::kModal);
  const auto b = MakeHoseSimulator(off, HoseModelKind::kModal);
  EXPECT_NE(dynamic_cast<RelinearisingSimulator*>(a.get()), nullptr);
  EXPECT_NE(dynamic_cast<ModalSimulator*>(b.get()), nullptr);
  EXPECT_STREQ(a->name(), "modal");
}

TEST(RelinearisingSimulator, StraightFlightNeverRelinearisesAndMatchesTheModalSimulator) {
  const Scenario scenario = LoadScenario(kScenarios + "straight.yaml");
  const Config config = LoadConfigForScenario(kDefaultConfig, scenario, {});
  RelinearisingSimulator relin(config);
  ModalSimulator plain(config);
  for (int k = 0; k < 500; ++k) {
    const SimInputs in = ScenarioInputsAt(scenario, config, k * plain.dt());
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
  RelinearisingSimulator sim(config);
  std::uint32_t revision = sim.outputs().model_revision;
  std::uint64_t last_change = 0, shortest = ~0ULL;
  const ScenarioRunSummary run =
      RunScenario(sim, scenario, config, [&](std::int64_t, const SimInputs&, const SimOutputs& o) {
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

TEST(RelinearisingSimulator, TheRuleWrittenOutReproducesItBitForBit) {
  // what aar_node does (rebuild off the loop thread, swap at the step boundary) written out
  // with the public pieces: the same frames must give the same bits
  const Scenario scenario = LoadScenario(kScenarios + "turn15.yaml");
  const Config config = LoadConfigForScenario(kDefaultConfig, scenario, {});
  const RelinearisationParams& rule = config.hose.relinearisation;
  RelinearisingSimulator wrapped(config);
  auto running = std::make_unique<ModalSimulator>(config);
  const auto min_frames =
      static_cast<std::uint64_t>(std::llround(rule.min_interval_s / running->dt()));
  std::uint64_t last_swap = 0;
  int swaps = 0;
  const int frames = 2000;  // 20 s: the roll-in and 12 s of the bank
  for (int k = 0; k < frames; ++k) {
    const SimInputs in = ScenarioInputsAt(scenario, config, k * running->dt());
    ASSERT_EQ(wrapped.Step(in), SimStatus::kOk);
    ASSERT_EQ(running->Step(in), SimStatus::kOk);
    const std::uint64_t frame = running->outputs().frame;
    const LinearisationPoint measured = running->MeasuredLinearisationPoint();
    if (frame - last_swap >= min_frames &&
        NeedsRelinearisation(running->point(), measured, rule)) {
      auto next = std::make_unique<ModalSimulator>(config, measured);
      next->AdoptState(*running);
      running = std::move(next);
      last_swap = frame;
      ++swaps;
    }
  }
  EXPECT_GT(swaps, 0);
  EXPECT_EQ(swaps, wrapped.relinearisations());
  EXPECT_EQ(StateOf(*running), StateOf(wrapped.active()));
}

}  // namespace
}  // namespace aar
