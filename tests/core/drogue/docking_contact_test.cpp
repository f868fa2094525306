#include "core/drogue/docking_contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/alloc_counter.hpp"

namespace aar {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
/// The acceptance for the impulse and rebound speed against the closed form. The spring's
/// energy is exact (discrete gradient); only the damping term carries the midpoint rule's
/// O((omega h)^2) error, at most (0.5 rad)^2 / 12 = 2 % of the dissipated energy at the default
/// sub-step phase, which moves the rebound speed by less (measured at most 1.4 %, at 120 Hz).
constexpr double kClosedFormTolerance = 0.02;
/// Round-off of the work identity per sub-step, relative to the kinetic energy: the midpoint
/// identity P (v- + v+)/2 = dKE is exact in exact arithmetic; each sub-step adds a few ulps of
/// the energies that cancel in it (64 ulps per sub-step is generous).
constexpr double kWorkRoundOffPerSubstep = 64.0 * kEps;
/// Frame rates of node.rate_hz the contact must be stable and accurate at [Hz].
const std::vector<double> kRates = {50.0,  60.0,  73.0,  100.0, 120.0,
                                    200.0, 250.0, 333.0, 500.0, 1000.0};

/// The default parameters with one probe type.
DockingContactParams DefaultParams() {
  DockingContactParams p;
  p.damping = HuntCrossleyDamping(0.3, 1.5);
  return p;
}

/// A basket at the origin of A with its axis along x_A.
BasketMotion HeldBasket() { return BasketMotion{}; }

/// The default basket as a free rigid body (29.5 kg, CG at x_0, inertia [1.3, 1, 1] kg m^2).
BasketMotion FreeBasket() {
  BasketMotion b;
  b.mobility = RigidBasketMobility(29.5, Vec3::Zero(), Vec3(1.3, 1.0, 1.0).asDiagonal());
  return b;
}

/// Mass matrix of the free basket (the inverse of its mobility).
Eigen::Matrix<double, 6, 6> FreeBasketMass() {
  Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
  m.topLeftCorner<3, 3>() = 29.5 * Mat3::Identity();
  m.bottomRightCorner<3, 3>() = Vec3(1.3, 1.0, 1.0).asDiagonal();
  return m;
}

/// Runs frames of dt for `duration` from `in`; accumulates the loads and sub-steps.
struct FrameRun {
  DockingContactInputs end;     // the inputs of the next frame
  Vec3 impulse = Vec3::Zero();  // on the basket [N s]
  double work = 0.0;            // [J]
  double peak_force = 0.0;      // [N]
  int substeps = 0;
  int frames_in_contact = 0;
  bool ok = true;
};

FrameRun RunFrames(const DockingContactParams& params, DockingContactInputs in, double dt,
                   double duration) {
  FrameRun run;
  DockingContactState state;
  auto ws = std::make_unique<DockingContactWorkspace>();
  auto out = std::make_unique<DockingContactResult>();
  const int frames = static_cast<int>(std::ceil(duration / dt));
  for (int f = 0; f < frames; ++f) {
    const DockingContactStatus status = StepDockingContact(params, state, *ws, in, dt, *out);
    run.ok = run.ok && status == DockingContactStatus::kOk;
    run.impulse += out->loads.impulse_A;
    run.work += out->loads.work_J;
    run.peak_force = std::max(run.peak_force, out->loads.peak_force_N);
    run.substeps += out->substeps;
    run.frames_in_contact += out->loads.peak_force_N > 0.0 ? 1 : 0;
    in.basket = out->basket_end;
    in.basket.mobility = out->basket_end.mobility;
    for (int i = 0; i < in.probe_count; ++i) {
      const auto ii = static_cast<std::size_t>(i);
      in.probes[ii] = out->probes_end[ii];
    }
  }
  run.end = in;
  return run;
}

/// A free tip of mass m moving forward along x at the rim's radius: a head-on strike on the rim
/// tube (normal along -x), `gap` [m] before touching.
DockingContactInputs RimStrike(const DockingContactParams& params, double mass, double speed,
                               double gap) {
  const BasketGeometry& g = params.basket;
  const ProbeGeometry& probe = params.probe_types[0];
  DockingContactInputs in;
  in.basket = HeldBasket();
  in.probe_count = 1;
  ProbeMotion& p = in.probes[0];
  p.active = true;
  p.inverse_mass = 1.0 / mass;
  p.p_AP = Vec3(g.rim_x() - probe.tip_radius - g.rim_tube_radius - gap, g.rim_radius, 0.0);
  p.v_AP = Vec3(speed, 0.0, 0.0);
  return in;
}

TEST(HuntCrossley, DampingAndRestitutionAreInverse) {
  // bisection to round-off on O(1) quantities: a few ulps
  constexpr double kTol = 1e-12;
  for (const double e : {0.1, 0.3, 0.6, 0.9}) {
    for (const double v : {0.2, 1.5, 5.0}) {
      const double alpha = HuntCrossleyDamping(e, v);
      EXPECT_NEAR(HuntCrossleyRestitution(alpha, v), e, kTol) << e << " " << v;
    }
  }
  EXPECT_EQ(HuntCrossleyRestitution(0.0, 3.0), 1.0);
}

TEST(HuntCrossley, SmallDampingMatchesTheLinearisedRelation) {
  // Hunt & Crossley (1975): e = 1 - (2/3) alpha v to first order in alpha v, so the relative
  // error of alpha = 3 (1 - e) / (2 v) is O(1 - e)
  for (const double e : {0.99, 0.999}) {
    const double v = 1.5;
    const double alpha = HuntCrossleyDamping(e, v);
    const double linear = 1.5 * (1.0 - e) / v;
    EXPECT_NEAR(alpha / linear, 1.0, 2.0 * (1.0 - e)) << e;
  }
}

TEST(RigidBasketMobility, InvertsTheMassMatrixAtTheCouplingPoint) {
  // 6x6 LDLT solve of O(30) entries: residual of order 1e3 ulps of the largest entry
  constexpr double kTol = 1e-12;
  const Vec3 d(-0.25, 0.02, -0.01);
  const Mat3 inertia = Vec3(1.3, 1.0, 1.1).asDiagonal();
  const BasketMobility g = RigidBasketMobility(29.5, d, inertia);
  // an impulse J through the CG moves it without turning the body: dw = 0, dv_cg = J / m
  const Vec3 j(3.0, -1.0, 2.0);
  Eigen::Matrix<double, 6, 1> gen;
  gen << j, d.cross(j);
  const Eigen::Matrix<double, 6, 1> dv = g * gen;
  EXPECT_LT(dv.tail<3>().norm(), kTol);
  EXPECT_LT((dv.head<3>() - j / 29.5).norm(), kTol);
  EXPECT_LT((g - g.transpose()).norm(), kTol);
}

TEST(DockingContact, RimStrikeMatchesTheClosedFormAtEveryRate) {
  const DockingContactParams params = DefaultParams();
  for (const double rate : kRates) {
    for (const double v0 : {0.5, 1.5, 3.0, 5.0}) {
      const double mass = 1.0;  // the rim's penetration stays below its tube radius at 5 m/s
      const FrameRun run = RunFrames(params, RimStrike(params, mass, v0, 0.004), 1.0 / rate, 0.2);
      ASSERT_TRUE(run.ok);
      const double rebound = -run.end.probes[0].v_AP.x();
      const double expected = HuntCrossleyRestitution(params.damping, v0) * v0;
      EXPECT_NEAR(rebound / expected, 1.0, kClosedFormTolerance) << rate << " Hz, " << v0;
      const double impulse = mass * (v0 + expected);  // on the held rim, forward
      EXPECT_NEAR(run.impulse.x() / impulse, 1.0, kClosedFormTolerance) << rate << " Hz";
      EXPECT_LT(std::abs(run.impulse.y()) + std::abs(run.impulse.z()), kEps * 1e3 * impulse);
      EXPECT_LT(std::abs(run.end.probes[0].v_AP.y()), kEps * 1e3 * v0);
    }
  }
}

TEST(DockingContact, UndampedStrikeReturnsTheEnergyToRoundOff) {
  DockingContactParams params = DefaultParams();
  params.damping = 0.0;
  for (const double rate : {50.0, 100.0, 1000.0}) {
    const double mass = 5.0;
    const double v0 = 2.0;
    const FrameRun run = RunFrames(params, RimStrike(params, mass, v0, 0.004), 1.0 / rate, 0.2);
    const double ke0 = 0.5 * mass * v0 * v0;
    const double tol = kWorkRoundOffPerSubstep * run.substeps * ke0;
    EXPECT_NEAR(run.work, 0.0, tol) << rate;
    EXPECT_NEAR(-run.end.probes[0].v_AP.x(), v0, tol / (mass * v0)) << rate;
    EXPECT_GT(run.frames_in_contact, 0);
  }
}

TEST(DockingContact, NoEnergyIsCreatedAtDefaultStiffness) {
  const DockingContactParams params = DefaultParams();
  for (const double rate : {50.0, 100.0, 1000.0}) {
    const double dt = 1.0 / rate;
    // (a) a free tip on the held rim: the contact's work is the tip's change of kinetic energy
    {
      const double mass = 5.0;
      const double v0 = 2.5;
      const FrameRun run = RunFrames(params, RimStrike(params, mass, v0, 0.01), dt, 0.2);
      const double ke0 = 0.5 * mass * v0 * v0;
      const double ke1 = 0.5 * mass * run.end.probes[0].v_AP.squaredNorm();
      const double tol = kWorkRoundOffPerSubstep * run.substeps * ke0;
      EXPECT_LE(run.work, tol) << rate;
      EXPECT_NEAR(ke1 - ke0, run.work, tol) << rate;
    }
    // (b) a kinematic probe sliding into the canopy of a free basket off centre, with
    // friction and rotation: in the probe's frame the basket's kinetic energy cannot grow
    {
      DockingContactInputs in;
      in.basket = FreeBasket();
      in.probe_count = 1;
      ProbeMotion& p = in.probes[0];
      p.active = true;
      p.p_AP = Vec3(params.basket.rim_x() - 0.1, 0.22, 0.08);
      p.v_AP = Vec3(2.0, 0.1, 0.0);
      const Eigen::Matrix<double, 6, 6> m = FreeBasketMass();
      auto energy = [&](const BasketMotion& b, const Vec3& v_probe) {
        Eigen::Matrix<double, 6, 1> xi;
        xi << b.v_AD - v_probe, b.w_AD_A;
        return 0.5 * xi.dot(m * xi);
      };
      const double e0 = energy(in.basket, p.v_AP);
      const FrameRun run = RunFrames(params, in, dt, 0.4);
      const double e1 = energy(run.end.basket, run.end.probes[0].v_AP);
      const double scale = 0.5 * 29.5 * p.v_AP.squaredNorm();
      const double tol = kWorkRoundOffPerSubstep * run.substeps * scale;
      EXPECT_GT(run.frames_in_contact, 0) << rate;
      EXPECT_LE(run.work, tol) << rate;
      EXPECT_NEAR(e1 - e0, run.work, tol) << rate;
    }
  }
}

TEST(DockingContact, SweptTestCatchesATipCrossingTheRimWithinOneFrame) {
  const DockingContactParams params = DefaultParams();
  const BasketGeometry& g = params.basket;
  const ProbeGeometry& probe = params.probe_types[0];
  const double reach = probe.tip_radius + g.rim_tube_radius;
  for (const double speed : {5.0, 20.0}) {
    const double dt = 1.0 / 50.0;
    const double travel = speed * dt;
    // the tip moves sideways (+y) across the rim, just aft of the rim plane at 0.95 of the
    // contact distance from the tube's centre line: its overlap with the tube is a chord much
    // shorter than one frame's travel
    const double offset = 0.95 * reach;
    const double chord = 2.0 * std::sqrt(reach * reach - offset * offset);
    ASSERT_LT(chord, 0.5 * travel);
    DockingContactInputs in;
    in.basket = HeldBasket();
    in.probe_count = 1;
    ProbeMotion& p = in.probes[0];
    p.active = true;
    p.inverse_mass = 1.0 / 5.0;
    p.p_AP = Vec3(g.rim_x() - offset, g.rim_radius - 0.5 * travel, 0.0);
    p.v_AP = Vec3(0.0, speed, 0.0);
    // frame start and end are clear of the basket: a check of the two ends sees nothing
    const Vec3 end = p.p_AP + travel * Vec3::UnitY();
    EXPECT_GT(ProbeClearance(g, probe, p.p_AP, p.axis_A), 0.0);
    EXPECT_GT(ProbeClearance(g, probe, end, p.axis_A), 0.0);
    DockingContactState state;
    auto ws = std::make_unique<DockingContactWorkspace>();
    auto out = std::make_unique<DockingContactResult>();
    StepDockingContact(params, state, *ws, in, dt, *out);
    EXPECT_TRUE(out->probes[0].touched) << speed;
    EXPECT_EQ(out->probes[0].first_feature, BasketFeature::kRim);
    // the rim deflects the tip aft (-x) and is pushed forward
    EXPECT_LT(out->probes_end[0].v_AP.x(), 0.0) << speed;
    EXPECT_GT(out->loads.impulse_A.x(), 0.0) << speed;
  }
}

TEST(DockingContact, PointOfActionAndMomentOfARimStrike) {
  // a head-on strike at the rim point (x_r, R, 0): force along +x, moment r x F about x_0;
  // the point nearest x_0 on the line of action is (0, R, 0)
  constexpr double kTol = 1e-9;  // relative, accumulated over the sub-steps of the frame
  const DockingContactParams params = DefaultParams();
  DockingContactInputs in = RimStrike(params, 5.0, 2.0, 0.001);
  DockingContactState state;
  auto ws = std::make_unique<DockingContactWorkspace>();
  auto out = std::make_unique<DockingContactResult>();
  StepDockingContact(params, state, *ws, in, 1.0 / 100.0, *out);
  const ContactLoads& l = out->loads;
  ASSERT_GT(l.force_A.x(), 0.0);
  const Vec3 r(params.basket.rim_x() - params.basket.rim_tube_radius, params.basket.rim_radius,
               0.0);
  EXPECT_LT((l.moment_A - r.cross(l.force_A)).norm(), kTol * l.moment_A.norm());
  EXPECT_LT((l.point_A - Vec3(0.0, params.basket.rim_radius, 0.0)).norm(),
            kTol * params.basket.rim_radius);
}

TEST(DockingContact, FirstMomentGivesThePositionChangeOfTheImpulse) {
  // the basket's translation at the frame end less its free motion is G S exactly (the midpoint
  // rule applies each sub-step's impulse over the rest of the frame from its middle)
  constexpr double kTol = 1e-12;  // [m], round-off of sums of O(1e-3) m terms
  const DockingContactParams params = DefaultParams();
  DockingContactInputs in;
  in.basket = FreeBasket();
  in.basket.v_AD = Vec3(-0.3, 0.1, 0.0);
  in.probe_count = 1;
  ProbeMotion& p = in.probes[0];
  p.active = true;
  p.p_AP = Vec3(params.basket.rim_x() - 0.065, params.basket.rim_radius, 0.01);
  p.v_AP = Vec3(2.0, 0.0, 0.0);
  const double dt = 1.0 / 50.0;
  DockingContactState state;
  auto ws = std::make_unique<DockingContactWorkspace>();
  auto out = std::make_unique<DockingContactResult>();
  StepDockingContact(params, state, *ws, in, dt, *out);
  ASSERT_GT(out->loads.impulse_A.norm(), 0.0);
  Eigen::Matrix<double, 6, 1> s;
  s << out->loads.impulse_moment_A, out->loads.angular_impulse_moment_A;
  const Vec3 predicted = (in.basket.mobility * s).head<3>();
  const Vec3 moved = out->basket_end.p_AD - (in.basket.p_AD + dt * in.basket.v_AD);
  EXPECT_LT((moved - predicted).norm(), kTol);
}

TEST(DockingContact, FrictionOpposesTheSlipAndIsBoundedByCoulomb) {
  // a kinematic tip pressed into the inside of the canopy of a held basket while sliding along it
  const DockingContactParams params = DefaultParams();
  const BasketGeometry& g = params.basket;
  DockingContactInputs in;
  in.basket = HeldBasket();
  in.probe_count = 1;
  ProbeMotion& p = in.probes[0];
  p.active = true;
  // a point on the cone's meridian at mid-depth, pushed 5 mm into the shell from inside
  const double x_mid = -g.throat_depth - 0.5 * g.canopy_depth;
  const double rho_mid = 0.5 * (g.throat_radius + g.rim_radius);
  const double dx = -g.canopy_depth;
  const double drho = g.rim_radius - g.throat_radius;
  const double len = std::hypot(dx, drho);
  const Vec3 n_out(drho / len, -dx / len, 0.0);  // outward normal in the (x, y) plane
  const double depth = 0.005;
  p.p_AP = Vec3(x_mid, rho_mid, 0.0) - (params.probe_types[0].tip_radius - depth) * n_out;
  const Vec3 t_m(dx / len, drho / len, 0.0);  // along the straight meridian, towards the rim
  p.v_AP = t_m;                               // sliding at 1 m/s, the depth unchanged
  DockingContactState state;
  auto ws = std::make_unique<DockingContactWorkspace>();
  auto out = std::make_unique<DockingContactResult>();
  StepDockingContact(params, state, *ws, in, 1.0 / 200.0, *out);
  const Vec3 on_basket = out->loads.impulse_A;
  const double normal = on_basket.dot(n_out);    // the tip pushes the shell outwards
  const double tangential = on_basket.dot(t_m);  // and drags it along with the slip
  EXPECT_GT(normal, 0.0);
  EXPECT_GT(tangential, 0.0);
  // sums of per-sub-step impulses each within mu P_n: the bound holds to round-off
  EXPECT_LE(tangential, params.friction_coefficient * normal * (1.0 + 1e-12));
  EXPECT_LT(out->loads.work_J, 0.0);
}

TEST(DockingContact, TwoProbesBothContactAndTheImpulsesAdd) {
  const DockingContactParams params = DefaultParams();
  DockingContactInputs in = RimStrike(params, 5.0, 2.0, 0.002);
  in.probe_count = 2;
  in.probes[1] = in.probes[0];
  in.probes[1].p_AP.y() = -in.probes[1].p_AP.y();  // the opposite side of the rim
  DockingContactState state;
  auto ws = std::make_unique<DockingContactWorkspace>();
  auto out = std::make_unique<DockingContactResult>();
  StepDockingContact(params, state, *ws, in, 1.0 / 50.0, *out);
  EXPECT_TRUE(out->probes[0].touched);
  EXPECT_TRUE(out->probes[1].touched);
  const Vec3 sum = out->probes[0].impulse_A + out->probes[1].impulse_A;
  EXPECT_LT((sum - out->loads.impulse_A).norm(), 1e-12 * sum.norm());
  // symmetric strikes: no net moment about the axis' normal directions
  EXPECT_LT(std::abs(out->loads.angular_impulse_A.z()), 1e-9 * out->loads.impulse_A.norm());
}

TEST(DockingContact, CapturesAtTheLatchPlaneAndStopsThere) {
  const DockingContactParams params = DefaultParams();
  DockingContactInputs in;
  in.basket = HeldBasket();
  in.probe_count = 1;
  in.capture_min_closure_speed = 1.0;
  ProbeMotion& p = in.probes[0];
  p.active = true;
  p.capture_armed = true;
  const double speed = 1.6;
  const double dt = 1.0 / 50.0;
  p.p_AP = Vec3(-0.4 * speed * dt, 0.005, 0.0);  // crosses x = 0 at 40 % of the frame
  p.v_AP = Vec3(speed, 0.0, 0.0);
  DockingContactState state;
  auto ws = std::make_unique<DockingContactWorkspace>();
  auto out = std::make_unique<DockingContactResult>();
  StepDockingContact(params, state, *ws, in, dt, *out);
  EXPECT_EQ(out->captured_probe, 0);
  EXPECT_TRUE(out->probes[0].captured);
  // the crossing is interpolated in a sub-step of exact (constant-velocity) motion
  EXPECT_NEAR(out->end_time_s, 0.4 * dt, 1e-12);
  EXPECT_NEAR(out->probes[0].crossing_offset_m, 0.005, 1e-12);
  EXPECT_NEAR(out->probes[0].crossing_closure_speed_mps, speed, 1e-9);
  EXPECT_NEAR(out->probes_end[0].p_AP.x(), 0.0, 1e-12);
}

TEST(DockingContact, BadInputIsRejected) {
  const DockingContactParams params = DefaultParams();
  DockingContactInputs in = RimStrike(params, 5.0, 2.0, 0.01);
  in.probes[0].v_AP.x() = std::numeric_limits<double>::quiet_NaN();
  DockingContactState state;
  auto ws = std::make_unique<DockingContactWorkspace>();
  auto out = std::make_unique<DockingContactResult>();
  EXPECT_EQ(StepDockingContact(params, state, *ws, in, 0.01, *out),
            DockingContactStatus::kBadInput);
  in = RimStrike(params, 5.0, 2.0, 0.01);
  EXPECT_EQ(StepDockingContact(params, state, *ws, in, 0.0, *out), DockingContactStatus::kBadInput);
  in.probes[0].type = 3;  // only one type configured
  EXPECT_EQ(StepDockingContact(params, state, *ws, in, 0.01, *out),
            DockingContactStatus::kBadInput);
}

TEST(DockingContact, SubstepBudgetIsReportedAndStaysStable) {
  DockingContactParams params = DefaultParams();
  params.max_substeps = 2;  // far below what the accuracy asks for at 50 Hz
  const double mass = 5.0;
  const double v0 = 2.0;
  DockingContactState state;
  auto ws = std::make_unique<DockingContactWorkspace>();
  auto out = std::make_unique<DockingContactResult>();
  DockingContactInputs in = RimStrike(params, mass, v0, 0.001);
  bool limited = false;
  double work = 0.0;
  for (int f = 0; f < 20; ++f) {
    limited = limited || StepDockingContact(params, state, *ws, in, 1.0 / 50.0, *out) ==
                             DockingContactStatus::kSubstepLimit;
    work += out->loads.work_J;
    in.probes[0] = out->probes_end[0];
  }
  EXPECT_TRUE(limited);
  // the discrete-gradient spring cannot create energy whatever the step
  EXPECT_LE(work, kWorkRoundOffPerSubstep * 40 * 0.5 * mass * v0 * v0);
  EXPECT_LT(in.probes[0].v_AP.x(), 0.0);  // it still rebounds
}

/// A probe `aft` [m] behind the rim plane at radius `rho` [m], moving at `v` [m/s] relative to a
/// free basket that accelerates and turns.
DockingContactInputs FarProbe(const DockingContactParams& params, double aft, double rho,
                              const Vec3& v) {
  DockingContactInputs in;
  in.basket = FreeBasket();
  in.basket.v_AD = Vec3(0.1, -0.2, 0.05);
  in.basket.w_AD_A = Vec3(0.02, 0.1, -0.05);
  in.basket.a_free_AD = Vec3(0.5, 1.0, -2.0);
  in.basket.dw_free_A = Vec3(0.3, -0.2, 0.1);
  in.probe_count = 1;
  ProbeMotion& p = in.probes[0];
  p.active = true;
  p.p_AP = Vec3(params.basket.rim_x() - aft, rho, 0.1);
  p.v_AP = v;
  p.a_AP = Vec3(0.2, -0.1, 0.3);
  p.w_AP_A = Vec3(0.0, 0.01, 0.02);
  return in;
}

TEST(DockingContact, FrameBeyondTheBasketsReachIsTheSearchsResultToTheBit) {
  // a held canopy side turns the bounds off (ClearOfBasket), and aft of the canopy's ends it
  // does not change the gaps: the full search of the same frame is the reference
  const DockingContactParams params = DefaultParams();
  const double dt = 1.0 / 50.0;
  struct Case {
    double aft, rho;
    Vec3 v;
  };
  for (const Case& c : {Case{3.0, 0.3, Vec3(1.0, 0.0, 0.0)}, Case{1.0, 0.9, Vec3(0.5, -0.3, 0.2)},
                        Case{6.0, -0.5, Vec3(30.0, 2.0, 0.0)}}) {
    const DockingContactInputs in = FarProbe(params, c.aft, c.rho, c.v);
    DockingContactState bounded;
    DockingContactState searched;
    searched.canopy_side[0] = 1;
    auto ws = std::make_unique<DockingContactWorkspace>();
    auto fast = std::make_unique<DockingContactResult>();
    auto full = std::make_unique<DockingContactResult>();
    ASSERT_EQ(StepDockingContact(params, bounded, *ws, in, dt, *fast), DockingContactStatus::kOk);
    ASSERT_EQ(StepDockingContact(params, searched, *ws, in, dt, *full), DockingContactStatus::kOk);
    EXPECT_EQ(fast->sweeps, 0) << c.aft;  // no search
    EXPECT_EQ(full->sweeps, 1) << c.aft;  // one swept test, clear
    EXPECT_EQ(searched.canopy_side[0], 0);
    EXPECT_EQ(bounded.canopy_side[0], 0);
    EXPECT_EQ(fast->substeps, full->substeps);
    EXPECT_EQ(fast->end_time_s, full->end_time_s);
    EXPECT_EQ(fast->basket_end.p_AD, full->basket_end.p_AD);
    EXPECT_EQ(fast->basket_end.R_AD, full->basket_end.R_AD);
    EXPECT_EQ(fast->basket_end.v_AD, full->basket_end.v_AD);
    EXPECT_EQ(fast->basket_end.w_AD_A, full->basket_end.w_AD_A);
    EXPECT_EQ(fast->probes_end[0].p_AP, full->probes_end[0].p_AP);
    EXPECT_EQ(fast->probes_end[0].v_AP, full->probes_end[0].v_AP);
    EXPECT_EQ(fast->probes_end[0].axis_A, full->probes_end[0].axis_A);
    EXPECT_EQ(fast->loads.impulse_A, full->loads.impulse_A);
    EXPECT_FALSE(full->probes[0].touched);
  }
}

TEST(DockingContact, FastProbeFromBeyondTheBasketsReachStillStrikes) {
  // 1.5 m aft of the rim at 100 m/s: clear of the basket at the frame's start, on the rim 15 ms
  // later; the bounds take the frame's travel, so the search runs and the strike is found
  const DockingContactParams params = DefaultParams();
  const double dt = 1.0 / 50.0;
  DockingContactInputs in = FarProbe(params, 1.5, params.basket.rim_radius, Vec3(100.0, 0, 0));
  in.probes[0].inverse_mass = 1.0 / 5.0;
  in.probes[0].p_AP.z() = 0.0;
  DockingContactState state;
  auto ws = std::make_unique<DockingContactWorkspace>();
  auto out = std::make_unique<DockingContactResult>();
  StepDockingContact(params, state, *ws, in, dt, *out);
  EXPECT_GT(out->sweeps, 0);
  EXPECT_TRUE(out->probes[0].touched);
  EXPECT_EQ(out->probes[0].first_feature, BasketFeature::kRim);
}

TEST(DockingContact, StepAllocatesNothing) {
  const DockingContactParams params = DefaultParams();
  DockingContactInputs in = RimStrike(params, 5.0, 2.0, 0.002);
  in.basket = FreeBasket();
  in.probes[0].inverse_mass = 0.0;
  DockingContactState state;
  auto ws = std::make_unique<DockingContactWorkspace>();
  auto out = std::make_unique<DockingContactResult>();
  const test::AllocationCounter counter;
  for (int f = 0; f < 10; ++f) {
    StepDockingContact(params, state, *ws, in, 1.0 / 50.0, *out);
    in.basket = out->basket_end;
    in.probes[0] = out->probes_end[0];
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(counter.mallocs(), 0u);
}

TEST(DockingContact, HandOverToAnImplicitHoseEndIsStableAtEveryRate) {
  // The phase-2 coupling in miniature: the hose end as a mass-spring-damper along x (the held
  // hose's catenary stiffness, aerodynamic damping), integrated implicitly (midpoint rule) at the
  // frame rate with the frame's mean contact force and the first-moment position correction; a
  // kinematic probe pushes into the seat and stops. Every rate must settle on the static
  // equilibrium k_c delta = K x and agree with the others.
  const DockingContactParams params = DefaultParams();
  const double m = 29.5;
  const double k_hose = 500.0;
  const double c_hose = 2.0 * 0.3 * std::sqrt(k_hose * m);  // damping ratio 0.3
  const double push = 0.3;                                  // [m/s] for 0.5 s
  const Vec3 start(-0.01, 0.0, 0.0);
  const double x_probe_end = start.x() + push * 0.5;
  const double x_static = x_probe_end / (1.0 + k_hose / params.coupling_stiffness);
  // settled: e^{-zeta omega t} at t = 6 s is 1e-3 of the 0.14 m travel, plus round-off
  constexpr double kSettledTol = 2e-4;  // [m]
  constexpr double kForceTol = 0.02;    // relative, the same residual on the force
  std::vector<double> finals;
  for (const double rate : kRates) {
    const double dt = 1.0 / rate;
    double x = 0.0;
    double v = 0.0;
    DockingContactInputs in;
    in.basket = FreeBasket();
    in.basket.mobility = RigidBasketMobility(m, Vec3::Zero(), Vec3(1.3, 1.0, 1.0).asDiagonal());
    in.probe_count = 1;
    ProbeMotion& p = in.probes[0];
    p.active = true;
    p.p_AP = start;
    DockingContactState state;
    auto ws = std::make_unique<DockingContactWorkspace>();
    auto out = std::make_unique<DockingContactResult>();
    double peak = 0.0;
    double force = 0.0;
    const int frames = static_cast<int>(std::round(6.0 / dt));
    for (int f = 0; f < frames; ++f) {
      const double t = f * dt;
      in.basket.p_AD = Vec3(x, 0.0, 0.0);
      in.basket.v_AD = Vec3(v, 0.0, 0.0);
      in.basket.w_AD_A.setZero();
      in.basket.R_AD.setIdentity();
      in.basket.a_free_AD = Vec3((-k_hose * x - c_hose * v) / m, 0.0, 0.0);
      p.v_AP = Vec3(t < 0.5 ? push : 0.0, 0.0, 0.0);
      p.p_AP = start + Vec3(push * std::min(t, 0.5), 0.0, 0.0);
      ASSERT_NE(StepDockingContact(params, state, *ws, in, dt, *out),
                DockingContactStatus::kBadInput);
      force = out->loads.force_A.x();
      peak = std::max(peak, std::abs(force));
      // implicit midpoint for m a + c v + k x = F over the frame, then the position correction
      // (S - J dt / 2) / m that makes the impulse's timing within the frame exact
      const double a11 = 1.0, a12 = -0.5 * dt;
      const double a21 = 0.5 * dt * k_hose / m, a22 = 1.0 + 0.5 * dt * c_hose / m;
      const double b1 = x + 0.5 * dt * v;
      const double b2 = v + dt * (force - k_hose * 0.5 * x - c_hose * 0.5 * v) / m;
      const double det = a11 * a22 - a12 * a21;
      const double x_new = (b1 * a22 - a12 * b2) / det;
      const double v_new = (a11 * b2 - a21 * b1) / det;
      x = x_new + (out->loads.impulse_moment_A.x() - 0.5 * dt * out->loads.impulse_A.x()) / m;
      v = v_new;
    }
    EXPECT_NEAR(x, x_static, kSettledTol) << rate << " Hz";
    EXPECT_NEAR(force / (k_hose * x_static), 1.0, kForceTol) << rate << " Hz";
    // no growth on the way: the largest force is the first impact's, below the undamped
    // peak v sqrt(k_c m) raised by the damping factor (1 + alpha v)
    EXPECT_LT(peak, push * std::sqrt(params.coupling_stiffness * m) * (1.0 + params.damping * push))
        << rate << " Hz";
    finals.push_back(x);
  }
  for (const double xf : finals) EXPECT_NEAR(xf, finals.back(), kSettledTol);
}

TEST(ContactForcesAt, SeatPushIsTheSpringDamperLaw) {
  // exact arithmetic on a few products
  constexpr double kTol = 1e-12;
  const DockingContactParams params = DefaultParams();
  std::array<ProbeMotion, kMaxDockingProbes> probes{};
  probes[0].active = true;
  const double depth = 0.002;
  probes[0].p_AP = Vec3(depth, 0.0, 0.0);  // 2 mm into the seat, on the axis
  const DockingContactState state;
  const ContactForces at_rest = ContactForcesAt(params, state, HeldBasket(), 1, probes);
  const double f = params.coupling_stiffness * depth;
  EXPECT_EQ(at_rest.contacts, 1);
  EXPECT_LT((at_rest.force_A - Vec3(f, 0.0, 0.0)).norm(), kTol * f);
  EXPECT_LT(at_rest.moment_A.norm(), kTol * f);
  EXPECT_LT((at_rest.on_probe_A[0] + at_rest.force_A).norm(), kTol * f);
  probes[0].v_AP = Vec3(0.7, 0.0, 0.0);  // still pushing in
  const ContactForces moving = ContactForcesAt(params, state, HeldBasket(), 1, probes);
  EXPECT_NEAR(moving.force_A.x(), f * (1.0 + params.damping * 0.7), kTol * f);
  EXPECT_LT(moving.power_W, 0.0);  // the probe pushes against it
}

TEST(ContactForcesAt, AgreesWithTheStepOverAVeryShortFrame) {
  // the step's sub-stepped impulse over h, divided by h, is the force law to O(h) (h = 1e-6 s,
  // the relative change of the force over it is ~ rate h / depth = 1e-3)
  constexpr double kTol = 2e-3;
  const DockingContactParams params = DefaultParams();
  DockingContactInputs in = RimStrike(params, 5.0, 1.0, -0.003);  // 3 mm into the rim
  in.probes[0].v_AP = Vec3(1.0, 0.2, 0.0);                        // with some slip
  const ContactForces f = ContactForcesAt(params, {}, in.basket, 1, in.probes);
  const double h = 1e-6;
  DockingContactState state;
  auto ws = std::make_unique<DockingContactWorkspace>();
  auto out = std::make_unique<DockingContactResult>();
  StepDockingContact(params, state, *ws, in, h, *out);
  EXPECT_LT((out->loads.force_A - f.force_A).norm(), kTol * f.force_A.norm());
}

TEST(ContactForcesAt, IntegratedFinelyItGivesTheClosedFormRebound) {
  // RK4 at 10 us on a ~10 ms contact: O(1e-12) error per unit; the closed form is exact
  constexpr double kTol = 1e-4;
  const DockingContactParams params = DefaultParams();
  const double mass = 1.0;
  const double v0 = 2.0;
  DockingContactInputs in = RimStrike(params, mass, v0, 0.001);
  Vec3 x = in.probes[0].p_AP;
  Vec3 v = in.probes[0].v_AP;
  auto accel = [&](const Vec3& xx, const Vec3& vv) {
    std::array<ProbeMotion, kMaxDockingProbes> p = in.probes;
    p[0].p_AP = xx;
    p[0].v_AP = vv;
    return Vec3(ContactForcesAt(params, {}, in.basket, 1, p).on_probe_A[0] / mass);
  };
  const double h = 1e-5;
  for (int i = 0; i < 4000; ++i) {
    const Vec3 k1v = accel(x, v), k1x = v;
    const Vec3 k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v), k2x = v + 0.5 * h * k1v;
    const Vec3 k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v), k3x = v + 0.5 * h * k2v;
    const Vec3 k4v = accel(x + h * k3x, v + h * k3v), k4x = v + h * k3v;
    x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
  }
  const double expected = HuntCrossleyRestitution(params.damping, v0) * v0;
  EXPECT_NEAR(-v.x() / expected, 1.0, kTol);
}

}  // namespace
}  // namespace aar
