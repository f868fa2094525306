#include "core/sim/relinearising_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/config/model_params.hpp"
#include "core/config/scenario_file.hpp"
#include "core/hose/modal_model.hpp"
#include "core/sim/linearisation_point.hpp"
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
  // turn15 with 20 s more of straight flight at its end: the filter's mean delay is one period
  // of the pendulum mode (5 s), so the measured condition is back to straight flight to 1e-4 of
  // the bank 25 s after the roll-out ((1 + 10) e^-10 of the step through the two stages)
  constexpr double kSettle = 20.0;  // [s]
  Scenario scenario = LoadScenario(kScenarios + "turn15.yaml");
  scenario.duration_s += kSettle;
  scenario.segments.back().duration_s += kSettle;
  PrepareScenario(scenario);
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

TEST(RelinearisingSimulator, StartedOnASharedModelItRunsAsIfBuiltAlone) {
  // a turn in turbulence: the swaps happen, and the seed reaches the adopted states too
  const Scenario scenario = LoadScenario(kScenarios + "turn15.yaml");
  const auto config = [&](int seed) {
    return LoadConfigForScenario(
        kDefaultConfig, scenario,
        {"flow.turbulence.enabled=true", "flow.turbulence.seed=" + std::to_string(seed)});
  };
  const HoseSimParams p1 = HoseSimParamsFromConfig(config(1));
  const HoseSimParams p5 = HoseSimParamsFromConfig(config(5));
  const auto shared = std::make_shared<const ModalSimModel>(p1, ConfiguredLinearisationPoint(p1));
  RelinearisingSimulator alone(p5);
  const auto on_shared = MakeModalSimulator(p5, shared, 5);
  const ScenarioGeometry geometry = ScenarioGeometryFromConfig(config(5));
  const std::int64_t frames = ScenarioFrames(scenario, alone.dt());
  for (std::int64_t k = 0; k < frames; ++k) {
    const SimInputs in = ScenarioInputsAt(scenario, geometry, static_cast<double>(k) * alone.dt());
    ASSERT_EQ(alone.Step(in), on_shared->Step(in)) << k;
  }
  const auto& relin = dynamic_cast<const RelinearisingSimulator&>(*on_shared);
  EXPECT_GE(relin.relinearisations(), 1);
  EXPECT_EQ(relin.relinearisations(), alone.relinearisations());
  EXPECT_EQ(StateOf(relin.active()), StateOf(alone.active()));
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

TEST(RelinearisationTrigger, ASwingAcrossTheThresholdNeverSwapsALastingDepartureDoesAfterTheHold) {
  RelinearisationParams params;  // release 0.5, hold 1 s, interval 1 s
  constexpr double kDt = 0.01;   // [s]
  const auto hold = static_cast<std::uint64_t>(std::llround(params.hold_s / kDt));
  const auto interval = RelinearisationIntervalFrames(params, kDt);
  // a residue swinging between 1.2 and 0.3 thresholds at 1 Hz: armed on each crest, disarmed on
  // each trough (below the release share) before the 1 s hold is over
  RelinearisationTrigger swing;
  int swaps = 0;
  for (std::uint64_t k = 1; k <= 2000; ++k) {
    const double departure =
        0.75 + 0.45 * std::sin(2.0 * std::numbers::pi * static_cast<double>(k) * kDt);
    if (AdvanceTrigger(swing, departure, k, params, kDt)) {
      ++swaps;
      RestartTrigger(swing, k);
    }
  }
  EXPECT_EQ(swaps, 0);
  // a step to 1.2 that then relaxes to 0.6 (above the release share) stays armed: one swap
  // after the hold, none earlier
  RelinearisationTrigger step;
  std::uint64_t swapped_at = 0;
  const std::uint64_t start = 2 * interval;  // well after the start's interval
  for (std::uint64_t k = start; k < start + 3 * hold; ++k) {
    const double departure = k == start ? 1.2 : 0.6;
    if (AdvanceTrigger(step, departure, k, params, kDt) && swapped_at == 0) swapped_at = k;
  }
  EXPECT_EQ(swapped_at, start + hold);
  // a new hose length (infinite departure) swaps at once, but not within the interval
  RelinearisationTrigger reel;
  RestartTrigger(reel, start);
  EXPECT_FALSE(AdvanceTrigger(reel, std::numeric_limits<double>::infinity(), start + interval - 1,
                              params, kDt));
  EXPECT_TRUE(
      AdvanceTrigger(reel, std::numeric_limits<double>::infinity(), start + interval, params, kDt));
  // a NaN departure disarms
  EXPECT_FALSE(AdvanceTrigger(step, std::nan(""), start + 10 * hold, params, kDt));
  EXPECT_FALSE(step.armed);
}

/// A heave scenario at `airspeed_mps` and `altitude_m`: 3 s straight, then `cycles` of
/// amplitude `amplitude_m` at `frequency_hz` (one ramp cycle each end), then 3 s straight.
Scenario HeaveScenario(double amplitude_m, double frequency_hz, int cycles,
                       double airspeed_mps = 110.0, double altitude_m = 3048.0) {
  const double duration = cycles / frequency_hz;
  return LoadScenarioFromString(
      "duration_s: " + std::to_string(duration + 6.0) + "\ntanker: {start_position_m: [0.0, 0.0, " +
          std::to_string(-altitude_m) + "], true_airspeed_mps: " + std::to_string(airspeed_mps) +
          ", alpha_deg: 3.0, segments: [{kind: straight, duration_s: 3.0}, {kind: heave, "
          "duration_s: " +
          std::to_string(duration) + ", amplitude_m: " + std::to_string(amplitude_m) +
          ", frequency_hz: " + std::to_string(frequency_hz) +
          ", cycles: " + std::to_string(cycles) + "}]}\n",
      "heave.yaml");
}

/// What a heave run shows.
struct HeaveRun {
  std::int64_t swaps = 0;
  double departure_max = 0.0;  ///< largest RelinearisationDeparture after a step [-]
  double tension_min = 0.0;    ///< [N]
  double tension_max = 0.0;    ///< [N]
  std::int64_t slack_frames = 0;
  double tau = 0.0;  ///< filter time constant [s]
};

/// Flies `scenario` with `sim` (a RelinearisingSimulator gives the swaps and departures too).
HeaveRun FlyHeave(HoseSimulator& sim, const Scenario& scenario, const Config& config) {
  HeaveRun r;
  r.tension_min = r.tension_max = sim.outputs().tension_root_N;
  const auto* relin = dynamic_cast<const RelinearisingSimulator*>(&sim);
  if (relin != nullptr) r.tau = relin->active().sim_model().filter_time_s();
  const RelinearisationParams params = RelinearisationParamsFromConfig(config);
  const ScenarioRunSummary run = RunScenario(
      sim, scenario, ScenarioGeometryFromConfig(config),
      [&](std::int64_t, const SimInputs&, const SimOutputs& o) {
        r.tension_min = std::min(r.tension_min, o.tension_root_N);
        r.tension_max = std::max(r.tension_max, o.tension_root_N);
        r.slack_frames += o.slack_predicted ? 1 : 0;
        if (relin == nullptr) return;
        r.departure_max = std::max(
            r.departure_max,
            RelinearisationDeparture(relin->active().point(),
                                     relin->active().MeasuredLinearisationPoint(), params));
      });
  EXPECT_EQ(run.rejected, 0);
  r.swaps = relin != nullptr ? relin->relinearisations() : 0;
  return r;
}

HeaveRun FlyHeave(const Scenario& scenario, const Config& config) {
  RelinearisingSimulator sim(HoseSimParamsFromConfig(config));
  return FlyHeave(sim, scenario, config);
}

TEST(RelinearisingSimulator, ATankerHeaveDoesNotRelineariseTheHose) {
  // 0.5 m at 0.3 Hz and 0.25 m at 1 Hz (1 g of exit acceleration), the default rule. The
  // filter passes the exit's acceleration A (2 pi f)^2 with 1 / (1 + (pi f tau)^2) (the steady
  // sinusoid; the smooth start adds no mean), so the measured load factor swings by at most
  // that over g: below one threshold (load_factor_change) the trigger never arms, and no other
  // quantity of the point moves (TAS by v^2 / 2V < 0.02 m/s)
  const Config config = LoadConfig(kDefaultConfig);
  const RelinearisationParams params = RelinearisationParamsFromConfig(config);
  struct Case {
    double amplitude_m, frequency_hz;
    int cycles;
  };
  for (const Case c : {Case{0.5, 0.3, 6}, Case{0.25, 1.0, 15}}) {
    SCOPED_TRACE(c.frequency_hz);
    const HeaveRun run = FlyHeave(HeaveScenario(c.amplitude_m, c.frequency_hz, c.cycles), config);
    const double omega = 2.0 * std::numbers::pi * c.frequency_hz;
    const double residue = c.amplitude_m * omega * omega /
                           (1.0 + std::pow(std::numbers::pi * c.frequency_hz * run.tau, 2)) /
                           kStandardGravity / params.load_factor_change;
    std::printf(
        "[measured] heave %.2f m at %.1f Hz: tau %.2f s, residue bound %.3f, largest "
        "departure %.3f thresholds, %lld swaps, root tension %.0f..%.0f N, %lld slack frames\n",
        c.amplitude_m, c.frequency_hz, run.tau, residue, run.departure_max,
        static_cast<long long>(run.swaps), run.tension_min, run.tension_max,
        static_cast<long long>(run.slack_frames));
    // the premise of the bound: the residue and its 10 % margin below the arming threshold
    ASSERT_LT(1.1 * residue, 1.0);
    // the discrete filter's gain is within omega dt of the continuous one's (FlightCondition-
    // Filter test) and the start ramp's transient adds less than that: 10 % margin
    EXPECT_LT(run.departure_max, 1.1 * residue);
    EXPECT_EQ(run.swaps, 0);
    EXPECT_GT(run.tension_min, 0.0);  // no sign change: the modal hose stays taut
  }
}

TEST(RelinearisingSimulator, ACoupledTurnWaitsForTheReleaseToRelinearise) {
  // refuelling in a turn: a receiver captured in straight flight (config/scenarios/dock.yaml's
  // approach) holds the capture point while the tanker rolls into a 15 deg bank, then backs out
  // at 0.5 m/s. A swap re-expresses the hose about the banked steady shape: the strain fit moves
  // the basket along the hose by the two linear models' second-order difference (centimetres,
  // ModalSimulatorRelinearisation tests) and the reel's retraction turns with the root tangent;
  // held by the coupling spring, a centimetre is kilonewtons. So no swap while docking holds the
  // hose, the trigger stays armed, and the swap follows the release
  const Config config = LoadConfig(kDefaultConfig);
  const Scenario scenario =
      LoadScenario(std::string(AAR_SOURCE_DIR) + "/tests/data/dock_turn.yaml");
  RelinearisingSimulator sim(HoseSimParamsFromConfig(config));
  std::uint32_t revision = sim.outputs().model_revision;
  bool armed_while_engaged = false;
  std::int64_t released = -1, first_swap = -1;
  const ScenarioRunSummary run =
      RunScenario(sim, scenario, ScenarioGeometryFromConfig(config),
                  [&](std::int64_t k, const SimInputs&, const SimOutputs& o) {
                    const bool engaged = DockingEngaged(sim.active().state());
                    if (o.model_revision != revision) {
                      EXPECT_FALSE(engaged) << k;
                      if (first_swap < 0) first_swap = k;
                      revision = o.model_revision;
                    }
                    if (engaged && sim.trigger().armed) armed_while_engaged = true;
                    if (o.docking.captures > 0 && !engaged && released < 0) released = k;
                  });
  std::printf(
      "[measured] coupled turn: released at frame %lld, first swap at frame %lld, %lld swaps; "
      "%llu captures, %llu disconnects, %llu breakaways\n",
      static_cast<long long>(released), static_cast<long long>(first_swap),
      static_cast<long long>(sim.relinearisations()),
      static_cast<unsigned long long>(sim.outputs().docking.captures),
      static_cast<unsigned long long>(sim.outputs().docking.disconnects),
      static_cast<unsigned long long>(sim.outputs().docking.breakaways));
  EXPECT_EQ(run.rejected, 0);
  EXPECT_EQ(sim.outputs().docking.captures, 1U);
  EXPECT_EQ(sim.outputs().docking.disconnects, 1U);
  EXPECT_EQ(sim.outputs().docking.breakaways, 0U);
  EXPECT_TRUE(armed_while_engaged);  // a swap was due while coupled: the rule held it back
  ASSERT_GE(released, 0);
  EXPECT_GE(sim.relinearisations(), 1);
  EXPECT_GE(first_swap, released);  // the frame it is released or later
}

}  // namespace
}  // namespace aar

