#include "core/hose/modal_remainder.hpp"

#include <array>
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "core/config/model_params.hpp"
#include "tests/support/alloc_counter.hpp"
#include "tests/support/test_config.hpp"

namespace aar {
namespace {

// Machine epsilon of double [-].
constexpr double kEps = 2.220446049250313e-16;

/// The default model with the given number of lateral functions.
ModalModel DefaultModel(int lateral_functions) {
  ModalModelParams p = ModalModelParamsFromConfig(test::TestConfig());
  p.lateral_functions = lateral_functions;
  return ModalModel(p, SolveFreeSteadyState(p.steady));
}

/// A state of the size of `m` with coordinates of order `scale` [m, rad] and rates of order
/// 3 `scale` [m/s, rad/s], seeded.
void RandomState(const ModalModel& m, double scale, unsigned seed, CoordinateVector& q,
                 CoordinateVector& v) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  q.resize(m.size());
  v.resize(m.size());
  for (int i = 0; i < m.size(); ++i) {
    q(i) = scale * u(gen);
    v(i) = 3.0 * scale * u(gen);
  }
}

/// The steady air with a seeded gust of a few m/s at every point, a turning, accelerating frame
/// and a contact load on the basket.
ModalLoadsInput DisturbedInput(const ModalModel& m, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ModalLoadsInput in = m.steady_air();
  for (int i = 0; i < m.points(); ++i) {
    in.air_A[static_cast<std::size_t>(i)] += 3.0 * Vec3(u(gen), u(gen), u(gen));
  }
  in.air_basket_A += Vec3(1.0, -2.0, 0.5);
  in.a_origin_A = Vec3(0.3, -1.2, 2.0);
  in.w_A = Vec3(0.0, 0.0, 0.024);
  in.dw_A = Vec3(0.0, 0.0, 0.05);
  in.contact_force_A = Vec3(-40.0, 10.0, 5.0);
  in.contact_point_A = Vec3(0.3, 0.1, -0.05);
  return in;
}

// Same formulas with the sums over the points in another order (vector form): a few eps of the
// largest term, which for positions is |r| ~ 30 m and for forces the steady loads ~ 1e3 N; the
// bound 1e3 eps covers the 64-term sums and the cancellation against Q_a(0, 0).
constexpr double kSameFormulaRel = 1e3 * kEps;

TEST(ModalRemainder, KinematicsAreTheModelsShape) {
  for (const int lateral : {12, 24}) {
    const ModalModel m = DefaultModel(lateral);
    const ModalRemainder remainder(m);
    ModalRemainderWorkspace ws;
    ModalShape shape;
    CoordinateVector q, v;
    RandomState(m, 0.5, 7u, q, v);
    m.Shape(q.data(), v.data(), shape, false);
    remainder.Kinematics(q.data(), v.data(), ws);
    const double length = m.length();
    for (int i = 0; i < m.points(); ++i) {
      const auto k = static_cast<std::size_t>(i);
      EXPECT_LT((ModalRemainder::Point(ws, i) - shape.r[k]).norm(), kSameFormulaRel * length);
      const Vec3 dr(ws.dr_ds[0](i), ws.dr_ds[1](i), ws.dr_ds[2](i));
      const Vec3 r_dot(ws.r_dot[0](i), ws.r_dot[1](i), ws.r_dot[2](i));
      EXPECT_LT((dr - shape.dr_ds[k]).norm(), kSameFormulaRel);
      EXPECT_LT((r_dot - shape.r_dot[k]).norm(), kSameFormulaRel * length);
    }
    EXPECT_LT((ws.x0 - shape.x0).norm(), kSameFormulaRel * length);
    EXPECT_LT((ws.x0_dot - shape.x0_dot).norm(), kSameFormulaRel * length);
    EXPECT_EQ(ws.axis_D, shape.axis_D);
    EXPECT_EQ(ws.omega_D, shape.omega_D);
    ModalRemainderWorkspace positions;
    remainder.Positions(q.data(), positions);
    for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(positions.r[c], ws.r[c]);
    EXPECT_EQ(positions.x0, ws.x0);
    ModalRemainderWorkspace basket;
    remainder.Coupling(q.data(), v.data(), basket);
    EXPECT_EQ(basket.x0, ws.x0);
    EXPECT_EQ(basket.x0_dot, ws.x0_dot);
    EXPECT_EQ(basket.axis_D, ws.axis_D);
    EXPECT_EQ(basket.omega_D, ws.omega_D);
  }
}

TEST(ModalRemainder, SinglePrecisionKinematicsRoundOnlyTheDepartures) {
  // in float each departure (displacement, slope change, velocity) is a sum of n - 2 products
  // A_ij x_j with x_j and A_ij rounded to float: its error is below (n - 1) u sum_j |A_ij x_j|
  // (u = FLT_EPSILON / 2 per rounding; FLT_EPSILON taken, twice that), and adding the steady
  // value in double rounds once more, eps |r|; the columns A_ij are the double kinematics of the
  // unit coordinates less the steady shape. The basket and its axes stay in double (equal).
  constexpr double kFloatEps = 1.1920929e-7;
  for (const int lateral : {12, 24}) {
    SCOPED_TRACE(lateral);
    const ModalModel m = DefaultModel(lateral);
    const ModalRemainder exact(m);
    const ModalRemainder single(m, true);
    EXPECT_FALSE(exact.single_precision());
    EXPECT_TRUE(single.single_precision());
    const int n = m.size();
    const int nq = m.points();
    const CoordinateVector zero = CoordinateVector::Zero(n);
    ModalRemainderWorkspace steady;
    exact.Kinematics(zero.data(), zero.data(), steady);
    CoordinateVector q, v;
    RandomState(m, 0.5, 5u, q, v);
    // sum_j |A_ij q_j| (positions, slopes) and sum_j |A_ij v_j| (velocities), per component
    std::array<Eigen::ArrayXd, 3> bound_r, bound_s, bound_v;
    for (auto* b : {&bound_r, &bound_s, &bound_v}) {
      for (Eigen::ArrayXd& a : *b) a = Eigen::ArrayXd::Zero(nq);
    }
    ModalRemainderWorkspace column;
    for (int j = 0; j < n - 2; ++j) {
      CoordinateVector unit = zero;
      unit(j) = 1.0;
      exact.Kinematics(unit.data(), unit.data(), column);
      for (std::size_t c = 0; c < 3; ++c) {
        bound_r[c] += std::abs(q(j)) * (column.r[c] - steady.r[c]).array().abs();
        bound_s[c] += std::abs(q(j)) * (column.dr_ds[c] - steady.dr_ds[c]).array().abs();
        bound_v[c] += std::abs(v(j)) * column.r_dot[c].array().abs();
      }
    }
    ModalRemainderWorkspace a, b;
    exact.Kinematics(q.data(), v.data(), a);
    single.Kinematics(q.data(), v.data(), b);
    const double rounds = (n - 1) * kFloatEps;
    for (std::size_t c = 0; c < 3; ++c) {
      for (int i = 0; i < nq; ++i) {
        EXPECT_LE(std::abs(b.r[c](i) - a.r[c](i)),
                  rounds * bound_r[c](i) + 2.0 * kEps * std::abs(a.r[c](i)));
        EXPECT_LE(std::abs(b.dr_ds[c](i) - a.dr_ds[c](i)),
                  rounds * bound_s[c](i) + 2.0 * kEps * std::abs(a.dr_ds[c](i)));
        EXPECT_LE(std::abs(b.r_dot[c](i) - a.r_dot[c](i)), rounds * bound_v[c](i));
      }
      EXPECT_GT((b.r[c] - a.r[c]).cwiseAbs().maxCoeff(), 0.0);  // it is the float path
    }
    EXPECT_EQ(b.x0, a.x0);
    EXPECT_EQ(b.x0_dot, a.x0_dot);
    EXPECT_EQ(b.axis_D, a.axis_D);
    EXPECT_EQ(b.omega_D, a.omega_D);
  }
}

TEST(ModalRemainder, ForcesAreTheModelsRemainder) {
  for (const int lateral : {12, 24}) {
    SCOPED_TRACE(lateral);
    const ModalModel m = DefaultModel(lateral);
    const ModalRemainder remainder(m);
    ModalRemainderWorkspace ws;
    ModalShape shape;
    CoordinateVector q, v;
    RandomState(m, 0.5, 11u, q, v);
    ModalLoadsInput in = DisturbedInput(m, 3u);
    m.Shape(q.data(), v.data(), shape, false);
    m.FrameAndContactForces(shape, in, in.frame_forces.data());
    CoordinateVector expected(m.size());
    m.Remainder(q.data(), v.data(), in, shape, expected.data());
    // the scale of the terms: the steady aerodynamic forces
    const double scale = m.steady_aero_forces().cwiseAbs().maxCoeff();

    // aerodynamic part with the linear part added, and the frame's forces held from outside
    CoordinateVector fast(m.size());
    remainder.Kinematics(q.data(), v.data(), ws);
    remainder.Forces(ws, in, false, fast.data());
    remainder.AddLinearPart(q.data(), v.data(), fast.data());
    fast += in.frame_forces.head(m.size());
    EXPECT_LT((fast - expected).cwiseAbs().maxCoeff(), kSameFormulaRel * scale);

    // aerodynamic and frame loads in one projection
    CoordinateVector fused(m.size());
    remainder.Forces(ws, in, true, fused.data());
    remainder.AddLinearPart(q.data(), v.data(), fused.data());
    EXPECT_LT((fused - expected).cwiseAbs().maxCoeff(), kSameFormulaRel * scale);
  }
}

TEST(ModalRemainder, VanishesAtTheSteadyState) {
  // q = 0 in the steady air of an inertial frame: Q_a(0, 0; v_0) - Q_a(0, 0; v_0) exactly
  const ModalModel m = DefaultModel(12);
  const ModalRemainder remainder(m);
  ModalRemainderWorkspace ws;
  const CoordinateVector zero = CoordinateVector::Zero(m.size());
  CoordinateVector out(m.size());
  remainder.Kinematics(zero.data(), zero.data(), ws);
  remainder.Forces(ws, m.steady_air(), true, out.data());
  const double scale = m.steady_aero_forces().cwiseAbs().maxCoeff();
  EXPECT_LT(out.cwiseAbs().maxCoeff(), kSameFormulaRel * scale);
}

TEST(ModalRemainder, EvaluationsAllocateNothing) {
  const ModalModel m = DefaultModel(12);
  const ModalRemainder remainder(m);
  ModalRemainderWorkspace ws;
  CoordinateVector q, v;
  RandomState(m, 0.5, 5u, q, v);
  const ModalLoadsInput in = DisturbedInput(m, 9u);
  CoordinateVector out(m.size());
  test::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) {
    remainder.Kinematics(q.data(), v.data(), ws);
    remainder.Forces(ws, in, true, out.data());
    remainder.AddLinearPart(q.data(), v.data(), out.data());
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(counter.mallocs(), 0u);  // Eigen's temporaries included
}

}  // namespace
}  // namespace aar
