#include "core/drogue/basket_body.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

namespace aar {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// Products and sums of a few O(1) unit-vector terms: 16 eps covers their rounding.
constexpr double kUnitRounding = 16.0 * kEps;

TEST(BasketBody, TheNormalIsAUnitVectorInTheVerticalPlaneOfTheAxis) {
  for (const Vec3& raw : {Vec3(-1.0, 0.0, 0.0), Vec3(-1.0, 0.2, 0.3), Vec3(0.3, -1.0, -0.4)}) {
    const Vec3 t = raw.normalized();
    const Vec3 n = NormalInVerticalPlane(t);
    EXPECT_NEAR(n.norm(), 1.0, kUnitRounding);
    EXPECT_NEAR(n.dot(t), 0.0, kUnitRounding);
    // in the plane of t and the vertical: normal to t x z
    EXPECT_NEAR(n.dot(t.cross(Vec3::UnitZ()).normalized()), 0.0, kUnitRounding);
    EXPECT_GT(n.z(), 0.0);  // the upward side
  }
  // a vertical axis has no vertical plane: the normal is still unit and normal to it
  const Vec3 n = NormalInVerticalPlane(Vec3::UnitZ());
  EXPECT_NEAR(n.norm(), 1.0, kUnitRounding);
  EXPECT_NEAR(n.dot(Vec3::UnitZ()), 0.0, kUnitRounding);
}

TEST(BasketBody, FrameAccelerationHasTheCentripetalCoriolisAndEulerTermsOfRigidMotion) {
  // a point at radius R on x of a frame turning at w about z: centripetal -w^2 R x; moving at
  // v along y: Coriolis 2 w x v = -2 w v x; an angular acceleration dw about z: dw R y
  constexpr double kR_m = 2.5;
  constexpr double kW = 0.3;
  constexpr double kV = 1.7;
  constexpr double kDw = 0.05;
  const Vec3 a_O(0.1, -0.2, 9.8);
  const Vec3 a = FrameAcceleration(a_O, kW * Vec3::UnitZ(), kDw * Vec3::UnitZ(),
                                   kR_m * Vec3::UnitX(), kV * Vec3::UnitY());
  const Vec3 expected = a_O + Vec3(-kW * kW * kR_m - 2.0 * kW * kV, kDw * kR_m, 0.0);
  EXPECT_NEAR((a - expected).norm(), 0.0, kUnitRounding * 10.0);
}

TEST(BasketBody, RotationByAVectorTurnsByItsLengthAboutItsDirection) {
  const Vec3 y = RotateByVector(0.5 * std::numbers::pi * Vec3::UnitZ(), Vec3::UnitX());
  EXPECT_NEAR((y - Vec3::UnitY()).norm(), 0.0, kUnitRounding);
  const Vec3 v(0.3, -2.0, 1.1);
  EXPECT_EQ(RotateByVector(Vec3::Zero(), v), v);  // no rotation: the very same vector
  const Vec3 phi(0.2, -0.7, 0.4);
  const Vec3 w = RotateByVector(phi, v);
  EXPECT_NEAR(w.norm(), v.norm(), kUnitRounding * v.norm());
  EXPECT_NEAR(w.dot(phi), v.dot(phi), kUnitRounding * v.norm() * phi.norm());  // axis kept
}

TEST(BasketBody, TheBasketAxesAreARightHandedOrthonormalFrameLedByTheAxis) {
  const Vec3 axis = Vec3(-1.0, 0.1, 0.25).normalized();
  const Mat3 R_AD = BasketAxesA(axis);
  EXPECT_NEAR((R_AD.transpose() * R_AD - Mat3::Identity()).norm(), 0.0, kUnitRounding);
  EXPECT_NEAR(R_AD.determinant(), 1.0, kUnitRounding);
  EXPECT_EQ(R_AD.col(0), axis);
  EXPECT_EQ(R_AD.col(2), NormalInVerticalPlane(axis));
}

TEST(BasketBody, TheInertiaInAKeepsThePrincipalMomentsAndTheAxisAsAPrincipalDirection) {
  const Vec3 principal_kg_m2(1.8, 1.2, 1.3);
  const Vec3 axis = Vec3(-1.0, -0.2, 0.15).normalized();
  const Mat3 I_A = BasketInertiaA(principal_kg_m2, axis);
  const double scale = principal_kg_m2.maxCoeff();
  EXPECT_NEAR((I_A - I_A.transpose()).norm(), 0.0, kUnitRounding * scale);
  EXPECT_NEAR(I_A.trace(), principal_kg_m2.sum(), kUnitRounding * scale);
  EXPECT_NEAR((I_A * axis - principal_kg_m2.x() * axis).norm(), 0.0, kUnitRounding * scale);
}

TEST(BasketBody, TheCanopyLoadsDependOnTheRelativeWindAtTheCanopyOnly) {
  // eq. (3) sees only v = u - w_A x p_c - x0_dot - omega x (-l_c x_D): moving the basket, turning
  // the frame or turning the basket is the same as the equivalent change of the air
  const DrogueAeroParams params;
  constexpr double kCanopyOffset_m = 0.4;
  constexpr double kDensity = 0.9;
  const Vec3 air(-105.0, 1.5, 3.0);
  BasketKinematics moving;
  moving.x0 = Vec3(-22.0, 0.5, 6.0);
  moving.x0_dot = Vec3(0.4, -0.3, 1.2);
  moving.axis_D = Vec3(-1.0, 0.02, -0.05).normalized();
  moving.omega_D = Vec3(0.1, -0.4, 0.3);
  const Vec3 w_A(0.0, 0.01, 0.05);
  const Vec3 arm = -kCanopyOffset_m * moving.axis_D;
  const Vec3 equivalent_air =
      air - w_A.cross(moving.x0 + arm) - moving.x0_dot - moving.omega_D.cross(arm);
  BasketKinematics still = moving;
  still.x0_dot.setZero();
  still.omega_D.setZero();
  const DrogueAeroLoads a = BasketCanopyAero(params, kCanopyOffset_m, kDensity, air, w_A, moving);
  const DrogueAeroLoads b =
      BasketCanopyAero(params, kCanopyOffset_m, kDensity, equivalent_air, Vec3::Zero(), still);
  // the two relative winds differ by the rounding of four sums of O(100 m/s) terms
  const double force_scale_N = a.force.norm();
  EXPECT_NEAR((a.force - b.force).norm(), 0.0, 1e3 * kEps * force_scale_N);
  EXPECT_NEAR((a.moment_x0 - b.moment_x0).norm(), 0.0, 1e3 * kEps * force_scale_N);
  EXPECT_GT(a.drag, 0.0);
}

}  // namespace
}  // namespace aar
