#include "core/flow/slipstream.hpp"

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/errors.hpp"
#include "core/common/units.hpp"

namespace aar {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = std::numbers::pi;
// closed forms against closed forms: a few dozen roundings [-]
constexpr double kFormulaRelTol = 64.0 * kEps;
// midpoint rule over the tube with N = 20000 cells: the integrands end in a square root at the
// tube edge, error ~ h^1.5 = 3e-7 of the integral (checked by halving N)
constexpr double kQuadratureRelTol = 2e-6;
constexpr int kCells = 20000;

const double kRho = 0.9046;
const double kV = 110.0;

/// One C-130 propeller (the default configuration's values), at 3048 m and 110 m/s.
PropellerSlipstream C130Propeller() {
  PropellerSpec c;
  c.p_T_hub = Vec3(4.0, 9.9, 0.6);
  c.diameter = 4.11;
  c.hub_radius = 0.5;
  c.rotation = RotationSense::kClockwise;
  c.shaft_power = 2.5e6;
  c.propulsive_efficiency = 0.85;
  c.rotation_rate = 1020.0 * kRpmToRadPerS;
  return MakePropellerSlipstream(c, kRho, kV);
}

const FreeStreamAxes kLevel{};  // alpha = beta = 0, wings level

/// A point at station xi aft of the hub, radius r from the axis, angle th about x_A from y_A.
Vec3 At(const PropellerSlipstream& p, const FreeStreamAxes& a, double xi, double r, double th) {
  return SlipstreamCentreLine(p, a, xi) + r * (std::cos(th) * a.y_S_T + std::sin(th) * a.z_S_T);
}

/// Axial and tangential (about +x_A) components at (xi, r) on the y_A side.
void Components(const PropellerSlipstream& p, double xi, double r, double* u, double* v_theta) {
  const Vec3 v = PropellerSlipstreamVelocity(p, kLevel, At(p, kLevel, xi, r, 0.0));
  *u = v.dot(kLevel.x_S_T);
  *v_theta = v.dot(kLevel.z_S_T);  // e_theta = x_A x y_A = z_A at th = 0
}

TEST(Slipstream, MomentumTheoryOnTheDisk) {
  const PropellerSlipstream p = C130Propeller();
  const double area = kPi * p.radius * p.radius;
  EXPECT_NEAR(p.thrust, 0.85 * 2.5e6 / kV, kFormulaRelTol * p.thrust);
  EXPECT_NEAR(2.0 * kRho * area * p.v_i * (kV + p.v_i), p.thrust, kFormulaRelTol * p.thrust);
  EXPECT_NEAR(p.torque, 2.5e6 / (1020.0 * kRpmToRadPerS), kFormulaRelTol * p.torque);
  EXPECT_DOUBLE_EQ(SlipstreamMeanAxial(p, 0.0), p.v_i);
  EXPECT_DOUBLE_EQ(SlipstreamTubeRadius(p, 0.0), p.radius);
}

TEST(Slipstream, MeanOfTheRadialDistributionIsTheMomentumTheoryValue) {
  const PropellerSlipstream p = C130Propeller();
  // the shape's area mean
  double mean_g = 0.0;
  for (int k = 0; k < kCells; ++k) {
    const double eta = (k + 0.5) / kCells;
    mean_g += SlipstreamProfile(p, eta) * 2.0 * eta / kCells;
  }
  EXPECT_NEAR(mean_g, 1.0, kQuadratureRelTol);
  // the computed field over the disk
  double mean_u = 0.0;
  for (int k = 0; k < kCells; ++k) {
    const double r = (k + 0.5) / kCells * p.radius;
    double u = 0.0, w = 0.0;
    Components(p, 0.0, r, &u, &w);
    mean_u += u * 2.0 * r * p.radius / kCells / (p.radius * p.radius);
  }
  EXPECT_NEAR(mean_u, p.v_i, kQuadratureRelTol * p.v_i);
  std::printf("v_i = %.4f m/s, field mean over the disk %.4f m/s, far wake %.4f m/s\n", p.v_i,
              mean_u, p.u_wake);
}

/// Mass, momentum and angular-momentum fluxes through the cross-section at `xi`.
void Fluxes(const PropellerSlipstream& p, double xi, double* mass, double* momentum,
            double* angular) {
  const double r_t = SlipstreamTubeRadius(p, xi);
  *mass = *momentum = *angular = 0.0;
  for (int k = 0; k < kCells; ++k) {
    const double r = (k + 0.5) / kCells * r_t;
    const double dA = 2.0 * kPi * r * r_t / kCells;
    double u = 0.0, v_theta = 0.0;
    Components(p, xi, r, &u, &v_theta);
    *mass += kRho * (kV + u) * dA;
    *momentum += kRho * (kV + u) * u * dA;
    *angular += kRho * (kV + u) * r * v_theta * dA;
  }
}

TEST(Slipstream, FarWakeFluxesReturnTheThrustAndTheTorque) {
  const PropellerSlipstream p = C130Propeller();
  // 1000 R aft: the development law's residual (1 - sigma) = R^2/(2 xi^2) = 5e-7 [-]
  const double xi = 1000.0 * p.radius;
  double mass = 0.0, momentum = 0.0, angular = 0.0;
  Fluxes(p, xi, &mass, &momentum, &angular);
  constexpr double kFarWakeRelTol = kQuadratureRelTol + 1e-6;
  const double area = kPi * p.radius * p.radius;
  EXPECT_NEAR(mass, kRho * area * (kV + p.v_i), kFarWakeRelTol * mass);
  EXPECT_NEAR(momentum, p.thrust, kFarWakeRelTol * p.thrust);
  // clockwise seen from behind: the swirl turns about +x_T = -x_A
  EXPECT_NEAR(-angular, p.torque, kFarWakeRelTol * p.torque);
  std::printf("thrust %.2f N from the far-wake momentum flux %.2f N; torque %.2f N m from %.2f\n",
              p.thrust, momentum, p.torque, -angular);
}

TEST(Slipstream, ContractionToTheMomentumTheoryRadius) {
  const PropellerSlipstream p = C130Propeller();
  const double classical = p.radius * std::sqrt((kV + p.v_i) / (kV + 2.0 * p.v_i));
  // the shaped profile changes the far-wake mean from 2 v_i by (G2 - 1) (2 v_i)^2 / (V + 2 v_i)
  // and the radius by half that over (V + 2 v_i): bound (G2 - 1) (2 v_i / (V + 2 v_i))^2
  const double s = 2.0 * p.v_i / (kV + 2.0 * p.v_i);
  const double bound = (p.profile_g2 - 1.0) * s * s;
  EXPECT_NEAR(p.wake_radius / classical, 1.0, bound);
  EXPECT_NEAR(p.u_wake / (2.0 * p.v_i), 1.0, 2.0 * bound / s);
  EXPECT_NEAR(SlipstreamTubeRadius(p, 1.0e6 * p.radius), p.wake_radius, 1e-9 * p.wake_radius);
  // smooth, monotone development from the disk
  double previous = SlipstreamTubeRadius(p, -10.0 * p.radius);
  for (double xi = -10.0 * p.radius; xi <= 20.0 * p.radius; xi += 0.05 * p.radius) {
    const double r = SlipstreamTubeRadius(p, xi);
    EXPECT_LE(r, previous);
    previous = r;
  }
  std::printf("r_w = %.5f m, classical R sqrt((V+v_i)/(V+2v_i)) = %.5f m (G2 = %.4f)\n",
              p.wake_radius, classical, p.profile_g2);
}

TEST(Slipstream, SwirlAngularMomentumConservedAlongTheContractingTube) {
  const PropellerSlipstream p = C130Propeller();
  for (const double eta : {0.35, 0.6, 0.9}) {
    SCOPED_TRACE(eta);
    const double K = SlipstreamSwirlMoment(p, eta);
    for (const double xi : {0.1 * p.radius, p.radius, 3.0 * p.radius, 30.0 * p.radius}) {
      const double r = eta * SlipstreamTubeRadius(p, xi);
      double u = 0.0, v_theta = 0.0;
      Components(p, xi, r, &u, &v_theta);
      EXPECT_NEAR(-r * v_theta, K, kFormulaRelTol * K);
    }
  }
  // clockwise seen from behind: at a point to the right (+y_T) of the axis the swirl is down
  const Vec3 right = p.p_T_hub + 5.0 * Vec3(-1.0, 0.0, 0.0) + Vec3(0.0, 1.5, 0.0);
  EXPECT_GT(PropellerSlipstreamVelocity(p, kLevel, right).z(), 0.0);
}

TEST(Slipstream, ZeroOutsideTheTubeAndContinuousAtItsEdge) {
  const PropellerSlipstream p = C130Propeller();
  const double xi = 5.0 * p.radius;
  const double r_t = SlipstreamTubeRadius(p, xi);
  EXPECT_EQ(PropellerSlipstreamVelocity(p, kLevel, At(p, kLevel, xi, 1.001 * r_t, 1.0)).norm(),
            0.0);
  // g ~ sqrt(1 - eta) near the edge: 1e-8 inside gives ~1e-4 of the peak
  const double inside =
      PropellerSlipstreamVelocity(p, kLevel, At(p, kLevel, xi, (1.0 - 1e-8) * r_t, 1.0)).norm();
  EXPECT_LT(inside, 1e-3 * p.u_wake);
  EXPECT_EQ(PropellerSlipstreamVelocity(p, kLevel, At(p, kLevel, xi, 0.0, 0.0)).norm(), 0.0);
}

/// The rigid-body axis equation integrated by classical RK4 in complex form.
std::complex<double> IntegrateAxis(const PropellerSlipstream& p, double s, double t_end, int steps,
                                   std::complex<double>* integral) {
  using C = std::complex<double>;
  const C beta(1.0 / p.tau, -s * p.spin_rate);
  const double k = 1.0 / (p.tau * p.tau);
  // state (z, z', Z = int z)
  C z = 1.0, dz = 0.0, Z = 0.0;
  const double h = t_end / steps;
  auto f = [&](C zz, C dd) { return -2.0 * beta * dd - k * zz; };
  for (int i = 0; i < steps; ++i) {
    const C k1z = dz, k1d = f(z, dz), k1Z = z;
    const C k2z = dz + 0.5 * h * k1d, k2d = f(z + 0.5 * h * k1z, dz + 0.5 * h * k1d),
            k2Z = z + 0.5 * h * k1z;
    const C k3z = dz + 0.5 * h * k2d, k3d = f(z + 0.5 * h * k2z, dz + 0.5 * h * k2d),
            k3Z = z + 0.5 * h * k2z;
    const C k4z = dz + h * k3d, k4d = f(z + h * k3z, dz + h * k3d), k4Z = z + h * k3z;
    z += h / 6.0 * (k1z + 2.0 * k2z + 2.0 * k3z + k4z);
    dz += h / 6.0 * (k1d + 2.0 * k2d + 2.0 * k3d + k4d);
    Z += h / 6.0 * (k1Z + 2.0 * k2Z + 2.0 * k3Z + k4Z);
  }
  *integral = Z;
  return z;
}

TEST(SlipstreamDirection, ClosedFormSolvesTheRigidDiskEquations) {
  PropellerSlipstream p = C130Propeller();
  p.spin_rate *= 5.0;  // a stronger gyroscopic coupling than the C-130's, to test the coupling
  for (const double s : {1.0, -1.0}) {
    for (const double t : {0.3 * p.tau, 2.0 * p.tau, 8.0 * p.tau}) {
      std::complex<double> phi, big_phi, integral;
      SlipstreamAxisResponse(p, s, t, &phi, &big_phi);
      const std::complex<double> z = IntegrateAxis(p, s, t, 4000, &integral);
      // RK4 with h = t/4000 on rates of order 1/tau: error ~ (h/tau)^4 t/tau < 1e-12
      constexpr double kRk4Tol = 1e-9;
      EXPECT_NEAR(std::abs(phi - z), 0.0, kRk4Tol);
      EXPECT_NEAR(std::abs(big_phi - integral), 0.0, kRk4Tol * p.tau);
    }
  }
}

TEST(SlipstreamDirection, GyroscopicTurnOfTheFarOffset) {
  const PropellerSlipstream p = C130Propeller();
  // 4 deg angle of attack: the shaft points 4 deg up from the free stream
  const double a = 4.0 * kDegToRad;
  FreeStreamAxes axes;
  axes.x_S_T = -Vec3(std::cos(a), 0.0, std::sin(a));
  axes.z_S_T = Vec3(-std::sin(a), 0.0, std::cos(a));
  axes.y_S_T = axes.z_S_T.cross(axes.x_S_T);
  const double z0 = (-Vec3::UnitX()).dot(axes.z_S_T);  // incidence component along z_A
  const double xi = 2000.0 * p.radius;
  const Vec3 c = SlipstreamCentreLine(p, axes, xi);
  const Vec3 offset = c - p.p_T_hub - xi * axes.x_S_T;
  // far offset U_c z0 (2 tau - 2 i s omega tau^2), s = -1 (clockwise from behind)
  const double u_c = kV + p.v_i;
  const double s = -1.0;
  const double in_plane = u_c * z0 * 2.0 * p.tau;                           // imaginary part: z_A
  const double lateral = u_c * z0 * 2.0 * s * p.spin_rate * p.tau * p.tau;  // real part: y_A
  // the response has decayed by exp(-2000 R / (U_c tau)) = 0: only rounding remains
  const double tol = kFormulaRelTol * xi;
  EXPECT_NEAR(offset.dot(axes.z_S_T), in_plane, tol);
  EXPECT_NEAR(offset.dot(axes.y_S_T), lateral, tol);
  EXPECT_NEAR(std::atan2(std::abs(offset.dot(axes.y_S_T)), std::abs(offset.dot(axes.z_S_T))),
              std::atan(p.spin_rate * p.tau), kFormulaRelTol * xi / std::abs(in_plane));
  std::printf(
      "4 deg incidence: far offset %.4f m along z_A, %.4f m along y_A (omega_s tau = %.4f)\n",
      offset.dot(axes.z_S_T), offset.dot(axes.y_S_T), p.spin_rate * p.tau);
}

TEST(SlipstreamDirection, QuickRejectionKeepsEveryPointInsideTheTube) {
  PropellerSlipstream p = C130Propeller();
  p.spin_rate *= 5.0;  // larger offsets than the C-130's
  for (const double alpha_deg : {-12.0, 4.0, 12.0}) {
    const double a = alpha_deg * kDegToRad;
    FreeStreamAxes axes;
    axes.x_S_T = -Vec3(std::cos(a), 0.0, std::sin(a));
    axes.z_S_T = Vec3(-std::sin(a), 0.0, std::cos(a));
    axes.y_S_T = axes.z_S_T.cross(axes.x_S_T);
    for (double xi = -5.0 * p.radius; xi <= 200.0 * p.radius; xi += 0.25 * p.radius) {
      const double r = 0.67 * SlipstreamTubeRadius(p, xi);  // near the profile's peak
      for (const double th : {0.0, 1.5, 3.0, 4.5}) {
        EXPECT_GT(PropellerSlipstreamVelocity(p, axes, At(p, axes, xi, r, th)).norm(), 0.0)
            << "alpha " << alpha_deg << " xi " << xi << " th " << th;
      }
    }
  }
}

TEST(Slipstream, BatchIsBitIdenticalToThePointEvaluation) {
  SlipstreamParams params;
  params.count = 2;
  params.propeller[0] = C130Propeller();
  params.propeller[1] = C130Propeller();
  params.propeller[1].p_T_hub.y() = 4.9;
  const double a = 4.0 * kDegToRad;
  FreeStreamAxes axes;
  axes.x_S_T = -Vec3(std::cos(a), 0.0, std::sin(a));
  axes.z_S_T = Vec3(-std::sin(a), 0.0, std::cos(a));
  axes.y_S_T = axes.z_S_T.cross(axes.x_S_T);
  std::vector<Vec3> points;
  for (double xi = -10.0; xi <= 60.0; xi += 0.7) {
    for (const double r : {0.0, 0.4, 1.3, 1.9, 2.5, 6.0}) {
      points.push_back(At(params.propeller[0], axes, xi, r, 0.3 * xi));  // inside and outside
    }
  }
  std::vector<Vec3> batch(points.size());
  SlipstreamVelocities(params, axes, points, batch);
  int inside = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(batch[i], SlipstreamVelocity(params, axes, points[i])) << "point " << i;
    inside += batch[i] != Vec3::Zero();
  }
  EXPECT_GT(inside, 0);
}

TEST(SlipstreamDirection, NoIncidenceNoDeflection) {
  const PropellerSlipstream p = C130Propeller();
  const Vec3 c = SlipstreamCentreLine(p, kLevel, 100.0);
  EXPECT_NEAR((c - (p.p_T_hub + 100.0 * kLevel.x_S_T)).norm(), 0.0, kFormulaRelTol * 100.0);
}

TEST(Slipstream, RejectsAPropellerWithoutThrust) {
  PropellerSpec c;
  c.shaft_power = 0.0;
  c.thrust = 0.0;
  EXPECT_THROW(MakePropellerSlipstream(c, kRho, kV), ConfigError);
}

}  // namespace
}  // namespace aar
