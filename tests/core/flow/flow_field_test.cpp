#include "core/flow/flow_field.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/units.hpp"
#include "core/config/model_params.hpp"
#include "tests/support/alloc_counter.hpp"
#include "tests/support/test_config.hpp"

namespace aar {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// a rotation and a sum of three terms: a few roundings of the 110 m/s free stream [m/s]
constexpr double kVelocityTol = 32.0 * kEps * 110.0;

// the default configuration with the receiver's bow wave on (its table loaded)
struct Fixture {
  Config config = test::TestConfig({"flow.receiver_bow_wave.enabled=true"});
  FlowFieldParams params = FlowFieldParamsFromConfig(config);
  std::unique_ptr<FlowFieldWorkspace> workspace = std::make_unique<FlowFieldWorkspace>();
};

// the per-step entry points promise not to throw
static_assert(noexcept(EvaluateFlowField(std::declval<const FlowFieldParams&>(),
                                         std::declval<FlowFieldWorkspace&>(),
                                         std::declval<const FlowFieldInputs&>(), {}, {}, {})));
static_assert(noexcept(WakeVortexVelocity(std::declval<const WakeVortexParams&>(),
                                          std::declval<const Vec3&>(), std::declval<const Vec3&>(),
                                          std::declval<const Vec3&>())));
static_assert(noexcept(SlipstreamVelocity(std::declval<const SlipstreamParams&>(),
                                          std::declval<const FreeStreamAxes&>(),
                                          std::declval<const Vec3&>())));

Vec3 HoseExit(const Config& c) {
  return {c.tanker.hose_exit_m[0], c.tanker.hose_exit_m[1], c.tanker.hose_exit_m[2]};
}

std::vector<Vec3> SomePoints() {
  return {Vec3(-30.0, 0.0, 0.0),  Vec3(-20.0, 11.4, 0.6), Vec3(-40.0, 15.0, 2.0),
          Vec3(-31.0, 12.4, 8.0), Vec3(20.0, -5.0, -3.0), Vec3(-60.0, -9.9, 1.5)};
}

TEST(FlowField, FreeStreamAloneInEachFrame) {
  Fixture f;
  f.params.tanker_wake_enabled = false;
  f.params.slipstream_enabled = false;
  const std::vector<Vec3> p = SomePoints();
  std::vector<Vec3> v(p.size());
  FlowFieldInputs in;
  in.alpha = 3.0 * kDegToRad;
  in.q_WT = QuatFromEuler(0.0, in.alpha, 0.4);  // level flight path, heading 0.4 rad
  for (const auto frame : {FlowFrame::kTanker, FlowFrame::kAir, FlowFrame::kWorld}) {
    in.frame = frame;
    ASSERT_EQ(EvaluateFlowField(f.params, *f.workspace, in, p, v, {}), FlowStatus::kOk);
    const double V = f.params.airspeed;
    Vec3 expected;
    if (frame == FlowFrame::kTanker) {
      expected = -V * Vec3(std::cos(in.alpha), 0.0, std::sin(in.alpha));
    } else if (frame == FlowFrame::kAir) {
      expected = Vec3(-V, 0.0, 0.0);  // -V x_A: A is the levelled heading frame
    } else {
      expected = -V * Vec3(std::cos(0.4), std::sin(0.4), 0.0);  // level: the air runs aft
    }
    for (const Vec3& vi : v) EXPECT_NEAR((vi - expected).norm(), 0.0, kVelocityTol);
  }
}

TEST(FlowField, AirFrameIsTheLevelledHeadingFrameForAnyAttitude) {
  Fixture f;
  const std::vector<Vec3> p = SomePoints();
  std::vector<Vec3> v_A(p.size()), v_W(p.size()), v_T(p.size());
  FlowFieldInputs in;
  in.alpha = 0.06;
  in.beta = -0.03;
  in.q_WT = QuatFromEuler(0.3, 0.1, -2.2);  // rolled, climbing, heading -2.2 rad
  in.frame = FlowFrame::kAir;
  ASSERT_EQ(EvaluateFlowField(f.params, *f.workspace, in, p, v_A, {}), FlowStatus::kOk);
  in.frame = FlowFrame::kWorld;
  ASSERT_EQ(EvaluateFlowField(f.params, *f.workspace, in, p, v_W, {}), FlowStatus::kOk);
  in.frame = FlowFrame::kTanker;
  ASSERT_EQ(EvaluateFlowField(f.params, *f.workspace, in, p, v_T, {}), FlowStatus::kOk);
  // A is W turned by the heading about the vertical: v_A = R_z(-psi) v_W, z unchanged
  const Mat3 R_AW = Eigen::AngleAxisd(2.2, Vec3::UnitZ()).toRotationMatrix();
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR((v_A[i] - R_AW * v_W[i]).norm(), 0.0, kVelocityTol);
    EXPECT_NEAR((v_A[i] - R_AW * (in.q_WT * v_T[i])).norm(), 0.0, kVelocityTol);
  }
}