namespace aar {
namespace {

TEST(RelinearisingSimulatorLong,
     ALargeHeaveNeitherRelinearisesNorTurnsTheTensionWhereTheReferenceIsTaut) {
  // the hose of a new user's first try (tests/core/hose/linear_plant_test.cpp: 22.86 m,
  // 4.11 kg/m, EI 0, EA 1e7 N, a 29.5 kg basket without lift, 3000 m, 105 m/s, every flow
  // field off) under 0.5 m of heave at 0.3 Hz (its first in-plane mode) and 0.25 m at 1 Hz,
  // the default rule, against the nonlinear reference: no swap (the filter's residue,
  // ATankerHeaveDoesNotRelineariseTheHose) and no sign change of the modal root tension while
  // the reference stays taut. The extremes are printed for docs/validation.md §5, which
  // compares them with the reference's range (the linear model's limits at 5 m of basket swing)
  const Config config =
      LoadConfig(kDefaultConfig,
                 {"flight.altitude_m=3000", "flight.true_airspeed_mps=105", "hose.length_m=22.86",
                  "hose.linear_density_kg_per_m=4.11", "hose.bending_stiffness_N_m2=0",
                  "hose.axial_stiffness_N=1e7", "drogue.lift_curve_slope_per_rad=0",
                  "flow.tanker_wake.enabled=false", "flow.slipstream.enabled=false"});
  struct Case {
    double amplitude_m, frequency_hz;
    int cycles;
  };
  for (const Case c : {Case{0.5, 0.3, 12}, Case{0.25, 1.0, 25}}) {
    SCOPED_TRACE(c.frequency_hz);
    const Scenario scenario = HeaveScenario(c.amplitude_m, c.frequency_hz, c.cycles, 105.0, 3000.0);
    const HeaveRun modal = FlyHeave(scenario, config);
    const auto reference =
        MakeHoseSimulator(HoseSimParamsFromConfig(config), HoseModelKind::kReference);
    const HeaveRun ref = FlyHeave(*reference, scenario, config);
    std::printf(
        "[measured] illustrative hose, heave %.2f m at %.1f Hz: root tension modal %.0f..%.0f N "
        "(%lld swaps, %lld slack frames), reference %.0f..%.0f N\n",
        c.amplitude_m, c.frequency_hz, modal.tension_min, modal.tension_max,
        static_cast<long long>(modal.swaps), static_cast<long long>(modal.slack_frames),
        ref.tension_min, ref.tension_max);
    if (ref.tension_min > 0.0) {
      EXPECT_GT(modal.tension_min, 0.0);
    }
    EXPECT_EQ(modal.swaps, 0);
  }
}

}  // namespace
}  // namespace aar
