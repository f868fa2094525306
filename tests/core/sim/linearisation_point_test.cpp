#include "core/sim/linearisation_point.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "core/atmosphere/isa.hpp"
#include "core/config/model_params.hpp"
#include "core/sim/hose_environment.hpp"
#include "tests/support/test_config.hpp"

namespace aar {
namespace {

const std::string kDefaultConfig = test::TestConfigPath();
constexpr double kEps = std::numeric_limits<double>::epsilon();

TEST(LinearisationPoint, ConfiguredPointIsStraightLevelFlight) {
  const Config c = LoadConfig(kDefaultConfig);
  const LinearisationPoint p = ConfiguredLinearisationPoint(HoseSimParamsFromConfig(c));
  EXPECT_EQ(p.true_airspeed_mps, c.flight.true_airspeed_mps);
  EXPECT_EQ(p.pressure_altitude_m, c.flight.altitude_m);
  EXPECT_EQ(p.density_kg_per_m3, Isa({}, c.flight.altitude_m).density);
  EXPECT_EQ(p.sideslip_rad, c.flight.sideslip_rad);
  EXPECT_EQ(p.apparent_gravity_A, Vec3(0.0, 0.0, kStandardGravity));
  EXPECT_EQ(p.hose_length_m, c.hose.length_m);
}

TEST(LinearisationPoint, TankerOfTheConfiguredPointIsSteadyFlight) {
  const Config c = LoadConfig(kDefaultConfig, {"flight.sideslip_deg=2"});
  const AircraftKinematics a = LinearisationTanker(
      FlightConditionFromConfig(c), ConfiguredLinearisationPoint(HoseSimParamsFromConfig(c)));
  const AircraftKinematics b = SteadyFlightInputs(FlightConditionFromConfig(c)).tanker;
  EXPECT_EQ(a.q_WB.coeffs(), b.q_WB.coeffs());
  EXPECT_EQ(a.v_WB, b.v_WB);
  EXPECT_EQ(a.p_WB, b.p_WB);
  EXPECT_EQ(a.beta_rad, b.beta_rad);
}

TEST(LinearisationPoint, TiltedGravityBanksTheTankerWithItsVelocityLevel) {
  const Config c = LoadConfig(kDefaultConfig);
  LinearisationPoint p = ConfiguredLinearisationPoint(HoseSimParamsFromConfig(c));
  const double bank = 15.0 * std::numbers::pi / 180.0;
  // a right turn: the exit accelerates to the right (+y), apparent gravity tilts to the left
  p.apparent_gravity_A = Vec3(0.0, -kStandardGravity * std::tan(bank), kStandardGravity);
  const AircraftKinematics t = LinearisationTanker(FlightConditionFromConfig(c), p);
  const Mat3 R = t.q_WB.toRotationMatrix();
  // body z lies along the apparent gravity (a coordinated turn), body y has come down (right
  // wing low), the velocity stays horizontal: rotations of unit vectors, a few eps
  constexpr double kTol = 8.0 * kEps;
  EXPECT_NEAR(R.col(2).dot(p.apparent_gravity_A.normalized()),
              std::cos(c.flight.angle_of_attack_rad), kTol);
  EXPECT_GT(R.col(1).z(), 0.0);
  EXPECT_NEAR(t.v_WB.z(), 0.0, kTol * t.true_airspeed_mps);
  EXPECT_NEAR(t.v_WB.norm(), t.true_airspeed_mps, kTol * t.true_airspeed_mps);
}

TEST(LinearisationPoint, GravityDirectionChangeIsAccurateAtSmallAngles) {
  const double angle = 1e-6;  // [rad], where acos of the dot product would lose half its digits
  const Vec3 a(0.0, 0.0, 9.8);
  const Vec3 b = 2.0 * (Eigen::AngleAxisd(angle, Vec3::UnitX()) * a);
  constexpr double kRelTol = 16.0 * kEps;  // atan2 of two rounded norms: a few eps relative
  EXPECT_NEAR(GravityDirectionChange(a, b), angle, kRelTol * angle);
  EXPECT_EQ(GravityDirectionChange(a, Vec3::Zero()), 0.0);
}

TEST(NeedsRelinearisation, EachThresholdTriggersAndNothingBelowThem) {
  const Config c = LoadConfig(kDefaultConfig);
  const RelinearisationParams params = RelinearisationParamsFromConfig(c);
  const LinearisationPoint model = ConfiguredLinearisationPoint(HoseSimParamsFromConfig(c));
  EXPECT_FALSE(NeedsRelinearisation(model, model, params));
  const double below = 0.9;  // share of a threshold that must not trigger [-]
  const double above = 1.1;  // share that must [-]
  for (const double share : {below, above}) {
    const bool expected = share > 1.0;
    LinearisationPoint m = model;
    m.true_airspeed_mps += share * params.airspeed_change_mps;
    EXPECT_EQ(NeedsRelinearisation(model, m, params), expected) << "airspeed " << share;
    m = model;
    m.apparent_gravity_A =
        Eigen::AngleAxisd(share * params.gravity_direction_change_rad, Vec3::UnitX()) *
        model.apparent_gravity_A;
    EXPECT_EQ(NeedsRelinearisation(model, m, params), expected) << "gravity " << share;
    m = model;
    m.density_kg_per_m3 *= 1.0 - share * params.density_change;
    EXPECT_EQ(NeedsRelinearisation(model, m, params), expected) << "density " << share;
  }
  for (const double share : {below, above}) {
    LinearisationPoint pull = model;
    pull.apparent_gravity_A *= 1.0 + share * params.load_factor_change;
    EXPECT_EQ(NeedsRelinearisation(model, pull, params), share > 1.0) << "load factor " << share;
  }
  LinearisationPoint longer = model;
  longer.hose_length_m += 0.5;
  EXPECT_TRUE(NeedsRelinearisation(model, longer, params));
  RelinearisationParams off = params;
  off.enabled = false;
  EXPECT_FALSE(NeedsRelinearisation(model, longer, off));
  LinearisationPoint bad = model;
  bad.true_airspeed_mps = std::nan("");
  EXPECT_FALSE(NeedsRelinearisation(model, bad, params));
}

TEST(RelinearisationDeparture, IsTheLargestShareOfAThreshold) {
  const Config c = LoadConfig(kDefaultConfig);
  const RelinearisationParams params = RelinearisationParamsFromConfig(c);
  const LinearisationPoint model = ConfiguredLinearisationPoint(HoseSimParamsFromConfig(c));
  // shares of exact binary fractions of the thresholds: the ratio comes back to a few eps
  constexpr double kTol = 16.0 * kEps;
  EXPECT_EQ(RelinearisationDeparture(model, model, params), 0.0);
  LinearisationPoint m = model;
  m.true_airspeed_mps += 0.5 * params.airspeed_change_mps;
  m.apparent_gravity_A *= 1.0 + 0.25 * params.load_factor_change;
  EXPECT_NEAR(RelinearisationDeparture(model, m, params), 0.5, kTol);
  m.true_airspeed_mps = std::nan("");  // a NaN share never wins: the load factor's remains
  EXPECT_NEAR(RelinearisationDeparture(model, m, params), 0.25, kTol);
  LinearisationPoint longer = model;
  longer.hose_length_m += 0.5;
  EXPECT_TRUE(std::isinf(RelinearisationDeparture(model, longer, params)));
}

TEST(FlightConditionFilter, TheTimeConstantFollowsTheLowestMode) {
  RelinearisationParams params;
  params.filter_time_s = 1.0;
  params.filter_mode_periods = 2.0;
  EXPECT_EQ(FilterTimeConstant(params, 0.2), 10.0);  // two periods of 5 s
  EXPECT_EQ(FilterTimeConstant(params, 4.0), 1.0);   // never below filter_time_s
  EXPECT_EQ(FilterTimeConstant(params, 0.0), 1.0);   // no oscillating mode
  EXPECT_EQ(FilterTimeConstant(params, std::nan("")), 1.0);
}

TEST(FlightConditionFilter, PassesAnOscillationWithTheSecondOrderGain) {
  // a 0.3 Hz input through tau = 5 s (one period of a 0.2 Hz lowest mode): the two stages of
  // tau/2 pass 1 / (1 + (pi f tau)^2) = 0.0433 in continuous time; backward Euler's gain per stage
  // is off by at most omega dt / 2 relative (its s ~ (1 - e^{-i omega dt}) / dt), two stages omega
  // dt, plus the starting transient, e^{-t / (tau/2)} t / (tau/2) ~ 1e-7 after 100 s
  constexpr double kFrequencyHz = 0.3;
  constexpr double kTau = 5.0;         // [s]
  constexpr double kDt = 0.01;         // [s]
  constexpr double kAmplitude = 1.78;  // [m/s^2]: 0.5 m of heave at 0.3 Hz
  const double omega = 2.0 * std::numbers::pi * kFrequencyHz;
  const double expected = kAmplitude / (1.0 + std::pow(std::numbers::pi * kFrequencyHz * kTau, 2));
  const double tolerance = omega * kDt * expected + 1e-6 * kAmplitude;
  FlightConditionFilter f = FilterAtRest(FlightConditionValues{});
  double peak = 0.0;
  for (int k = 1; k <= 30000; ++k) {
    FlightConditionValues u;
    u.a_A.z() = kAmplitude * std::sin(omega * k * kDt);
    AdvanceFilter(u, kDt, kTau, f);
    if (k * kDt > 200.0) peak = std::max(peak, std::abs(f.mean.a_A.z()));
  }
  std::printf("[measured] 0.3 Hz through tau = 5 s: gain %.5f (continuous %.5f)\n",
              peak / kAmplitude, expected / kAmplitude);
  EXPECT_NEAR(peak, expected, tolerance);
  // and a constant passes unchanged (gain 1 at rest): a held bank is measured in full
  FlightConditionFilter held = FilterAtRest(FlightConditionValues{});
  FlightConditionValues bank;
  bank.a_A.y() = 2.6;  // [m/s^2], a 15 deg bank's lateral apparent gravity
  for (int k = 0; k < 20000; ++k) AdvanceFilter(bank, kDt, kTau, held);
  // after 200 s = 80 tau/2 the remainder is ~ 80 e^-80 of the step; rounding stops each stage
  // where its update gain (u - x) falls below half an ulp of x, |u - x| < eps |u| / gain
  const double gain = kDt / (0.5 * kTau + kDt);
  EXPECT_NEAR(held.mean.a_A.y(), bank.a_A.y(), 2.0 * kEps * bank.a_A.y() / gain);
}

}  // namespace
}  // namespace aar
