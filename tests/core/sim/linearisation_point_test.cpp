#include "core/sim/linearisation_point.hpp"

#include <cmath>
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

}  // namespace
}  // namespace aar