TEST(FlowField, FreeStreamAxesAreRightHandedWithZAlongGravity) {
  const FreeStreamAxes a = MakeFreeStreamAxes(0.05, 0.02, QuatFromEuler(0.1, 0.07, 0.0));
  const Mat3 R = (Mat3() << a.x_S_T, a.y_S_T, a.z_S_T).finished();
  constexpr double kOrthoTol = 8.0 * kEps;
  EXPECT_NEAR((R.transpose() * R - Mat3::Identity()).norm(), 0.0, kOrthoTol);
  EXPECT_NEAR(R.determinant(), 1.0, kOrthoTol);
  // gravity lies in the x_A z_A plane, on the +z_A side
  const Vec3 g_T = QuatFromEuler(0.1, 0.07, 0.0).conjugate() * Vec3::UnitZ();
  EXPECT_NEAR(g_T.dot(a.y_S_T), 0.0, kOrthoTol);
  EXPECT_GT(g_T.dot(a.z_S_T), 0.0);
}

TEST(FlowField, TotalIsTheSumOfTheTermsAndSwitchesWork) {
  Fixture f;
  const std::vector<Vec3> p = SomePoints();
  std::vector<Vec3> v(p.size());
  std::vector<FlowTermIncrements> terms(p.size());
  FlowFieldInputs in;
  in.alpha = 2.0 * kDegToRad;
  in.q_WT = QuatFromEuler(0.0, in.alpha, 0.0);
  for (const auto frame : {FlowFrame::kTanker, FlowFrame::kAir, FlowFrame::kWorld}) {
    in.frame = frame;
    ASSERT_EQ(EvaluateFlowField(f.params, *f.workspace, in, p, v, terms), FlowStatus::kOk);
    for (std::size_t i = 0; i < p.size(); ++i) {
      Vec3 sum = Vec3::Zero();
      for (const Vec3& d : terms[i]) sum += d;
      EXPECT_NEAR((sum - v[i]).norm(), 0.0, kVelocityTol);
    }
  }
  // each switch removes exactly its own term
  in.frame = FlowFrame::kTanker;
  ASSERT_EQ(EvaluateFlowField(f.params, *f.workspace, in, p, v, terms), FlowStatus::kOk);
  const std::vector<FlowTermIncrements> all = terms;
  EXPECT_GT(all[1][kFlowSlipstream].norm(), 1.0);  // (-20, 11.4, 0.6) is in a slipstream
  EXPECT_GT(all[0][kFlowTankerWake].norm(), 1.0);  // downwash between the vortices
  f.params.slipstream_enabled = false;
  ASSERT_EQ(EvaluateFlowField(f.params, *f.workspace, in, p, v, terms), FlowStatus::kOk);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(terms[i][kFlowSlipstream], Vec3::Zero());
    EXPECT_EQ(terms[i][kFlowTankerWake], all[i][kFlowTankerWake]);
  }
  f.params.tanker_wake_enabled = false;
  ASSERT_EQ(EvaluateFlowField(f.params, *f.workspace, in, p, v, terms), FlowStatus::kOk);
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(v[i], all[i][kFlowFreeStream]);
}

// The receiver 40 m behind and 8 m below the tanker's reference point, nose 3 deg up, rolled
// and yawed a little against the tanker, flying at the tanker's speed.
FlowFieldInputs WithReceiver(const FlowFieldParams& params) {
  FlowFieldInputs in;
  in.alpha = 0.03;
  in.q_WT = QuatFromEuler(0.0, in.alpha, 0.0);
  in.receiver_present = true;
  in.p_TR = Vec3(-40.0, 12.0, 9.0);
  in.q_TR = QuatFromEuler(0.08, 0.02, -0.05);
  in.receiver_airspeed_mps = params.airspeed;
  in.receiver_alpha_rad = 0.05;
  in.receiver_beta_rad = 0.01;
  return in;
}

