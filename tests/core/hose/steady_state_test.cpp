#include "core/hose/steady_state.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "core/atmosphere/isa.hpp"
#include "core/config/config.hpp"
#include "tests/exact/catenary.hpp"
#include "tests/support/test_config.hpp"

namespace aar {
namespace {

const std::string kDefaultConfig = test::TestConfigPath();

/// The default configuration's steady-state parameters.
SteadyStateParams DefaultParams() {
  return SteadyStateParamsFromConfig(LoadConfig(kDefaultConfig));
}

/// Hose aerodynamics and basket lift off: basket drag and the weights only.
SteadyStateParams CatenaryParams(double axial_stiffness) {
  SteadyStateParams p = DefaultParams();
  p.hose_aero.c_ft = 0.0;
  p.hose_aero.c_fn = 0.0;
  p.drogue.lift_slope = 0.0;
  p.axial_stiffness = axial_stiffness;
  return p;
}

/// Rotates a vector about z (down) by `angle` [rad].
Vec3 RotateZ(const Vec3& v, double angle) { return Eigen::AngleAxisd(angle, Vec3::UnitZ()) * v; }

// The exact catenary to 1e-5 of the hose length and of the tension. RK4 at
// h = L/600 = 0.05 m errs by C h^4 with C ~ L (w/T)^4 ~ 1e-4: about 1e-9 m, far inside.
constexpr double kCatenaryRelTol = 1e-5;

TEST(SteadyStateFree, ReproducesTheElasticCatenary) {
  for (const double ea : {1.0e6, 5.0e4}) {
    SCOPED_TRACE(ea);
    const SteadyStateParams p = CatenaryParams(ea);
    const SteadyStateResult r = SolveFreeSteadyState(p);
    ASSERT_TRUE(r.ok()) << r.message;
    exact::ElasticCatenary c;
    c.length = p.length;
    c.weight_per_length = p.linear_density * p.gravity;
    c.axial_stiffness = ea;
    c.end_horizontal = 0.5 * p.air.density * p.airspeed * p.airspeed * std::numbers::pi *
                       p.drogue.radius * p.drogue.radius * p.drogue.drag_coefficient;
    c.end_vertical = p.drogue.mass * p.gravity;
    double worst_position = 0.0, worst_tension = 0.0;
    for (const SteadySample& s : r.samples) {
      const exact::CatenaryPoint e = exact::Catenary(c, s.s);
      worst_position = std::max({worst_position, std::abs(-s.p_A.x() - e.x),
                                 std::abs(s.p_A.z() - e.z), std::abs(s.p_A.y())});
      worst_tension = std::max(worst_tension, std::abs(s.tension - e.tension) / e.tension);
    }
    const exact::CatenaryPoint end = exact::Catenary(c, c.length);
    EXPECT_NEAR(r.trail(), end.x, kCatenaryRelTol * p.length);
    EXPECT_NEAR(r.drop(), end.z, kCatenaryRelTol * p.length);
    EXPECT_NEAR(r.tension_root, exact::Catenary(c, 0.0).tension, kCatenaryRelTol * r.tension_root);
    EXPECT_NEAR(r.tension_drogue, end.tension, kCatenaryRelTol * r.tension_drogue);
    EXPECT_LT(worst_position, kCatenaryRelTol * p.length);
    EXPECT_LT(worst_tension, kCatenaryRelTol);
    std::printf("catenary EA = %g N: max position error %.3g m, max tension error %.3g (rel)\n", ea,
                worst_position, worst_tension);
  }
}

TEST(SteadyStateFree, LongHoseApproachesTheCriticalAngle) {
  SteadyStateParams p = DefaultParams();
  p.length = 400.0;
  p.steps = 4000;
  p.axial_stiffness = 1.0e12;  // inextensible: the balance below holds per unit length
  const SteadyStateResult r = SolveFreeSteadyState(p);
  ASSERT_TRUE(r.ok()) << r.message;
  // Zajac (1957) §3.2: q d c_fn sin^2(theta) = mu g cos(theta), a c^2 + b c - a = 0 in cos(theta)
  const double a =
      0.5 * p.air.density * p.airspeed * p.airspeed * p.hose_aero.outer_diameter * p.hose_aero.c_fn;
  const double b = p.linear_density * p.gravity;
  const double theta_c = std::acos((-b + std::sqrt(b * b + 4 * a * a)) / (2 * a));
  const double theta_root = std::acos(-r.samples.front().tangent_A.x());
  // a disturbance of the angle decays like exp(-int k/T ds), k = d(normal load)/d(theta) ~ 240
  // N/m, T = 0.9 ... 6 kN over 400 m: below e^-30 at the root; RK4 at h = 0.1 m adds ~1e-10
  constexpr double kCriticalAngleTol = 1e-8;  // [rad]
  EXPECT_NEAR(theta_root, theta_c, kCriticalAngleTol);
  // near the drogue the basket's pull keeps the hose flatter than the critical angle
  EXPECT_LT(std::acos(-r.samples.back().tangent_A.x()), theta_c);
  std::printf("critical angle %.12f rad, root angle %.12f rad, difference %.3g rad\n", theta_c,
              theta_root, theta_root - theta_c);
}

TEST(SteadyStateFree, ConvergesAtFourthOrderInTheStep) {
  // A smooth problem: the CG at the coupling point trims the basket into the wind (no lift), so
  // the hose never lies along the flow. (Where it does, |v_n| v_n of eq. (2) is only C^1 and RK4
  // drops towards second order locally; the default basket's lift makes the default hose cross the
  // flow direction near the drogue, see DefaultStepIsConverged.)
  SteadyStateParams p = DefaultParams();
  p.drogue.cg_offset = 0.0;
  p.steps = 5120;
  const Vec3 reference = SolveFreeSteadyState(p).p_drogue_A;
  double previous = 0.0;
  for (const int n : {20, 40, 80, 160}) {
    p.steps = n;
    const SteadyStateResult r = SolveFreeSteadyState(p);
    ASSERT_TRUE(r.ok()) << r.message;
    const double error = (r.p_drogue_A - reference).norm();
    if (previous > 0.0) {
      const double order = std::log2(previous / error);
      std::printf("N = %d: drogue error %.3e m, observed order %.3f\n", n, error, order);
      // classical RK4: the error falls by 2^4 per halving once h (1.5 m ... 0.19 m) is well below
      // the hose's bending length T/(dq/dtheta) ~ 4 m; the next term shifts the ratio by O(h/4 m)
      constexpr double kOrderTol = 0.2;
      EXPECT_NEAR(order, 4.0, kOrderTol) << "N = " << n;
    } else {
      std::printf("N = %d: drogue error %.3e m\n", n, error);
    }
    previous = error;
  }
}

TEST(SteadyStateFree, DefaultStepIsConverged) {
  SteadyStateParams p = DefaultParams();
  const SteadyStateResult r = SolveFreeSteadyState(p);
  p.steps *= 16;
  const SteadyStateResult fine = SolveFreeSteadyState(p);
  ASSERT_TRUE(r.ok() && fine.ok());
  // measured 4e-9 m at N = 600 (order ~3 across the C^1 point of eq. (2)); a micrometre is far
  // below what a display or the modal model could notice
  constexpr double kDefaultStepTol = 1e-6;  // [m]
  EXPECT_LT((r.p_drogue_A - fine.p_drogue_A).norm(), kDefaultStepTol);
  EXPECT_LT(std::abs(r.tension_root - fine.tension_root), kDefaultStepTol * r.tension_root);
  std::printf("default N = %d: drogue error %.3e m, root tension error %.3e N\n",
              SteadyStateParams{}.steps, (r.p_drogue_A - fine.p_drogue_A).norm(),
              std::abs(r.tension_root - fine.tension_root));
}

TEST(SteadyStateFree, ElongationEqualsTheIntegralOfStrain) {
  SteadyStateParams p = DefaultParams();
  p.axial_stiffness = 5.0e4;  // strain 2-3 %
  p.steps = 2000;
  const SteadyStateResult r = SolveFreeSteadyState(p);
  ASSERT_TRUE(r.ok()) << r.message;
  double polyline = 0.0, strain_integral = 0.0;
  const double h = p.length / p.steps;
  for (std::size_t i = 1; i < r.samples.size(); ++i) {
    polyline += (r.samples[i].p_A - r.samples[i - 1].p_A).norm();
    strain_integral +=
        0.5 * h * (r.samples[i].tension + r.samples[i - 1].tension) / p.axial_stiffness;
  }
  // chords fall short of the arc by h^2 kappa^2 / 24 per length: L h^2 kappa^2 / 24 < 1e-6 m for
  // kappa < 0.06 /m (asserted); the trapezoidal rule errs by L h^2 max|T''| / (12 EA) < 1e-9 m
  constexpr double kElongationTol = 1e-6;  // [m]
  constexpr double kMaxCurvature = 0.06;   // [1/m]
  for (const SteadySample& s : r.samples) ASSERT_LT(s.curvature_A.norm(), kMaxCurvature);
  const double elongation = polyline - p.length;
  EXPECT_NEAR(elongation, strain_integral, kElongationTol);
  EXPECT_NEAR(r.stretched_length - p.length, strain_integral, kElongationTol);
  EXPECT_GT(elongation, 0.5);  // the test is meaningful: centimetres to metres of stretch
  std::printf("elongation %.9f m, integral of T/EA %.9f m\n", elongation, strain_integral);
}

TEST(SteadyStateFree, CurvatureIsTheDerivativeOfTheTangent) {
  SteadyStateParams p = DefaultParams();
  p.steps = 1200;
  const SteadyStateResult r = SolveFreeSteadyState(p);
  ASSERT_TRUE(r.ok()) << r.message;
  const double h = p.length / p.steps;
  // central differences along s: error h^2 |t'''| / 6 < 1e-6 /m with |t'''| < 1e-2 /m^3
  constexpr double kCurvatureTol = 1e-6;  // [1/m]
  double largest = 0.0;
  for (std::size_t i = 1; i + 1 < r.samples.size(); ++i) {
    const SteadySample& s = r.samples[i];
    const Vec3 fd = (r.samples[i + 1].tangent_A - r.samples[i - 1].tangent_A) / (2 * h * s.stretch);
    EXPECT_LT((fd - s.curvature_A).norm(), kCurvatureTol) << "s = " << s.s;
    const double fd_dt = (r.samples[i + 1].tension - r.samples[i - 1].tension) / (2 * h);
    EXPECT_NEAR(fd_dt, s.dtension_ds, kCurvatureTol * s.tension);
    largest = std::max(largest, s.curvature_A.norm());
  }
  EXPECT_GT(largest, 1e-3);  // the hose is curved
}

TEST(SteadyStateFree, DefaultIsPlausible) {
  const SteadyStateResult r = SolveFreeSteadyState(DefaultParams());
  ASSERT_TRUE(r.ok()) << r.message;
  // seed §2.2: refuelling 5-10 m below the tanker with a 30 m hose
  EXPECT_GT(r.drop(), 5.0);
  EXPECT_LT(r.drop(), 10.0);
  EXPECT_GT(r.trail(), 25.0);
  EXPECT_EQ(r.lateral(), 0.0);
  EXPECT_GT(r.tension_root, r.tension_drogue);
  EXPECT_EQ(r.samples.size(), static_cast<std::size_t>(SteadyStateParams{}.steps) + 1);
  EXPECT_EQ(r.samples.front().p_A, Vec3::Zero());
}

// Rotating the wind about the vertical rotates the whole solution: the same arithmetic in a
// turned frame, equal up to roundoff of the N-step sums (N eps |p| ~ 1e-11 m) plus the closure
// tolerance of the iterated root (1e-9 m) when the wind is given as a field.
constexpr double kRotationTol = 5e-9;  // [m]

TEST(SteadyStateFree, UniformCrosswindRotatesTheSolution) {
  const SteadyStateParams p = DefaultParams();
  const double cross = 10.0;  // [m/s] from the left: the air moves to the right (+y)
  const SteadyWind wind = [cross](const Vec3&) { return Vec3(0.0, cross, 0.0); };
  const SteadyStateResult r = SolveFreeSteadyState(p, wind);
  ASSERT_TRUE(r.ok()) << r.message;
  SteadyStateParams turned = p;
  turned.airspeed = std::hypot(p.airspeed, cross);
  const SteadyStateResult straight = SolveFreeSteadyState(turned);
  ASSERT_TRUE(straight.ok());
  const Vec3 expected = RotateZ(straight.p_drogue_A, -std::atan2(cross, p.airspeed));
  EXPECT_NEAR((r.p_drogue_A - expected).norm(), 0.0, kRotationTol);
  EXPECT_GT(r.lateral(), 1.0);
  EXPECT_NEAR(r.tension_root, straight.tension_root, kRotationTol * straight.tension_root);
  std::printf("crosswind %.1f m/s: lateral %.4f m, trail %.4f m, drop %.4f m\n", cross, r.lateral(),
              r.trail(), r.drop());
}

TEST(SteadyStateFree, SideslipGivesALateralOffset) {
  SteadyStateParams p = DefaultParams();
  const SteadyStateResult straight = SolveFreeSteadyState(p);
  p.sideslip = 5.0 * std::numbers::pi / 180.0;  // wind from the right
  const SteadyStateResult r = SolveFreeSteadyState(p);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_LT(r.lateral(), 0.0);
  EXPECT_NEAR((r.p_drogue_A - RotateZ(straight.p_drogue_A, p.sideslip)).norm(), 0.0, kRotationTol);
}

TEST(SteadyStateFree, NonUniformWindClosesAtTheRoot) {
  const SteadyStateParams p = DefaultParams();
  // a lateral shear: the wind grows with depth below the exit
  const SteadyWind wind = [](const Vec3& p_A) { return Vec3(0.0, 0.5 * p_A.z(), 0.0); };
  const SteadyStateResult r = SolveFreeSteadyState(p, wind);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_GT(r.iterations, 2);
  EXPECT_EQ(r.samples.front().p_A, Vec3::Zero());
  // the closed shape is an equilibrium: holding its end where it is reproduces it
  const SteadyStateResult held = SolveHeldSteadyState(p, r.p_drogue_A, wind);
  ASSERT_TRUE(held.ok()) << held.message;
  EXPECT_LT(held.probe_force_A.norm(), 1e-4 * r.tension_drogue);
}

// Held at the free solution's drogue position the shooting problem has the free solution as its
// root. KINSOL stops at |p(0)| <= 1e-9 m; the shooting map's inverse gain is T/L ~ 40 N/m
// across the hose and EA/L ~ 3.3e4 N/m along it, so the end force is off by < 4e-5 N and
// positions by < 1e-9 m.
constexpr double kHeldPositionTol = 1e-8;  // [m]
constexpr double kHeldForceTol = 5e-5;     // [N]

TEST(SteadyStateHeld, AtTheFreePositionReproducesTheFreeSolution) {
  const SteadyStateParams p = DefaultParams();
  const SteadyStateResult free = SolveFreeSteadyState(p);
  const SteadyStateResult held = SolveHeldSteadyState(p, free.p_drogue_A);
  ASSERT_TRUE(held.ok()) << held.message;
  EXPECT_GT(held.iterations, 0);
  ASSERT_EQ(held.samples.size(), free.samples.size());
  double worst_p = 0.0, worst_t = 0.0;
  for (std::size_t i = 0; i < free.samples.size(); ++i) {
    worst_p = std::max(worst_p, (held.samples[i].p_A - free.samples[i].p_A).norm());
    worst_t = std::max(worst_t, std::abs(held.samples[i].tension - free.samples[i].tension));
  }
  EXPECT_LT(worst_p, kHeldPositionTol);
  EXPECT_LT(worst_t, kHeldForceTol);
  EXPECT_LT(held.probe_force_A.norm(), kHeldForceTol);
  std::printf("held at the free position: %d Newton iterations, max |dp| %.3g m, max |dT| %.3g N\n",
              held.iterations, worst_p, worst_t);
}

TEST(SteadyStateHeld, ProbePushingForwardAndSidewaysCarriesTheDifference) {
  const SteadyStateParams p = DefaultParams();
  const SteadyStateResult free = SolveFreeSteadyState(p);
  const Vec3 pushes[] = {Vec3(1.0, 0.0, 0.0), Vec3(0.0, 1.0, 0.0), Vec3(2.0, -1.5, 0.5)};
  for (const Vec3& push : pushes) {
    SCOPED_TRACE(push.transpose());
    const SteadyStateResult r = SolveHeldSteadyState(p, free.p_drogue_A + push);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_NEAR((r.p_drogue_A - (free.p_drogue_A + push)).norm(), 0.0, kHeldPositionTol);
    EXPECT_NEAR(r.samples.front().p_A.norm(), 0.0, kHeldPositionTol);
    // the probe pushes the coupling the way it was moved
    EXPECT_GT(r.probe_force_A.dot(push), 0.0);
  }
}

TEST(SteadyStateHeld, BeyondTheHoseLengthIsUnreachable) {
  const SteadyStateParams p = DefaultParams();
  const SteadyStateResult r = SolveHeldSteadyState(p, Vec3(-40.0, 0.0, 0.0));
  EXPECT_EQ(r.status, SteadyStatus::kUnreachable);
  EXPECT_NE(r.message.find("beyond the hose length"), std::string::npos) << r.message;
  EXPECT_TRUE(r.samples.empty());
}

TEST(SteadyStateHeld, NonFiniteHoldIsUnreachable) {
  const SteadyStateResult r = SolveHeldSteadyState(
      DefaultParams(), Vec3(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0));
  EXPECT_EQ(r.status, SteadyStatus::kUnreachable);
}

TEST(SteadyStateFree, ReynoldsDependenceLowersTheSkinFriction) {
  SteadyStateParams p = DefaultParams();
  const SteadyStateResult constant = SolveFreeSteadyState(p);
  p.hose_aero.reynolds_dependence = true;
  const SteadyStateResult re = SolveFreeSteadyState(p);
  ASSERT_TRUE(re.ok()) << re.message;
  // Schlichting's law gives c_ft ~ 0.002 at Re_s ~ 1e8, below the seed's 0.0045: less friction
  // accumulates towards the root; the basket, and so the tension at the drogue, is unchanged
  EXPECT_LT(re.tension_root, constant.tension_root);
  EXPECT_EQ(re.tension_drogue, constant.tension_drogue);
}

/// Gravity turned about the free-stream axis x by `angle` [rad] (a level turn's apparent gravity:
/// a bank to the right tilts it to the left, -y).
Vec3 TiltedGravityDirection(double angle) {
  return Eigen::AngleAxisd(angle, Vec3::UnitX()) * Vec3::UnitZ();
}

TEST(SteadyStateTiltedGravity, CatenaryIsTheRotatedCatenary) {
  // aerodynamics off but the basket drag along the wind (-x): turning gravity about x turns the
  // whole problem about x, so the exact catenary turned by the same angle is the solution
  constexpr double kTilt = 15.0 * std::numbers::pi / 180.0;  // a 15 deg level turn [rad]
  SteadyStateParams p = CatenaryParams(1.0e6);
  p.gravity = kStandardGravity / std::cos(kTilt);  // load factor 1/cos(bank)
  p.gravity_direction_A = TiltedGravityDirection(kTilt);
  const SteadyStateResult r = SolveFreeSteadyState(p);
  ASSERT_TRUE(r.ok()) << r.message;
  exact::ElasticCatenary c;
  c.length = p.length;
  c.weight_per_length = p.linear_density * p.gravity;
  c.axial_stiffness = p.axial_stiffness;
  c.end_horizontal = 0.5 * p.air.density * p.airspeed * p.airspeed * std::numbers::pi *
                     p.drogue.radius * p.drogue.radius * p.drogue.drag_coefficient;
  c.end_vertical = p.drogue.mass * p.gravity;
  const Eigen::AngleAxisd turn(kTilt, Vec3::UnitX());
  double worst = 0.0;
  for (const SteadySample& s : r.samples) {
    const exact::CatenaryPoint e = exact::Catenary(c, s.s);
    worst = std::max(worst, (s.p_A - turn * Vec3(-e.x, 0.0, e.z)).norm());
  }
  std::printf("tilted catenary: max position error %.3g m\n", worst);
  EXPECT_LT(worst, kCatenaryRelTol * p.length);
}

TEST(SteadyStateTiltedGravity, LevelTurnHangsInThePlaneOfApparentGravity) {
  // every load is invariant under rotations about the free stream (eq. (1)-(3) depend on the
  // relative wind and the tangent only; the basket is axisymmetric): with gravity turned about x
  // the full default steady state is the straight-flight one turned about x
  constexpr double kTilt = 15.0 * std::numbers::pi / 180.0;  // [rad]
  const SteadyStateParams level = DefaultParams();
  SteadyStateParams turn = level;
  turn.gravity_direction_A = TiltedGravityDirection(kTilt);
  const SteadyStateResult a = SolveFreeSteadyState(level);
  const SteadyStateResult b = SolveFreeSteadyState(turn);
  ASSERT_TRUE(a.ok() && b.ok());
  const Eigen::AngleAxisd rotation(kTilt, Vec3::UnitX());
  const Vec3 plane_normal = Vec3::UnitX().cross(turn.gravity_direction_A);
  double worst_rotated = 0.0, worst_plane = 0.0;
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    worst_rotated =
        std::max(worst_rotated, (b.samples[i].p_A - rotation * a.samples[i].p_A).norm());
    worst_plane = std::max(worst_plane, std::abs(b.samples[i].p_A.dot(plane_normal)));
  }
  std::printf("level turn: rotated-shape difference %.3g m, out of the plane %.3g m\n",
              worst_rotated, worst_plane);
  // round-off only: 600 RK4 steps of O(eps) relative errors on positions of O(L) = 30 m
  constexpr double kRoundOff = 1e-10;  // [m], ~ 600 * 4 * eps * 30 m with a margin of 10
  EXPECT_LT(worst_rotated, kRoundOff);
  EXPECT_LT(worst_plane, kRoundOff);
  EXPECT_NEAR(b.tension_root, a.tension_root, kRoundOff * a.tension_root);
  // the basket swings out of the turn: to the left (-y) in a right turn
  EXPECT_LT(b.lateral(), -0.1 * b.drop());
}

TEST(SteadyStateParams, GravityDirectionMustBeAUnitVector) {
  SteadyStateParams p = DefaultParams();
  p.gravity_direction_A = Vec3(0.0, 0.0, 2.0);
  EXPECT_NE(CheckSteadyStateParams(p).find("gravity_direction_A"), std::string::npos);
  p.gravity_direction_A = Vec3(0.0, std::nan(""), 1.0);
  EXPECT_EQ(SolveFreeSteadyState(p).status, SteadyStatus::kBadParams);
}

TEST(SteadyStateParams, BadValuesAreReportedNotThrown) {
  SteadyStateParams p = DefaultParams();
  p.length = -1.0;
  const SteadyStateResult r = SolveFreeSteadyState(p);
  EXPECT_EQ(r.status, SteadyStatus::kBadParams);
  EXPECT_NE(r.message.find("length"), std::string::npos) << r.message;
  p = DefaultParams();
  p.steps = 0;
  EXPECT_EQ(SolveHeldSteadyState(p, Vec3(-20.0, 0.0, 5.0)).status, SteadyStatus::kBadParams);
}

TEST(SteadyStateFree, UnstableBasketIsReported) {
  SteadyStateParams p = DefaultParams();
  p.drogue.moment_slope = 0.2;
  EXPECT_EQ(SolveFreeSteadyState(p).status, SteadyStatus::kUnstableDrogue);
}

TEST(SteadyStateFree, OverstrainedHoseIsReported) {
  SteadyStateParams p = DefaultParams();
  p.axial_stiffness = 1.0e4;  // strain 10 % at 1 kN
  const SteadyStateResult r = SolveFreeSteadyState(p);
  EXPECT_EQ(r.status, SteadyStatus::kTensionLimit);
  EXPECT_FALSE(r.message.empty());
}

}  // namespace
}  // namespace aar
