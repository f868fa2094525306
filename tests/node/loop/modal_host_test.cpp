#include "node/loop/modal_host.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/config/model_params.hpp"
#include "core/config/scenario_file.hpp"
#include "core/sim/relinearising_simulator.hpp"
#include "core/sim/scenario.hpp"
#include "core/sim/scenario_run.hpp"
#include "tests/support/alloc_counter.hpp"

namespace aar::node {
namespace {

std::string Source(const std::string& relative) {
  return std::string(AAR_SOURCE_DIR) + "/" + relative;
}

Config DefaultConfig(const std::vector<std::string>& sets = {}) {
  return LoadConfig(Source("config/c130_gripen.yaml"), sets);
}

// Steps `host` as the loop does (Step, then AfterStep) through the scenario from t0 for `frames`.
void Fly(ModalHost& host, const Scenario& scenario, const Config& config, double t0,
         std::uint64_t frames, std::vector<SimOutputs>* outputs = nullptr) {
  const double dt = host.active().dt();
  for (std::uint64_t k = 0; k < frames; ++k) {
    const double t = t0 + static_cast<double>(k) * dt;
    ASSERT_EQ(host.active().Step(ScenarioInputsAt(scenario, ScenarioGeometryFromConfig(config), t)),
              SimStatus::kOk)
        << t;
    host.AfterStep(SimStatus::kOk);
    if (outputs != nullptr) outputs->push_back(host.active().outputs());
  }
}

// Free-running, the worker's build takes a few frames: step until it has been swapped in.
void FlyUntilSwapped(ModalHost& host, const Scenario& scenario, const Config& config, double& t,
                     std::uint64_t swaps) {
  // bounded in wall time, not frames: a build takes ~30 ms optimised, but under the sanitizers
  // on a loaded machine the worker's build took longer than 2000 frames of the loop
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  const double dt = host.active().dt();
  while (host.relinearisations() < swaps && std::chrono::steady_clock::now() < deadline) {
    Fly(host, scenario, config, t, 1);
    t += dt;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

TEST(ModalHost, ResetReturnsToTheSteadyStateWithoutAllocatingAndTimeGoesOn) {
  const Config config = DefaultConfig();
  ModalHost host(config);
  const Scenario gust = LoadScenario(Source("config/scenarios/gust.yaml"));
  Fly(host, gust, config, 0.0, 300);
  const SimOutputs before = host.active().outputs();
  ASSERT_GT(std::abs(before.coefficients[1].c[0]), 0.0);
  CommandOutcome outcome{};
  {
    const test::AllocationCounter allocations;
    outcome = host.ResetToSteady();
    EXPECT_EQ(allocations.count(), 0u);
  }
  EXPECT_EQ(outcome, CommandOutcome::kDone);
  SimInputs steady = SteadyFlightInputs(FlightConditionFromConfig(config));
  steady.freeze = true;  // the first frame after the reset shows the restored state as it is
  ASSERT_EQ(host.active().Step(steady), SimStatus::kOk);
  const SimOutputs& after = host.active().outputs();
  for (const DirectionCoefficients& d : after.coefficients) {
    for (int k = 0; k < d.n; ++k) EXPECT_EQ(d.c[static_cast<std::size_t>(k)], 0.0) << k;
  }
  EXPECT_GT(after.sim_time_s, before.sim_time_s);
  EXPECT_GT(after.frame, before.frame);
}

TEST(ModalHost, ReLinearisesInATurnOffTheLoopThreadAndPublishesEachNewModelFirst) {
  const Config config = DefaultConfig();
  std::vector<std::uint32_t> published;  // outlives the host, whose worker thread appends to it
  ModalHost host(config);
  host.SetModelPublisher([&](const HoseDescriptionData& d) { published.push_back(d.revision); });
  const Scenario turn = LoadScenario(Source("config/scenarios/turn15.yaml"));
  double t = 0.0;
  FlyUntilSwapped(host, turn, config, t, 1);
  ASSERT_GE(host.relinearisations(), 1u) << "no re-linearisation within the turn entry";
  EXPECT_EQ(host.failed_builds(), 0u);
  ASSERT_FALSE(published.empty());
  EXPECT_EQ(published.front(), 2u);  // the start-up model is revision 1
  EXPECT_EQ(host.simulator().description().revision, published.back());
  EXPECT_EQ(host.active().outputs().model_revision, published.back());
}

// Steps a lock-step `host` and the offline re-linearising simulator side by side through the
// first `frames` frames of `scenario`, asserting the same model revision, basket and published
// coefficients to the bit in every frame.
void ExpectLockstepAsOffline(ModalHost& host, RelinearisingSimulator& offline,
                             const Scenario& scenario, const Config& config, std::uint64_t frames) {
  const double dt = offline.dt();
  for (std::uint64_t k = 0; k < frames; ++k) {
    const SimInputs in =
        ScenarioInputsAt(scenario, ScenarioGeometryFromConfig(config), static_cast<double>(k) * dt);
    ASSERT_EQ(host.active().Step(in), SimStatus::kOk);
    host.AfterStep(SimStatus::kOk);
    ASSERT_EQ(offline.Step(in), SimStatus::kOk);
    const SimOutputs& a = host.active().outputs();
    const SimOutputs& b = offline.outputs();
    ASSERT_EQ(a.model_revision, b.model_revision) << k;
    ASSERT_EQ(a.p_WD, b.p_WD) << k;
    for (std::size_t d = 0; d < 3; ++d) {
      for (int i = 0; i < a.coefficients[d].n; ++i) {
        ASSERT_EQ(a.coefficients[d].c[static_cast<std::size_t>(i)],
                  b.coefficients[d].c[static_cast<std::size_t>(i)])
            << k;
      }
    }
  }
}

TEST(ModalHost, LockstepSwapsOnTheSameFramesAsTheOfflineSimulatorBitForBit) {
  const Config config = DefaultConfig({"node.timing=lockstep"});
  ModalHost host(config);
  RelinearisingSimulator offline(HoseSimParamsFromConfig(config));
  const Scenario turn = LoadScenario(Source("config/scenarios/turn15.yaml"));
  constexpr std::uint64_t kFrames = 1500;  // 15 s of the turn entry at 100 Hz
  ExpectLockstepAsOffline(host, offline, turn, config, kFrames);
  EXPECT_GE(offline.relinearisations(), 1);
  EXPECT_EQ(static_cast<std::int64_t>(host.relinearisations()), offline.relinearisations());
}

TEST(ModalHost, LockstepHoldsTheSwapWhileCoupledAsTheOfflineSimulatorDoes) {
  // a capture, a 15 deg roll-in while coupled, a back-out disconnect (tests/data/dock_turn.yaml):
  // the node applies the same rule, so no swap while docking holds the hose, and the frames stay
  // bit-identical to the offline run through the capture, the held swap and the release
  const Config config = DefaultConfig({"node.timing=lockstep"});
  ModalHost host(config);
  RelinearisingSimulator offline(HoseSimParamsFromConfig(config));
  const Scenario scenario = LoadScenario(Source("tests/data/dock_turn.yaml"));
  ExpectLockstepAsOffline(host, offline, scenario, config,
                          static_cast<std::uint64_t>(ScenarioFrames(scenario, offline.dt())));
  const SimOutputs& o = host.active().outputs();
  EXPECT_EQ(o.docking.captures, 1U);
  EXPECT_EQ(o.docking.disconnects, 1U);
  EXPECT_EQ(o.docking.breakaways, 0U);
  EXPECT_GE(offline.relinearisations(), 1);
  EXPECT_EQ(static_cast<std::int64_t>(host.relinearisations()), offline.relinearisations());
}

TEST(ModalHost, TheReelMovesTheHoseToANewLengthInStepsAtItsSpeed) {
  const Config config = DefaultConfig();
  ModalHost host(config);
  EXPECT_EQ(host.SetHoseLength(config.hose.length_m + 1.0), CommandOutcome::kRejected);
  EXPECT_EQ(host.SetHoseLength(kMinHoseLength_m / 2.0), CommandOutcome::kRejected);
  EXPECT_EQ(host.SetHoseLength(std::nan("")), CommandOutcome::kRejected);
  const double target = config.hose.length_m - 1.0;
  ASSERT_EQ(host.SetHoseLength(target), CommandOutcome::kDone);  // the reel moves from now on
  const SimInputs steady = SteadyFlightInputs(FlightConditionFromConfig(config));
  // 1 m at node.reel_speed_mps, plus a model build per reel step on the worker: bounded in wall
  // time rather than frames, since a sanitizer build takes ten times as long to build a model
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  double largest_jump = 0.0;
  Vec3 previous = host.active().outputs().p_AD;
  int frames = 0;
  for (; std::chrono::steady_clock::now() < deadline &&
         host.active().outputs().hose_length_m != target;
       ++frames) {
    ASSERT_EQ(host.active().Step(steady), SimStatus::kOk);
    host.AfterStep(SimStatus::kOk);
    const Vec3 p = host.active().outputs().p_AD;
    if (frames > 0) largest_jump = std::max(largest_jump, (p - previous).norm());
    previous = p;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  EXPECT_EQ(host.active().outputs().hose_length_m, target);
  const auto steps = static_cast<std::uint64_t>(std::ceil(1.0 / config.node.reel_step_m - 1e-9));
  EXPECT_EQ(host.relinearisations(), steps);
  // a step of dL moves the coupling point by the change of the steady end position, at most
  // (1 + T/EA) dL (T/EA < 0.5 %), plus the deviation carried in u = s/L, scaled by dL/L (< 1 %
  // of a deviation below a metre): at most 1.1 dL, and at least half of it (the hose end trails)
  constexpr double kStepBound = 1.1;
  EXPECT_LE(largest_jump, kStepBound * config.node.reel_step_m);
  EXPECT_GE(largest_jump, 0.5 * config.node.reel_step_m);
  RecordProperty("largest_basket_step_m", std::to_string(largest_jump));
}

// Steps until the queued parameter command has an outcome; returns it (false: none in time).
bool FlyUntilOutcome(ModalHost& host, const Scenario& scenario, const Config& config, double& t,
                     bool& accepted) {
  constexpr int kMaxFrames = 2000;  // bounds a failing run only (a build takes ~30 ms)
  for (int i = 0; i < kMaxFrames; ++i) {
    Fly(host, scenario, config, t, 1);
    t += host.active().dt();
    if (host.TakeQueuedOutcome(accepted)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

TEST(ModalHost, LoadsParametersOffTheLoopAndRefusesWhatItCannotChangeWhileRunning) {
  const Config config = DefaultConfig();
  ModalHost host(config);
  const Scenario level = LoadScenario(Source("config/scenarios/straight.yaml"));
  double t = 0.0;
  const char good[] = "hose.normal_drag_coefficient=1.2";
  ASSERT_EQ(host.LoadParameters(good, sizeof good), CommandOutcome::kQueued);
  // one parameter command at a time
  EXPECT_EQ(host.LoadParameters(good, sizeof good), CommandOutcome::kRejected);
  bool accepted = false;
  ASSERT_TRUE(FlyUntilOutcome(host, level, config, t, accepted));
  EXPECT_TRUE(accepted);
  EXPECT_FALSE(host.TakeQueuedOutcome(accepted)) << "an outcome is taken once";
  EXPECT_EQ(host.relinearisations(), 1u);
  EXPECT_EQ(host.failed_builds(), 0u);
  // refused on the loop thread at once, before any build: off the list, the mapping form, paths
  for (const char* bad :
       {"node.rate_hz=50", "node={rate_hz: 10, publish_rate_hz: 10}",
        "hose={linear_density_kg_per_m: 1}", "flow={tanker_wake: {}}",
        "receiver.flow_table=/dev/zero", "node.qos_profile=/tmp/x.xml",
        "flow.turbulence.enabled=true", "hose.length_m=20", "no.such.key=1", ";;"}) {
    EXPECT_EQ(host.LoadParameters(bad, std::string(bad).size() + 1), CommandOutcome::kRejected)
        << bad;
  }
  // well-formed, on the list, but out of the key's range: refused by its build
  const char out_of_range[] = "hose.normal_drag_coefficient=-3";
  ASSERT_EQ(host.LoadParameters(out_of_range, sizeof out_of_range), CommandOutcome::kQueued);
  ASSERT_TRUE(FlyUntilOutcome(host, level, config, t, accepted));
  EXPECT_FALSE(accepted);
  EXPECT_EQ(host.failed_builds(), 1u);
  EXPECT_EQ(host.relinearisations(), 1u);
  EXPECT_EQ(host.refused_parameters(), 12u);  // 1 busy + 10 malformed + 1 out of range
}

TEST(ModalHost, AParameterBuildOverItsTimeBoundIsRefused) {
  const Config config = DefaultConfig();
  constexpr double kBound_s = 0.05;                            // the bound of this test [s]
  constexpr auto kSlowBuild = std::chrono::milliseconds(300);  // six times the bound
  ModalHost host(config, kBound_s);
  host.SetBeforeBuildHookForTest([&] { std::this_thread::sleep_for(kSlowBuild); });
  const Scenario level = LoadScenario(Source("config/scenarios/straight.yaml"));
  double t = 0.0;
  const char text[] = "drogue.drag_coefficient=0.9";
  ASSERT_EQ(host.LoadParameters(text, sizeof text), CommandOutcome::kQueued);
  bool accepted = true;
  ASSERT_TRUE(FlyUntilOutcome(host, level, config, t, accepted));
  EXPECT_FALSE(accepted);
  EXPECT_EQ(host.relinearisations(), 0u);
  EXPECT_EQ(host.failed_builds(), 1u);
}

TEST(ModalHost, LockstepWaitsForASlowBuildAndStaysBitIdentical) {
  const Config config = DefaultConfig({"node.timing=lockstep"});
  ModalHost host(config);
  // every build slowed far beyond its ~30 ms; the swap must still fall on the offline frame
  constexpr auto kSlowBuild = std::chrono::milliseconds(1500);
  host.SetBeforeBuildHookForTest([&] { std::this_thread::sleep_for(kSlowBuild); });
  RelinearisingSimulator offline(HoseSimParamsFromConfig(config));
  const Scenario turn = LoadScenario(Source("config/scenarios/turn15.yaml"));
  const double dt = offline.dt();
  for (std::uint64_t k = 0; offline.relinearisations() < 1 || k % 100 != 0; ++k) {
    constexpr std::uint64_t kMaxFrames = 3000;  // bounds a failing run only
    ASSERT_LT(k, kMaxFrames);
    const SimInputs in =
        ScenarioInputsAt(turn, ScenarioGeometryFromConfig(config), static_cast<double>(k) * dt);
    ASSERT_EQ(host.active().Step(in), SimStatus::kOk);
    host.AfterStep(SimStatus::kOk);
    ASSERT_EQ(offline.Step(in), SimStatus::kOk);
    ASSERT_EQ(host.active().outputs().model_revision, offline.outputs().model_revision) << k;
    ASSERT_EQ(host.active().outputs().p_WD, offline.outputs().p_WD) << k;
  }
  EXPECT_EQ(static_cast<std::int64_t>(host.relinearisations()), offline.relinearisations());
}

TEST(ModalHost, ALockstepWaitForABuildEndsWhenTheLoopStops) {
  const Config config = DefaultConfig({"node.timing=lockstep"});
  ModalHost host(config);
  std::atomic<bool> release{false};
  std::atomic<bool> stop{false};
  host.WatchStop(&stop);
  host.SetBeforeBuildHookForTest([&] {
    while (!release.load()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  });
  const char text[] = "drogue.drag_coefficient=0.9";
  ASSERT_EQ(host.LoadParameters(text, sizeof text), CommandOutcome::kQueued);
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    stop.store(true);
  });
  const SimInputs steady = SteadyFlightInputs(FlightConditionFromConfig(config));
  ASSERT_EQ(host.active().Step(steady), SimStatus::kOk);
  host.AfterStep(SimStatus::kOk);  // submits the build and waits: only the stop ends it
  EXPECT_TRUE(stop.load());
  stopper.join();
  release.store(true);
  host.StopWorker();
  EXPECT_EQ(host.relinearisations(), 0u);
}

}  // namespace
}  // namespace aar::node