// Points of the table's box [m] (x 1..11, y -5..5, z -3.5..1.5 in R) and points outside it.
const std::vector<Vec3> kInsideBox_R = {Vec3(1.3, 0.2, 0.4), Vec3(3.0, 0.5, -0.5),
                                        Vec3(6.1, -2.2, 0.7), Vec3(10.2, 4.0, -3.0)};
const std::vector<Vec3> kOutsideBox_R = {Vec3(-2.0, 0.0, 0.0), Vec3(5.0, 6.0, 0.0),
                                         Vec3(5.0, 0.0, 2.5), Vec3(12.0, 0.0, 0.0)};

// The term rounds p_R = R_TR^T (p_T - p_TR) by a few eps of |p_T| <= 60 m; in the cells of these
// points (clear of the radome-tip node) the increments are below the 110 m/s free stream and
// vary over cells of >= 0.5 m, so the gradient is below 2 * 110 / 0.5 = 440 1/s; plus the
// rotation's few roundings of a value below 110 m/s [m/s]
constexpr double kBowWaveTol = 440.0 * 8.0 * kEps * 60.0 + 8.0 * kEps * 110.0;

TEST(FlowField, BowWaveIsTheTableLookupInReceiverAxes) {
  Fixture f;
  ASSERT_TRUE(f.params.bow_wave_enabled);
  const FlowFieldInputs in = WithReceiver(f.params);
  const Mat3 R_TR = in.q_TR.toRotationMatrix();
  std::vector<Vec3> p;
  for (const Vec3& p_R : kInsideBox_R) p.push_back(in.p_TR + R_TR * p_R);
  for (const Vec3& p_R : kOutsideBox_R) p.push_back(in.p_TR + R_TR * p_R);
  std::vector<Vec3> v(p.size());
  std::vector<FlowTermIncrements> terms(p.size());
  ASSERT_EQ(EvaluateFlowField(f.params, *f.workspace, in, p, v, terms), FlowStatus::kOk);
  double largest = 0.0;
  for (std::size_t i = 0; i < kInsideBox_R.size(); ++i) {
    const Vec3 dv_R = f.params.receiver_table->Increment_R(
        kInsideBox_R[i], in.receiver_airspeed_mps, in.receiver_alpha_rad, in.receiver_beta_rad);
    EXPECT_NEAR((terms[i][kFlowReceiverBowWave] - R_TR * dv_R).norm(), 0.0, kBowWaveTol) << i;
    largest = std::max(largest, dv_R.norm());
  }
  constexpr double kNoticeableIncrement = 0.1;  // the bow wave near the nose is m/s [m/s]
  EXPECT_GT(largest, kNoticeableIncrement);
  for (std::size_t i = kInsideBox_R.size(); i < p.size(); ++i) {
    EXPECT_EQ(terms[i][kFlowReceiverBowWave], Vec3::Zero()) << i;
  }
  // a receiver aligned with the tanker: the increment is the table's, unrotated
  FlowFieldInputs aligned = in;
  aligned.q_TR = Quat::Identity();
  for (std::size_t i = 0; i < kInsideBox_R.size(); ++i) p[i] = in.p_TR + kInsideBox_R[i];
  ASSERT_EQ(EvaluateFlowField(f.params, *f.workspace, aligned, p, v, terms), FlowStatus::kOk);
  for (std::size_t i = 0; i < kInsideBox_R.size(); ++i) {
    const Vec3 dv_R = f.params.receiver_table->Increment_R(
        kInsideBox_R[i], in.receiver_airspeed_mps, in.receiver_alpha_rad, in.receiver_beta_rad);
    EXPECT_NEAR((terms[i][kFlowReceiverBowWave] - dv_R).norm(), 0.0, kBowWaveTol) << i;
  }
}

TEST(FlowField, BowWaveIsZeroWithoutReceiverOrSwitchedOff) {
  Fixture f;
  FlowFieldInputs in = WithReceiver(f.params);
  std::vector<Vec3> p;
  for (const Vec3& p_R : kInsideBox_R) p.push_back(in.p_TR + in.q_TR * p_R);
  std::vector<Vec3> v(p.size());
  std::vector<FlowTermIncrements> with(p.size()), terms(p.size());
  ASSERT_EQ(EvaluateFlowField(f.params, *f.workspace, in, p, v, with), FlowStatus::kOk);
  ASSERT_GT(with[0][kFlowReceiverBowWave].norm(), 0.0);
  in.receiver_present = false;
  ASSERT_EQ(EvaluateFlowField(f.params, *f.workspace, in, p, v, terms), FlowStatus::kOk);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(terms[i][kFlowReceiverBowWave], Vec3::Zero());
    EXPECT_EQ(terms[i][kFlowTankerWake], with[i][kFlowTankerWake]);  // nothing else changes
  }
  in.receiver_present = true;
  f.params.bow_wave_enabled = false;
  ASSERT_EQ(EvaluateFlowField(f.params, *f.workspace, in, p, v, terms), FlowStatus::kOk);
  for (std::size_t i = 0; i < p.size(); ++i)
    EXPECT_EQ(terms[i][kFlowReceiverBowWave], Vec3::Zero());
}

