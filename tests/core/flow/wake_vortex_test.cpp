#include "core/flow/wake_vortex.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "core/common/units.hpp"

namespace aar {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = std::numbers::pi;
// formula against formula: a handful of roundings in each [-]
constexpr double kFormulaRelTol = 16.0 * kEps;

const Vec3 kAft = -Vec3::UnitX();  // x_A in T for level flight at alpha = beta = 0
const Vec3 kDown = Vec3::UnitZ();  // z_A in T

/// A single right-hand vortex: the left one is 1e7 m away, so its velocity near the right one
/// is below Gamma / (2 pi 1e7) relative to Gamma / (2 pi r) times r / 1e7.
WakeVortexParams SingleVortex(VortexCoreModel model) {
  WakeVortexParams p;
  p.core_model = model;
  p.circulation = 186.0;
  p.vortex_spacing = 2.0e7;
  p.airspeed = 110.0;
  p.core_radius0 = 0.5;
  return p;
}

TEST(WakeVortexProfile, BurnhamHallockMatchesItsFormula) {
  const double gamma = 200.0, rc = 0.7;
  for (const double r : {0.0, 0.1, 0.7, 2.0, 15.0}) {
    const double expected = gamma / (2.0 * kPi) * r / (r * r + rc * rc);
    EXPECT_NEAR(VortexTangentialVelocity(VortexCoreModel::kBurnhamHallock, gamma, r, rc), expected,
                kFormulaRelTol * std::abs(expected));
  }
}

TEST(WakeVortexProfile, LambOseenMatchesItsFormula) {
  const double gamma = 200.0, rc = 0.7;
  for (const double r : {0.05, 0.7, 2.0, 15.0}) {
    const double expected =
        gamma / (2.0 * kPi * r) * (1.0 - std::exp(-1.25643 * r * r / (rc * rc)));
    // the reference's 1 - exp(-x) loses digits as x -> 0: rounding grows like 1/x
    const double x = 1.25643 * r * r / (rc * rc);
    EXPECT_NEAR(VortexTangentialVelocity(VortexCoreModel::kLambOseen, gamma, r, rc), expected,
                kFormulaRelTol * (1.0 + 1.0 / x) * std::abs(expected));
  }
  EXPECT_EQ(VortexTangentialVelocity(VortexCoreModel::kLambOseen, gamma, 0.0, rc), 0.0);
}

TEST(WakeVortexProfile, BothPeakAtTheCoreRadius) {
  // 1.25643 is the root of 1 + 2k = e^k to the 6 digits given: residual below 1e-5 [-]
  constexpr double kConstantTol = 1e-5;
  EXPECT_NEAR(1.0 + 2.0 * kLambOseenCoreConstant, std::exp(kLambOseenCoreConstant), kConstantTol);
  const double rc = 0.5, gamma = 100.0, step = 1e-3 * rc;
  for (const auto model : {VortexCoreModel::kBurnhamHallock, VortexCoreModel::kLambOseen}) {
    const double peak = VortexTangentialVelocity(model, gamma, rc, rc);
    EXPECT_GT(peak, VortexTangentialVelocity(model, gamma, rc - step, rc));
    EXPECT_GT(peak, VortexTangentialVelocity(model, gamma, rc + step, rc));
  }
}

TEST(WakeVortexProfile, DecaysAsOneOverRadiusOutsideTheCore) {
  const double gamma = 186.0, rc = 0.5;
  for (const double r : {5.0, 10.0, 20.0, 40.0}) {
    const double free = gamma / (2.0 * kPi * r);
    // Burnham-Hallock: r v 2 pi / Gamma = 1 / (1 + rc^2 / r^2): deviation below rc^2 / r^2
    const double bh = VortexTangentialVelocity(VortexCoreModel::kBurnhamHallock, gamma, r, rc);
    EXPECT_NEAR(bh / free, 1.0, rc * rc / (r * r));
    EXPECT_LT(bh, free);
    // Lamb-Oseen: deviation exp(-k r^2 / rc^2), below 1e-40 here; rounding dominates
    const double lo = VortexTangentialVelocity(VortexCoreModel::kLambOseen, gamma, r, rc);
    EXPECT_NEAR(lo / free, 1.0, kFormulaRelTol);
  }
}

TEST(WakeVortexParams, CirculationFromWeightAndFromLiftCoefficient) {
  WakeVortexSpec c;
  c.tanker_mass = 60000.0;
  c.wing_span = 40.41;
  c.mean_chord = 4.01;
  const double rho = 0.9046, V = 110.0;
  const WakeVortexParams p = MakeWakeVortexParams(c, rho, V);
  const double b0 = std::numbers::pi / 4.0 * 40.41;
  EXPECT_NEAR(p.vortex_spacing, b0, kFormulaRelTol * b0);
  const double gamma = 60000.0 * kStandardGravity / (rho * V * b0);
  EXPECT_NEAR(p.circulation, gamma, kFormulaRelTol * gamma);
  EXPECT_NEAR(p.descent_rate, gamma / (2.0 * kPi * b0), kFormulaRelTol * p.descent_rate);

  c.lift_coefficient = 0.6;
  c.descent = VortexDescentModel::kFixed;
  c.descent_rate = -0.3;  // upward
  const WakeVortexParams q = MakeWakeVortexParams(c, rho, V);
  const double lift = 0.5 * rho * V * V * 40.41 * 4.01 * 0.6;
  EXPECT_NEAR(q.circulation, lift / (rho * V * b0), kFormulaRelTol * q.circulation);
  EXPECT_EQ(q.descent_rate, -0.3);
  c.descent_rate = 0.0;
  EXPECT_EQ(MakeWakeVortexParams(c, rho, V).descent_rate, 0.0);
}

TEST(WakeVortexParams, CoreGrowsWithWakeAge) {
  WakeVortexParams p = SingleVortex(VortexCoreModel::kLambOseen);
  p.eddy_viscosity = 0.04;
  const double t = 3.0;
  const double expected = std::sqrt(0.25 + 4.0 * 1.25643 * 0.04 * t);
  EXPECT_NEAR(VortexCoreRadius(p, t), expected, kFormulaRelTol * expected);
  EXPECT_EQ(VortexCoreRadius(p, 0.0), 0.5);
  EXPECT_EQ(VortexCoreRadius(p, -1.0), 0.5);
}

TEST(WakeVortexField, CirculationRecoveredByALineIntegral) {
  for (const auto model : {VortexCoreModel::kBurnhamHallock, VortexCoreModel::kLambOseen}) {
    SCOPED_TRACE(static_cast<int>(model));
    WakeVortexParams p;
    p.core_model = model;
    p.circulation = 186.0;
    p.vortex_spacing = 31.7;
    p.airspeed = 110.0;
    p.core_radius0 = 0.5;
    // far aft: end factor 1 - O(h^2 / d^2) = 1 - 1e-9 for h = 5 m at d = 1e5 m
    const double d = 1.0e5;
    const Vec3 centre = WakeVortexCentre(p, 1.0, d, kAft, kDown);
    const double radius = 5.0;
    // trapezoidal rule on a periodic smooth integrand: exponentially accurate in M
    constexpr int kM = 720;
    double circulation = 0.0;
    for (int k = 0; k < kM; ++k) {
      const double th = 2.0 * kPi * k / kM;
      // the circle in the (y, z) plane, counter-clockwise about +x_A = -x_T
      const Vec3 e_r(0.0, std::cos(th), -std::sin(th));
      const Vec3 tangent = kAft.cross(e_r);
      const Vec3 v = WakeVortexVelocity(p, centre + radius * e_r, kAft, kDown);
      circulation += v.dot(tangent) * radius * 2.0 * kPi / kM;
    }
    const double core_factor =
        VortexTangentialVelocity(model, 1.0, radius, 0.5) * 2.0 * kPi * radius;
    // the left vortex's vorticity inside the circle: Burnham-Hallock's algebraic tail
    // Gamma rc^2 R^2 / (b0 - R)^4 = 1.2e-5 Gamma; Lamb-Oseen's Gaussian tail is nil
    constexpr double kOtherVortexRelTol = 2e-5;
    EXPECT_NEAR(circulation, 186.0 * core_factor, kOtherVortexRelTol * 186.0);
  }
}

TEST(WakeVortexField, DownwashBetweenTheVorticesFarAftForASmallCore) {
  WakeVortexParams p;
  p.circulation = 186.0;
  p.vortex_spacing = 31.7;
  p.airspeed = 110.0;
  p.core_radius0 = 1e-3;
  p.descent_rate = 0.9;
  const double d = 1.0e5;
  const Vec3 mid =
      0.5 * (WakeVortexCentre(p, 1.0, d, kAft, kDown) + WakeVortexCentre(p, -1.0, d, kAft, kDown));
  const Vec3 v = WakeVortexVelocity(p, mid, kAft, kDown);
  const double expected = 2.0 * p.circulation / (kPi * p.vortex_spacing);
  // core factor 1 - rc^2/(b0/2)^2 = 1 - 4e-9, end factor 1 - (b0/2)^2/(4 d^2) = 1 - 6e-9
  constexpr double kSmallCoreFarAftRelTol = 2e-8;
  EXPECT_NEAR(v.z(), expected, kSmallCoreFarAftRelTol * expected);  // down
  EXPECT_NEAR(v.y(), 0.0, kSmallCoreFarAftRelTol * expected);
  EXPECT_EQ(v.x(), 0.0);
}

TEST(WakeVortexField, UpwashOutboardAndHalfStrengthAtTheWing) {
  WakeVortexParams p = SingleVortex(VortexCoreModel::kBurnhamHallock);
  p.vortex_spacing = 31.7;
  const Vec3 tip(p.origin_x, 15.85, p.origin_z);
  const double d = 1.0e5;
  EXPECT_LT(WakeVortexVelocity(p, tip + d * kAft + Vec3(0.0, 3.0, 0.0), kAft, kDown).z(), 0.0);
  EXPECT_GT(WakeVortexVelocity(p, tip + d * kAft - Vec3(0.0, 3.0, 0.0), kAft, kDown).z(), 0.0);
  // semi-infinite line: at its start half the far-aft value; far ahead nothing
  WakeVortexParams single = SingleVortex(VortexCoreModel::kBurnhamHallock);
  const Vec3 o(0.0, 1.0e7, 0.0);
  const Vec3 at_start = WakeVortexVelocity(single, o + Vec3(0.0, 0.0, 4.0), kAft, kDown);
  const Vec3 far = WakeVortexVelocity(single, o + d * kAft + Vec3(0.0, 0.0, 4.0), kAft, kDown);
  // the left line 2e7 m away adds below Gamma/(2 pi 2e7) = 1.5e-6 m/s, i.e. 1e-6 of far
  constexpr double kOtherLineRelTol = 1e-5;
  EXPECT_NEAR(at_start.norm(), 0.5 * far.norm(), kOtherLineRelTol * far.norm());
  const Vec3 ahead =
      WakeVortexVelocity(single, o - 1.0e4 * kAft + Vec3(0.0, 0.0, 4.0), kAft, kDown);
  // ahead by 1e4 m at h = 4 m: end factor (1 - d/sqrt(d^2+h^2))/2 = h^2/(4 d^2) = 4e-8
  EXPECT_LT(ahead.norm(), 1e-7 * far.norm() + 1.6e-6);
}

TEST(WakeVortexField, InducedVelocityFallsAsOneOverDistanceFromOneLine) {
  const WakeVortexParams p = SingleVortex(VortexCoreModel::kLambOseen);
  const double d = 1.0e5;
  const Vec3 centre = WakeVortexCentre(p, 1.0, d, kAft, kDown);
  const double v5 = WakeVortexVelocity(p, centre + Vec3(0.0, 0.0, 5.0), kAft, kDown).norm();
  for (const double r : {10.0, 20.0, 40.0}) {
    const double v = WakeVortexVelocity(p, centre + Vec3(0.0, 0.0, r), kAft, kDown).norm();
    // end factor differs by (r^2 - 25)/(4 d^2) < 1e-7; the far line adds < 1e-6 relative
    constexpr double kOneOverRRelTol = 2e-6;
    EXPECT_NEAR(v * r, v5 * 5.0, kOneOverRRelTol * v5 * 5.0);
  }
}

TEST(WakeVortexField, LinesDescendAndTrailAlongTheFreeStream) {
  WakeVortexParams p = SingleVortex(VortexCoreModel::kBurnhamHallock);
  p.descent_rate = 0.9;
  // a tilted free stream: 3 deg angle of attack
  const double a = 3.0 * kDegToRad;
  const Vec3 x_A = -Vec3(std::cos(a), 0.0, std::sin(a));
  const Vec3 z_A = Vec3(-std::sin(a), 0.0, std::cos(a));
  const double d = 55.0;
  const Vec3 c = WakeVortexCentre(p, 1.0, d, x_A, z_A);
  const Vec3 o(p.origin_x, 1.0e7, p.origin_z);
  const Vec3 expected = o + d * x_A + 0.9 * (d / 110.0) * z_A;
  EXPECT_NEAR((c - expected).norm(), 0.0, kFormulaRelTol * d);
  // symmetric points about the centre see opposite cross-flow from this line
  const Vec3 up = WakeVortexVelocity(p, c - 2.0 * z_A, x_A, z_A);
  const Vec3 down = WakeVortexVelocity(p, c + 2.0 * z_A, x_A, z_A);
  // the far line adds the same 1.5e-6 m/s to both
  constexpr double kFarLineTol = 4e-6;
  EXPECT_NEAR((up + down).norm(), 0.0, kFarLineTol);
  EXPECT_GT(up.norm(), 1.0);
}

}  // namespace
}  // namespace aar
