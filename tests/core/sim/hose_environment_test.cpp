#include "core/sim/hose_environment.hpp"

#include <array>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace aar {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kDt_s = 0.01;

/// Every flow term off: the air is the free stream of the tanker's own flight.
HoseEnvironment StillAirEnvironment() {
  EnvironmentParams p;
  p.dt_s = kDt_s;
  p.flow.airspeed = 110.0;
  p.flow.density = 0.9;
  return HoseEnvironment(p);
}

TEST(HoseEnvironment, InSteadyFlightTheExitMovesWithTheTankerAndTheAirIsTheFreeStream) {
  const HoseEnvironment env = StillAirEnvironment();
  const FlightCondition flight;
  const SimInputs in = SteadyFlightInputs(flight);
  const EnvironmentState state = env.MakeState();
  const HoseFrame f = env.Frame(in.tanker, state);
  EXPECT_EQ(f.v_WH, in.tanker.v_WB);  // no rotation: w x r is exactly zero
  EXPECT_EQ(f.w_A, Vec3::Zero());
  EXPECT_NEAR(f.R_WA.col(0).z(), 0.0, kEps);  // A is levelled
  EXPECT_NEAR(f.R_WA.determinant(), 1.0, 4.0 * kEps);
  EXPECT_NEAR((f.p_WH - in.tanker.p_WB - in.tanker.q_WB * env.exit_T()).norm(), 0.0,
              4.0 * kEps * in.tanker.p_WB.norm());
  // the free stream relative to the exit, in A: the tanker's velocity reversed
  const std::array<Vec3, 3> p_A = {Vec3::Zero(), Vec3(-10.0, 0.0, 2.0), Vec3(-22.0, 1.0, 6.0)};
  std::array<Vec3, 3> air_A;
  EnvironmentWorkspace workspace;
  ASSERT_TRUE(env.Air(in, f, state, workspace, p_A, air_A));
  const Vec3 expected_A = -(f.R_WA.transpose() * in.tanker.v_WB);
  // the free stream is rebuilt from TAS, alpha and beta through the tanker's attitude: a few
  // rounding steps on V
  const double tolerance_mps = 64.0 * kEps * flight.true_airspeed_mps;
  for (const Vec3& u : air_A) EXPECT_NEAR((u - expected_A).norm(), 0.0, tolerance_mps);
}

TEST(HoseEnvironment, ALevelTurnGivesTheHeadingRateAndTheCentripetalAccelerationOfTheExit) {
  // level, wings level, yawing at W about the vertical: psi_dot = W; the exit at r from the
  // reference point moves at v + W z x r and accelerates at W z x (W z x r) = -W^2 r_horizontal
  const HoseEnvironment env = StillAirEnvironment();
  constexpr double kYawRate_rad_s = 0.05;
  SimInputs in = SteadyFlightInputs(FlightCondition{});
  in.tanker.q_WB = Quat::Identity();
  in.tanker.w_WB_B = Vec3(0.0, 0.0, kYawRate_rad_s);
  EnvironmentState state = env.MakeState();
  HoseFrame f = env.Frame(in.tanker, state);
  env.Advance(f, state);
  f = env.Frame(in.tanker, state);  // the second frame: rates differenced, constant: zero
  const Vec3 r = env.exit_T();
  const double rounding = 16.0 * kEps;
  EXPECT_NEAR(f.heading_rate, kYawRate_rad_s, rounding * kYawRate_rad_s);
  EXPECT_EQ(f.dw_A, Vec3::Zero());
  const Vec3 w = kYawRate_rad_s * Vec3::UnitZ();
  EXPECT_NEAR((f.v_WH - in.tanker.v_WB - w.cross(r)).norm(), 0.0, rounding * in.tanker.v_WB.norm());
  const Vec3 centripetal = -kYawRate_rad_s * kYawRate_rad_s * Vec3(r.x(), r.y(), 0.0);
  EXPECT_NEAR((f.a_WH - centripetal).norm(), 0.0, rounding * centripetal.norm());
}

TEST(HoseEnvironment, ThePitchedTankersHeadingRateIsTheTurnRateAboutTheVertical) {
  // a turn about W's vertical at W with the body pitched by theta: the body rate is the
  // vertical rate seen in B; the heading still turns at W
  const HoseEnvironment env = StillAirEnvironment();
  constexpr double kTurnRate_rad_s = 0.08;
  constexpr double kPitch_rad = 0.3;
  SimInputs in = SteadyFlightInputs(FlightCondition{});
  in.tanker.q_WB = Quat(Eigen::AngleAxisd(kPitch_rad, Vec3::UnitY()));
  in.tanker.w_WB_B = in.tanker.q_WB.conjugate() * (kTurnRate_rad_s * Vec3::UnitZ());
  const HoseFrame f = env.Frame(in.tanker, env.MakeState());
  EXPECT_NEAR(f.heading_rate, kTurnRate_rad_s, 16.0 * kEps * kTurnRate_rad_s);
  EXPECT_NEAR(f.w_A.z(), kTurnRate_rad_s, 16.0 * kEps * kTurnRate_rad_s);
}

TEST(HoseEnvironment, AChangeOfRateIsDifferencedOverOneFrameAfterTheFirst) {
  const HoseEnvironment env = StillAirEnvironment();
  SimInputs in = SteadyFlightInputs(FlightCondition{});
  in.tanker.q_WB = Quat::Identity();
  EnvironmentState state = env.MakeState();
  const HoseFrame first = env.Frame(in.tanker, state);
  EXPECT_EQ(first.dw_A, Vec3::Zero());  // no previous frame: no difference
  env.Advance(first, state);
  EXPECT_TRUE(state.has_previous);
  constexpr double kYawRate_rad_s = 0.02;
  in.tanker.w_WB_B = Vec3(0.0, 0.0, kYawRate_rad_s);
  const HoseFrame second = env.Frame(in.tanker, state);
  EXPECT_NEAR(second.dw_A.z(), kYawRate_rad_s / kDt_s, 16.0 * kEps * kYawRate_rad_s / kDt_s);
}

TEST(HoseEnvironment, NonFiniteKinematicsAreFound) {
  AircraftKinematics k = SteadyFlightInputs(FlightCondition{}).tanker;
  EXPECT_TRUE(KinematicsFinite(k));
  k.w_WB_B.y() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(KinematicsFinite(k));
  k = SteadyFlightInputs(FlightCondition{}).tanker;
  k.alpha_rad = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(KinematicsFinite(k));
}

}  // namespace
}  // namespace aar