// Turbulence: the default light Dryden generator switched on, in level flight at alpha.
struct TurbulenceFixture : Fixture {
  TurbulenceFixture() {
    params.turbulence_enabled = true;
    in.alpha = 0.04;
    in.q_WT = QuatFromEuler(0.0, in.alpha, 0.0);
    in.turbulence = &state;
  }
  DrydenState state = params.turbulence.MakeState();
  FlowFieldInputs in;
};

// a rotation of a gust below 10 m/s and the distance's rounding (a few eps of 60 m, i.e.
// 1e-13 samples of lag) times a change per sample below 10 m/s [m/s]
constexpr double kGustTol = 16.0 * kEps * 10.0 + 1e-13 * 10.0;

TEST(FlowField, TurbulenceGustIsRotatedFromFlightPathAxes) {
  TurbulenceFixture f;
  const double a = f.in.alpha;
  // level flight path, pitched by alpha: x_S_T = -(cos a, 0, sin a), z_S_T = (-sin a, 0, cos a)
  const Vec3 forward_T(std::cos(a), 0.0, std::sin(a));
  const Vec3 down_T(-std::sin(a), 0.0, std::cos(a));
  const std::vector<Vec3> p = {HoseExit(f.config), HoseExit(f.config) + Vec3(-20.0, 1.0, 5.0)};
  std::vector<Vec3> v(p.size());
  std::vector<FlowTermIncrements> terms(p.size());
  const std::vector<std::pair<Vec3, Vec3>> cases = {
      {Vec3(2.0, 0.0, 0.0), 2.0 * forward_T},      // u: along the flight path, forward
      {Vec3(0.0, 1.5, 0.0), 1.5 * Vec3::UnitY()},  // v: to the right
      {Vec3(0.0, 0.0, -3.0), -3.0 * down_T},       // w: down (here up)
  };
  for (const auto& [gust_G, expected_T] : cases) {
    std::fill(f.state.history.begin(), f.state.history.end(), gust_G);  // a uniform gust
    ASSERT_EQ(EvaluateFlowField(f.params, *f.workspace, f.in, p, v, terms), FlowStatus::kOk);
    for (std::size_t i = 0; i < p.size(); ++i) {
      EXPECT_NEAR((terms[i][kFlowTurbulence] - expected_T).norm(), 0.0, kGustTol) << gust_G;
    }
  }
}

TEST(FlowField, TurbulenceIsFrozenAlongTheFreeStream) {
  TurbulenceFixture f;
  const double V = f.params.airspeed;
  const double dt = f.params.turbulence.params().dt;
  constexpr int kSteps = 40;
  std::vector<Vec3> reference;  // the reference gust at each step, oldest first
  for (int k = 0; k < kSteps; ++k) {
    f.params.turbulence.Advance(f.state);
    reference.push_back(DrydenTurbulence::Gust(f.state));
  }
  const FreeStreamAxes s = MakeFreeStreamAxes(f.in.alpha, f.in.beta, f.in.q_WT);
  const Vec3 exit = HoseExit(f.config);
  // a point j V dt aft of the exit (and off the line: only the distance along x_S counts) sees
  // the gust of j steps ago
  std::vector<Vec3> p;
  std::vector<int> lag;
  for (int j = 0; j < kSteps; j += 3) {
    const double d = j * V * dt;
    p.push_back(exit + d * s.x_S_T);
    p.push_back(exit + d * s.x_S_T + 2.0 * s.y_S_T - 4.0 * s.z_S_T);
    lag.push_back(j);
    lag.push_back(j);
  }
  std::vector<Vec3> v(p.size());
  std::vector<FlowTermIncrements> terms(p.size());
  ASSERT_EQ(EvaluateFlowField(f.params, *f.workspace, f.in, p, v, terms), FlowStatus::kOk);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 g = reference[static_cast<std::size_t>(kSteps - 1 - lag[i])];
    const Vec3 expected_T = -g.x() * s.x_S_T - g.y() * s.y_S_T + g.z() * s.z_S_T;
    EXPECT_NEAR((terms[i][kFlowTurbulence] - expected_T).norm(), 0.0, kGustTol) << i;
    // and it is what the generator gives at that distance
    const Vec3 direct = f.params.turbulence.GustAft(f.state, lag[i] * V * dt);
    EXPECT_NEAR((direct - g).norm(), 0.0, kGustTol) << i;
  }
  // the gust changes along the hose (a failing delay would repeat the reference)
  EXPECT_GT((terms[0][kFlowTurbulence] - terms.back()[kFlowTurbulence]).norm(), 0.0);
}

