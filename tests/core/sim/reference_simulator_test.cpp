#include "core/sim/reference_simulator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "core/hose/reference_model.hpp"
#include "core/sim/hose_environment.hpp"
#include "core/sim/modal_simulator.hpp"
#include "core/sim/relinearising_simulator.hpp"
#include "core/sim/scenario.hpp"

namespace aar {
namespace {

const std::string kDefaultConfig = std::string(AAR_SOURCE_DIR) + "/config/c130_gripen.yaml";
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
  ReferenceSimulator ref(config);
  const Vec3 start = ref.outputs().p_AD;
  const double tension = ref.outputs().tension_root_N;
  const SimInputs level = SteadyFlightInputs(config);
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

TEST(ReferenceSimulator, StaticEquilibriumConvergesAtSecondOrder) {
  // the continuous steady state (fourth-order Runge-Kutta at 600 steps, 4e-9 m) is the limit
  // bending off: the continuous steady state neglects it (its boundary layer sqrt(EI/T) ~ 0.1 m
  // shifts the basket by a fixed ~3e-5 m that would mask the order)
  Config base = ConfigWithSegments(kTestSegments);
  base.hose.bending_stiffness_N_m2 = 0.0;
  const ModalSimulator modal(base);
  const Vec3 limit = modal.outputs().p_AD;
  std::array<double, 3> error{};
  const std::array<int, 3> segments = {10, 20, 40};
  for (std::size_t k = 0; k < 3; ++k) {
    Config c = base;
    c.reference.segments = segments[k];
    const ReferenceSimulator ref(c);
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
  const ReferenceSimulator ref(ConfigWithSegments(kTestSegments));
  for (const DirectionCoefficients& c : ref.outputs().coefficients) {
    ASSERT_GT(c.n, 0);
    for (int k = 0; k < c.n; ++k) EXPECT_EQ(c.c[static_cast<std::size_t>(k)], 0.0);
  }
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
  ReferenceSimulator ref(config);
  // the modal model as aar_sim has it (re-linearising when hose.relinearisation.enabled)
  const std::unique_ptr<HoseSimulator> modal_ptr = MakeHoseSimulator(config, HoseModelKind::kModal);
  HoseSimulator& modal = *modal_ptr;
  const Vec3 rest = ref.outputs().p_AD;
  const auto* relinearising = dynamic_cast<const RelinearisingSimulator*>(&modal);
  PairResult r;
  double sum2 = 0.0, tension2 = 0.0;
  const int frames = static_cast<int>(std::lround(window_s / ref.dt()));
  for (int k = 0; k < frames; ++k) {
    const SimInputs in = ScenarioInputsAt(sc, config, k * ref.dt());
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

// windows: (a) the pulse at 5-7 s and 2 s after; (b) the roll-in at 5-8 s and 2 s into the bank;
// (c) the first 4 s of the acceleration; (d) the closure at 5-10 s; (e) two correlation times
INSTANTIATE_TEST_SUITE_P(Scenarios, ModalVersusReference,
                         ::testing::Values(ScenarioCase{"gust", 9.0}, ScenarioCase{"turn15", 10.0},
                                           ScenarioCase{"speed_change", 14.0},
                                           ScenarioCase{"approach", 11.0},
                                           ScenarioCase{"turbulence", 6.0}),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace aar
