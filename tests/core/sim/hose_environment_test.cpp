#include "core/sim/hose_environment.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include <gtest/gtest.h>

#include "tests/support/test_config.hpp"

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
  const Vec3& r = env.exit_T();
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

/// A frame yawing at `w` [rad/s] about the vertical through `centre_W` [m] at time `t_s` [s]: the
/// exit at `exit0_W` [m] from the centre at t = 0, A turning with it (the kinematics of a turn).
HoseFrame TurningFrame(double w, const Vec3& centre_W, const Vec3& exit0_W, double t_s) {
  HoseFrame f;
  const Mat3 turn(Eigen::AngleAxisd(w * t_s, Vec3::UnitZ()));
  const Vec3 r = turn * exit0_W;
  const Vec3 wz = w * Vec3::UnitZ();
  f.R_WA = turn;
  f.p_WH = centre_W + r;
  f.v_WH = wz.cross(r);
  f.a_WH = wz.cross(wz.cross(r));
  f.w_A = wz;
  return f;
}

TEST(HoseEnvironment, TheRootFrameMovesWithTheRootAsItRetractsInATurn) {
  // a root at d(t) = d0 + u t + alpha t^2 / 2 in A, A yawing: the root's position in W,
  // p_WH(t) + R_WA(t) d(t), differenced at +-h about t0 gives the root frame's velocity and
  // acceleration; the central differences' error is h^2/6 of the third derivative (w^3 |d|
  // and its kin, ~1e-9 of the values here) plus the rounding of p / h^2
  constexpr double kW = 0.05;  // [rad/s]
  const Vec3 centre(1000.0, -200.0, -3000.0);
  const Vec3 exit0(-3.0, 2.0, 1.0);
  const Vec3 d0(-1.2, 0.1, -0.3), u(-0.9, 0.05, -0.2), alpha(0.4, -0.1, 0.05);
  const double t0 = 0.7;
  const double h = 1e-3;
  const auto root_W = [&](double t) {
    const double s = t - t0;
    const HoseFrame f = TurningFrame(kW, centre, exit0, t);
    return Vec3(f.p_WH + f.R_WA * (d0 + u * s + 0.5 * alpha * s * s));
  };
  const HoseFrame root = RootFrame(TurningFrame(kW, centre, exit0, t0), d0, u, alpha);
  const Vec3 v = (root_W(t0 + h) - root_W(t0 - h)) / (2.0 * h);
  const Vec3 a = (root_W(t0 + h) - 2.0 * root_W(t0) + root_W(t0 - h)) / (h * h);
  // the second difference of positions of |p| ~ 3e3 m: four roundings of eps |p| over h^2, and
  // the truncation h^2/12 of the fourth derivative (w^4 |p| = 0.02 m/s^4: 2e-9 m/s^2)
  const double scale = root.p_WH.norm();
  const double kAcceleration = 4.0 * std::numeric_limits<double>::epsilon() * scale / (h * h) +
                               h * h / 12.0 * std::pow(kW, 4) * scale;  // [m/s^2]
  const double kVelocity = 2.0 * std::numeric_limits<double>::epsilon() * scale / (2.0 * h) +
                           h * h / 6.0 * std::pow(kW, 3) * scale;  // [m/s]
  std::printf(
      "[measured] root frame against differences: velocity %.2e m/s (bound %.2e), "
      "acceleration %.2e m/s^2 (bound %.2e)\n",
      (root.v_WH - v).norm(), kVelocity, (root.a_WH - a).norm(), kAcceleration);
  EXPECT_NEAR((root.p_WH - root_W(t0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((root.v_WH - v).norm(), 0.0, kVelocity);
  EXPECT_NEAR((root.a_WH - a).norm(), 0.0, kAcceleration);
  EXPECT_EQ(root.root_offset_A, d0);
  EXPECT_EQ(root.R_WA, TurningFrame(kW, centre, exit0, t0).R_WA);  // the axes stay A's
}

TEST(HoseEnvironment, TheAirFromTheRootIsTheAirAtThoseExitPointsLessTheRootsMotion) {
  // the configured flow field (wake, slipstreams: the air varies along the hose): the air at
  // p_A from a root at d moving at u relative to A equals the air at p_A + d from the exit less u
  const HoseEnvironment env(test::TestSimParams().environment);
  const SimInputs in = SteadyFlightInputs(FlightCondition{});
  const EnvironmentState state = env.MakeState();
  const HoseFrame exit_frame = env.Frame(in.tanker, state);
  const Vec3 d(-1.4, 0.02, -0.25), u(-1.0, 0.01, -0.18);
  const HoseFrame root = RootFrame(exit_frame, d, u, Vec3::Zero());
  const std::array<Vec3, 3> p_A = {Vec3(-5.0, 0.1, 1.0), Vec3(-15.0, 0.4, 4.0),
                                   Vec3(-27.0, 0.7, 9.5)};
  std::array<Vec3, 3> at_exit_A{};
  for (std::size_t i = 0; i < p_A.size(); ++i) at_exit_A[i] = p_A[i] + d;
  std::array<Vec3, 3> air_root{}, air_exit{};
  EnvironmentWorkspace workspace;
  ASSERT_TRUE(env.Air(in, root, state, workspace, p_A, air_root));
  ASSERT_TRUE(env.Air(in, exit_frame, state, workspace, at_exit_A, air_exit));
  constexpr double kAir = 1e-12;  // [m/s] rounding of ~110 m/s
  for (std::size_t i = 0; i < p_A.size(); ++i) {
    EXPECT_NEAR((air_root[i] - (air_exit[i] - u)).norm(), 0.0, kAir) << i;
  }
  // and the points are where the flow varies: the same points from the exit see other air
  std::array<Vec3, 3> air_unmoved{};
  ASSERT_TRUE(env.Air(in, exit_frame, state, workspace, p_A, air_unmoved));
  EXPECT_GT((air_unmoved[2] - air_exit[2]).norm(), 1e-6);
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