TEST(FlowField, TurbulenceSwitchesAndStateChecks) {
  TurbulenceFixture f;
  const std::vector<Vec3> p = SomePoints();
  std::vector<Vec3> v(p.size());
  std::vector<FlowTermIncrements> terms(p.size());
  ASSERT_EQ(EvaluateFlowField(f.params, *f.workspace, f.in, p, v, terms), FlowStatus::kOk);
  EXPECT_GT(terms[0][kFlowTurbulence].norm(), 0.0);
  FlowFieldInputs no_state = f.in;
  no_state.turbulence = nullptr;
  ASSERT_EQ(EvaluateFlowField(f.params, *f.workspace, no_state, p, v, terms), FlowStatus::kOk);
  for (const auto& t : terms) EXPECT_EQ(t[kFlowTurbulence], Vec3::Zero());
  f.params.turbulence_enabled = false;
  ASSERT_EQ(EvaluateFlowField(f.params, *f.workspace, f.in, p, v, terms), FlowStatus::kOk);
  for (const auto& t : terms) EXPECT_EQ(t[kFlowTurbulence], Vec3::Zero());
  // a state of another generator (half the step: twice the history) is refused
  f.params.turbulence_enabled = true;
  const DrydenParams& dp = f.params.turbulence.params();
  const DrydenTurbulence other(
      DrydenParams::Make(dp.scales, dp.airspeed, 0.5 * dp.dt, dp.max_distance_m, dp.seed));
  const DrydenState foreign = other.MakeState();
  FlowFieldInputs bad = f.in;
  bad.turbulence = &foreign;
  EXPECT_EQ(EvaluateFlowField(f.params, *f.workspace, bad, p, v, terms),
            FlowStatus::kTurbulenceStateMismatch);
}

TEST(FlowField, EvaluationAllocatesNothingWithEverythingOn) {
  TurbulenceFixture f;
  ASSERT_TRUE(f.params.tanker_wake_enabled && f.params.slipstream_enabled &&
              f.params.bow_wave_enabled && f.params.turbulence_enabled);
  const FlowFieldInputs receiver = WithReceiver(f.params);
  f.in.receiver_present = true;
  f.in.p_TR = receiver.p_TR;
  f.in.q_TR = receiver.q_TR;
  f.in.receiver_airspeed_mps = receiver.receiver_airspeed_mps;
  std::vector<Vec3> p(kMaxFlowPoints);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double s = static_cast<double>(i);  // along the outer right slipstream, then the box
    p[i] = i < p.size() / 2 ? Vec3(10.0 - 0.5 * s, 9.9 + 0.01 * s, 0.9)
                            : f.in.p_TR + Vec3(1.0 + 0.07 * (s - 128.0), 0.5, -0.5);
  }
  std::vector<Vec3> v(p.size());
  std::vector<FlowTermIncrements> terms(p.size());
  for (const FlowFrame frame : {FlowFrame::kTanker, FlowFrame::kAir, FlowFrame::kWorld}) {
    f.in.frame = frame;
    test::AllocationCounter counter;
    const FlowStatus with_terms = EvaluateFlowField(f.params, *f.workspace, f.in, p, v, terms);
    const FlowStatus without = EvaluateFlowField(f.params, *f.workspace, f.in, p, v, {});
    f.params.turbulence.Advance(f.state);
    EXPECT_EQ(counter.count(), 0u);
    EXPECT_EQ(with_terms, FlowStatus::kOk);
    EXPECT_EQ(without, FlowStatus::kOk);
  }
  // every term did work somewhere
  for (int k = 0; k < kFlowTermCount; ++k) {
    double largest = 0.0;
    for (const auto& t : terms) largest = std::max(largest, t[static_cast<std::size_t>(k)].norm());
    EXPECT_GT(largest, 0.0) << FlowTermName(static_cast<FlowTerm>(k));
  }
}

