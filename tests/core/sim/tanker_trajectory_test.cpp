#include "core/sim/tanker_trajectory.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/units.hpp"
#include "core/sim/scenario.hpp"
#include "tests/support/alloc_counter.hpp"

namespace aar {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Euler angles (roll, pitch, yaw) of R = R_z(yaw) R_y(pitch) R_x(roll) [rad].
Vec3 EulerOf(const Quat& q) {
  const Mat3 r = q.toRotationMatrix();
  return {std::atan2(r(2, 1), r(2, 2)), -std::asin(r(2, 0)), std::atan2(r(1, 0), r(0, 0))};
}

/// A trajectory from `rows` (time, then the six channels) and its fit.
TankerTrajectory Table(const std::vector<std::array<double, 7>>& rows) {
  TankerTrajectory tr;
  for (const auto& r : rows) {
    tr.time_s.push_back(r[0]);
    tr.value.push_back({r[1], r[2], r[3], r[4], r[5], r[6]});
  }
  FitTrajectory(tr);
  return tr;
}

TEST(TankerTrajectory, ACubicOnUnevenKnotsIsReproducedExactly) {
  // the not-a-knot spline of a cubic is that cubic (its third derivative is continuous
  // everywhere), whatever the knot spacing; a natural spline would bend it at the ends
  auto f = [](double t) { return 2.0 - 3.0 * t + 0.5 * t * t - 0.125 * t * t * t; };
  auto df = [](double t) { return -3.0 + t - 0.375 * t * t; };
  auto ddf = [](double t) { return 1.0 - 0.75 * t; };
  std::vector<std::array<double, 7>> rows;
  for (double t : {0.0, 0.3, 0.4, 1.1, 1.15, 2.0, 3.5}) {
    rows.push_back({t, f(t), -f(t), 2.0 * f(t), 0.1 * f(t), 0.0, 0.0});
  }
  const TankerTrajectory tr = Table(rows);
  ASSERT_EQ(tr.second.size(), rows.size());
  // the 7 x 7 elimination rounds at ~1e-15 of the values (|f| <= 5 over [0, 3.5])
  constexpr double kTol = 1e-12;
  TrajectoryRow y{}, dy{}, ddy{};
  for (double t = 0.0; t <= 3.5; t += 0.0173) {
    SampleTrajectory(tr, t, y, dy, ddy);
    EXPECT_NEAR(y[kTrajectoryNorth], f(t), kTol) << t;
    EXPECT_NEAR(dy[kTrajectoryEast], -df(t), kTol) << t;
    EXPECT_NEAR(ddy[kTrajectoryDown], 2.0 * ddf(t), kTol) << t;
    EXPECT_NEAR(ddy[kTrajectoryRoll], 0.1 * ddf(t), kTol) << t;
  }
}

TEST(TankerTrajectory, RateAndAccelerationAreContinuousAtEveryKnot) {
  // rough data (no smooth function behind them): the spline still joins C2 at each knot
  std::vector<std::array<double, 7>> rows;
  for (int i = 0; i < 12; ++i) {
    const double t = 0.1 * i + 0.03 * (i % 3);
    const double v = (i * 7919 % 13) * 0.1;
    rows.push_back({t, v, 0.0, -v, 0.0, 0.0, 0.0});
  }
  const TankerTrajectory tr = Table(rows);
  // from each side at +-d: the rate moves by |s''| d, the acceleration by |s'''| d; with
  // |s''| < 1e4 m/s^2 and |s'''| < 1e6 m/s^3 here, d = 1e-9 s keeps both below 1e-3
  constexpr double kD = 1e-9;
  constexpr double kTol = 1e-3;
  TrajectoryRow y0{}, d0{}, a0{}, y1{}, d1{}, a1{};
  for (std::size_t i = 1; i + 1 < rows.size(); ++i) {
    SampleTrajectory(tr, tr.time_s[i] - kD, y0, d0, a0);
    SampleTrajectory(tr, tr.time_s[i] + kD, y1, d1, a1);
    EXPECT_NEAR(y0[kTrajectoryNorth], rows[i][1], kTol) << i;
    EXPECT_NEAR(d0[kTrajectoryNorth], d1[kTrajectoryNorth], kTol) << i;
    EXPECT_NEAR(a0[kTrajectoryNorth], a1[kTrajectoryNorth], kTol) << i;
    EXPECT_NEAR(a0[kTrajectoryDown], a1[kTrajectoryDown], kTol) << i;
  }
}

TEST(TankerTrajectory, BeyondTheEndsTheChannelsGoOnAtTheirEndRates) {
  std::vector<std::array<double, 7>> rows;
  for (int i = 0; i <= 5; ++i) {
    const double t = 0.5 * i;
    rows.push_back({t, 100.0 * t + t * t, 0.0, -1000.0, 0.0, 0.0, 0.2 * t});
  }
  const TankerTrajectory tr = Table(rows);
  TrajectoryRow y{}, dy{}, ddy{}, ye{}, dye{}, ddye{};
  SampleTrajectory(tr, tr.span_s(), ye, dye, ddye);
  SampleTrajectory(tr, tr.span_s() + 2.0, y, dy, ddy);
  constexpr double kTol = 1e-9;  // |values| <= 260, rounding ~1e-13
  EXPECT_NEAR(dye[kTrajectoryNorth], 100.0 + 2.0 * tr.span_s(), kTol);  // a quadratic: exact
  EXPECT_NEAR(y[kTrajectoryNorth], ye[kTrajectoryNorth] + 2.0 * dye[kTrajectoryNorth], kTol);
  EXPECT_EQ(dy[kTrajectoryNorth], dye[kTrajectoryNorth]);
  EXPECT_EQ(ddy[kTrajectoryNorth], 0.0);
  SampleTrajectory(tr, -1.0, y, dy, ddy);
  EXPECT_NEAR(y[kTrajectoryNorth], -100.0, kTol);
  EXPECT_NEAR(y[kTrajectoryYaw], -0.2, kTol);
}

TEST(TankerTrajectory, TheAngularVelocityIsTheDerivativeOfTheAttitude) {
  // roll, pitch and yaw as cubics (reproduced exactly): w from the Euler rates against the
  // rotation's own derivative, 2 q_dot q^-1 by central differences of step d, whose error is
  // d^2/6 |q'''| ~ 1e-10 rad/s at d = 1e-4 s and |w| < 1 rad/s; w_dot likewise from w
  auto roll = [](double t) { return 0.3 * t - 0.1 * t * t; };
  auto pitch = [](double t) { return 0.05 + 0.02 * t * t * t; };
  auto yaw = [](double t) { return 3.0 - 0.4 * t + 0.2 * t * t; };
  std::vector<std::array<double, 7>> rows;
  for (int i = 0; i <= 10; ++i) {
    const double t = 0.2 * i;
    rows.push_back({t, 0.0, 0.0, 0.0, roll(t), pitch(t), yaw(t)});
  }
  const TankerTrajectory tr = Table(rows);
  constexpr double kD = 1e-4;
  constexpr double kTol = 1e-7;  // differences: d^2 terms ~1e-9, rounding eps / d ~ 1e-12
  for (double t : {0.13, 0.77, 1.41, 1.9}) {
    const TrajectoryPose p = TrajectoryPoseAt(tr, t);
    const Vec3 euler = EulerOf(p.q_WT);
    EXPECT_NEAR(euler.x(), roll(t), 1e-12);
    EXPECT_NEAR(euler.y(), pitch(t), 1e-12);
    EXPECT_NEAR(std::remainder(euler.z() - yaw(t), 2.0 * std::numbers::pi), 0.0, 1e-12);
    const Quat q_plus = TrajectoryPoseAt(tr, t + kD).q_WT;
    const Quat q_minus = TrajectoryPoseAt(tr, t - kD).q_WT;
    // the rotation from t - d to t + d, in W: about w by |w| 2d
    const Eigen::AngleAxisd turn(q_plus * q_minus.conjugate());
    const Vec3 w_numeric = turn.axis() * turn.angle() / (2.0 * kD);
    EXPECT_NEAR((p.w_W - w_numeric).norm(), 0.0, kTol) << t;
    const Vec3 w_dot_numeric =
        (TrajectoryPoseAt(tr, t + kD).w_W - TrajectoryPoseAt(tr, t - kD).w_W) / (2.0 * kD);
    EXPECT_NEAR((p.w_dot_W - w_dot_numeric).norm(), 0.0, kTol) << t;
  }
}

TEST(TankerTrajectory, AHeaveSampledAt100HzGivesTheSegmentsMotionWithinTheSplineBound) {
  // the `heave` segment's own motion (0.25 m at 1 Hz, 3 cycles, one-cycle ramps, between two
  // straight seconds) sampled at h = 0.01 s, read between the samples
  Scenario sc;
  sc.duration_s = 5.0;
  sc.tanker_heading_rad = 30.0 * kDegToRad;
  sc.tanker_airspeed_mps = 110.0;
  TankerSegment straight;
  straight.duration_s = 1.0;
  TankerSegment heave;
  heave.kind = TankerSegment::Kind::kHeave;
  heave.duration_s = 3.0;
  heave.amplitude_m = 0.25;
  heave.frequency_hz = 1.0;
  heave.cycles = 3;
  sc.segments = {straight, heave, straight};
  PrepareScenario(sc);
  const ScenarioGeometry geometry;
  constexpr double kH = 0.01;
  TankerTrajectory tr;
  for (int k = 0; k <= 500; ++k) {
    const AircraftKinematics tk = ScenarioInputsAt(sc, geometry, k * kH).tanker;
    const Vec3 e = EulerOf(tk.q_WB);
    tr.time_s.push_back(k * kH);
    tr.value.push_back({tk.p_WB.x(), tk.p_WB.y(), tk.p_WB.z(), e.x(), e.y(), e.z()});
  }
  FitTrajectory(tr);
  // M4 = max |h''''| of h = A e(t) sin(w t), e = (1 - cos(k t)) / 2 over the ramps (k = pi f /
  // ramp_cycles): Leibniz with |e| <= 1, |e^(j)| <= k^j / 2, |sin^(j)| <= w^j gives
  // A (w^4 + 2 k w^3 + 3 k^2 w^2 + 2 k^3 w + k^4 / 2) = 3.03 A w^4 = 1181 m/s^4; north and east
  // are straight (M4 = 0). Hall-Meyer: 1.6e-7 m, 4.9e-5 m/s, 0.044 m/s^2 on the down channel
  const double w = 2.0 * std::numbers::pi * heave.frequency_hz;
  const double k = std::numbers::pi * heave.frequency_hz / heave.ramp_cycles;
  const double m4 =
      heave.amplitude_m * (std::pow(w, 4) + 2.0 * k * std::pow(w, 3) + 3.0 * k * k * w * w +
                           2.0 * std::pow(k, 3) * w + 0.5 * std::pow(k, 4));
  // rounding of positions up to |p| ~ 3100 m (the altitude): eps |p| in the values, amplified
  // by 1/h in the rates and 6/h^2 in the accelerations (the spline's right-hand side)
  const double round = 16.0 * kEps * 3100.0;
  const double tol_p = kSplineValueErrorFactor * std::pow(kH, 4) * m4 + round;
  const double tol_v = kSplineRateErrorFactor * std::pow(kH, 3) * m4 + round / kH;
  const double tol_a = kSplineAccelerationErrorFactor * kH * kH * m4 + 6.0 * round / (kH * kH);
  double worst_a = 0.0;
  for (double t = 0.0037; t < 5.0; t += 0.0071) {
    const AircraftKinematics tk = ScenarioInputsAt(sc, geometry, t).tanker;
    const TrajectoryPose p = TrajectoryPoseAt(tr, t);
    EXPECT_LE((p.p_W - tk.p_WB).cwiseAbs().maxCoeff(), tol_p) << t;
    EXPECT_LE((p.v_W - tk.v_WB).cwiseAbs().maxCoeff(), tol_v) << t;
    EXPECT_LE((p.a_W - tk.a_WB).cwiseAbs().maxCoeff(), tol_a) << t;
    EXPECT_LE(p.w_W.norm(), 1e-10) << t;  // constant angles (to rounding): no rotation
    worst_a = std::max(worst_a, (p.a_W - tk.a_WB).norm());
  }
  RecordProperty("worst_acceleration_error_mps2", std::to_string(worst_a));
  std::printf(
      "[measured] heave 0.25 m at 1 Hz sampled at 100 Hz: worst |a| error %.3g m/s^2, "
      "bound %.3g m/s^2\n",
      worst_a, tol_a);
}

TEST(TankerTrajectory, EvaluationAllocatesNothing) {
  std::vector<std::array<double, 7>> rows;
  for (int i = 0; i < 100; ++i) rows.push_back({0.01 * i, 1.1 * i, 0.0, -3000.0, 0.0, 0.05, 0.0});
  const TankerTrajectory tr = Table(rows);
  test::AllocationCounter counter;
  double sum = 0.0;
  for (int i = -10; i < 110; ++i) sum += TrajectoryPoseAt(tr, 0.0101 * i).p_W.x();
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(sum, 0.0);
}

TEST(TankerTrajectory, ATableThatCannotBeFittedIsLeftUnfitted) {
  TankerTrajectory three =
      Table({{0.0, 0, 0, 0, 0, 0, 0}, {1.0, 0, 0, 0, 0, 0, 0}, {2.0, 0, 0, 0, 0, 0, 0}});
  EXPECT_TRUE(three.second.empty());
  TankerTrajectory repeated = Table({{0.0, 0, 0, 0, 0, 0, 0},
                                     {1.0, 0, 0, 0, 0, 0, 0},
                                     {1.0, 0, 0, 0, 0, 0, 0},
                                     {2.0, 0, 0, 0, 0, 0, 0}});
  EXPECT_TRUE(repeated.second.empty());
  TrajectoryRow y{}, dy{}, ddy{};
  y[0] = 5.0;
  SampleTrajectory(repeated, 0.5, y, dy, ddy);
  EXPECT_EQ(y[0], 0.0);
}

}  // namespace
}  // namespace aar