TEST(FlowField, RejectsTooManyPointsAndMismatchedOutputs) {
  Fixture f;
  std::vector<Vec3> p(kMaxFlowPoints + 1, Vec3::Zero());
  std::vector<Vec3> v(p.size());
  EXPECT_EQ(EvaluateFlowField(f.params, *f.workspace, {}, p, v, {}), FlowStatus::kTooManyPoints);
  p.resize(3);
  EXPECT_EQ(EvaluateFlowField(f.params, *f.workspace, {}, p, v, {}), FlowStatus::kSizeMismatch);
  v.resize(3);
  std::vector<FlowTermIncrements> terms(2);
  EXPECT_EQ(EvaluateFlowField(f.params, *f.workspace, {}, p, v, terms), FlowStatus::kSizeMismatch);
  EXPECT_EQ(EvaluateFlowField(f.params, *f.workspace, {}, p, v, {}), FlowStatus::kOk);
}

// Seed §2.2 on Fig. 7: the wing-tip vortex and slipstream field "can be neglected at the
// position where air refuelling normally takes place i.e. at 5-10 m below the tanker aircraft
// (assuming a hose length of 30 m)". The drogue of the default 30 m hose hangs 5-10 m below the
// hose exit, trailing sqrt(30^2 - drop^2) aft (a straight hose: the farthest trail; a sagging
// hose trails less, which moves the drogue towards the wing, checked with 3 m less trail),
// within +-1 m laterally. The bound: the field's increment changes the direction of the
// relative wind by |dv|/V; below 5 % (3 deg) it is a small perturbation of the drogue's trim,
// of the order of light turbulence's velocity fluctuations at this speed (MIL-HDBK-1797 light:
// sigma of 1-2 m/s near 3 km), and the slipstream does not reach the drogue at all. The statement
// is about the tanker's field: the bow wave is on but no receiver is present (so it is zero)
// and the turbulence is off.
TEST(FlowField, Fig7TheTankerFieldIsSmallAtTheDrogue) {
  Fixture f;
  ASSERT_TRUE(f.params.bow_wave_enabled);
  ASSERT_FALSE(f.params.turbulence_enabled);
  const Vec3 exit(f.config.tanker.hose_exit_m[0], f.config.tanker.hose_exit_m[1],
                  f.config.tanker.hose_exit_m[2]);
  const double L = f.config.hose.length_m;
  std::vector<Vec3> p;
  for (double drop = 5.0; drop <= 10.0; drop += 1.0) {
    for (const double less_trail : {0.0, 3.0}) {
      for (const double lateral : {-1.0, 0.0, 1.0}) {
        const double trail = std::sqrt(L * L - drop * drop) - less_trail;
        p.push_back(exit + Vec3(-trail, lateral, drop));
      }
    }
  }
  std::vector<Vec3> v(p.size());
  std::vector<FlowTermIncrements> terms(p.size());
  ASSERT_EQ(EvaluateFlowField(f.params, *f.workspace, {}, p, v, terms), FlowStatus::kOk);
  double worst_wake = 0.0, worst_slip = 0.0, worst_total = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    worst_wake = std::max(worst_wake, terms[i][kFlowTankerWake].norm());
    worst_slip = std::max(worst_slip, terms[i][kFlowSlipstream].norm());
    worst_total = std::max(worst_total, (v[i] - terms[i][kFlowFreeStream]).norm());
  }
  const double V = f.params.airspeed;
  std::printf(
      "Fig. 7 check, drogue 5-10 m below the exit of a 30 m hose: |dv| wake <= %.3f m/s, "
      "slipstream <= %.3f m/s, total <= %.3f m/s = %.2f %% of V = %.0f m/s\n",
      worst_wake, worst_slip, worst_total, 100.0 * worst_total / V, V);
  for (std::size_t i = 0; i < p.size(); i += 6) {
    const Vec3 d = v[i] - terms[i][kFlowFreeStream];
    std::printf("  p_T = (%.1f, %.1f, %.1f) m: dv = (%.3f, %.3f, %.3f) m/s\n", p[i].x(), p[i].y(),
                p[i].z(), d.x(), d.y(), d.z());
  }
  constexpr double kSmallFractionOfFreeStream = 0.05;
  EXPECT_LT(worst_total, kSmallFractionOfFreeStream * V);
  EXPECT_EQ(worst_slip, 0.0);
  for (const auto& t : terms) EXPECT_EQ(t[kFlowReceiverBowWave], Vec3::Zero());
}

}  // namespace
}  // namespace aar
