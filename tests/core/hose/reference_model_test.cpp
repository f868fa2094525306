#include "core/hose/reference_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include <Eigen/Eigenvalues>

#include "core/drogue/basket_body.hpp"
#include "tests/exact/catenary.hpp"
#include "tests/exact/hanging_chain.hpp"

namespace aar {
namespace {

/// The default hose with its aerodynamic loads off, in a uniform stream along -x_A.
ReferenceModelParams AeroOffParams(int segments) {
  ReferenceModelParams p;
  p.steady.hose_aero.c_ft = 0.0;
  p.steady.hose_aero.c_fn = 0.0;
  p.bending_stiffness = 0.0;
  p.internal_damping = 0.0;
  p.segments = segments;
  return p;
}

ReferenceLoadsInput UniformStream(const SteadyStateParams& sp) {
  ReferenceLoadsInput in;
  in.air_A.fill(Vec3(-sp.airspeed, 0.0, 0.0));
  in.air_basket_A = Vec3(-sp.airspeed, 0.0, 0.0);
  in.density = sp.air.density;
  return in;
}

/// Largest distance [m] of the static nodes from the exact elastic catenary with the basket's
/// end force at the solved attitude; the root segment `root_share` l0 long (a reel's length),
/// the catenary of the hose's length L = l_r + (N - 1) l0.
double CatenaryError(int segments, double root_share = 1.0) {
  const ReferenceModelParams p = AeroOffParams(segments);
  ReferenceModel model(p);
  const double l_r = root_share * model.segment_length();
  model.SetRoot(l_r, 0.0);
  const SteadyStateResult steady = SolveFreeSteadyState(p.steady);
  EXPECT_TRUE(steady.ok()) << steady.message;
  std::vector<double> y = model.StateOnSteadyShape(steady);
  const ReferenceLoadsInput in = UniformStream(p.steady);
  const ReferenceAirSampler uniform = [&](const Vec3*, int count, Vec3* air) {
    std::fill(air, air + count, in.air_basket_A);
    return true;
  };
  const double residual = model.SolveStatic(uniform, in, y);
  constexpr double kStaticResidual = 1e-8;  // Newton converges to ~1e-10 m/s^2; 100x margin
  EXPECT_LT(residual, kStaticResidual);
  // the force the basket applies to the hose end: eq. (3) at the solved axis plus its weight
  const int n = model.segments();
  const DrogueAeroLoads aero =
      BasketCanopyAero(p.steady.drogue, p.canopy_offset, in.density, in.air_basket_A, Vec3::Zero(),
                       {model.Node(y.data(), n), Vec3::Zero(), model.Axis(y.data()), Vec3::Zero()});
  const Vec3 end_force =
      aero.force + Vec3(0.0, 0.0,
                        p.steady.gravity * (p.steady.drogue.mass + 0.5 * p.steady.linear_density *
                                                                       model.segment_length()));
  // the least segment tension is positive and below the root's (the hose's weight adds towards
  // the root)
  EXPECT_LT(model.LeastTension(y.data()), model.RootTension(y.data()));
  EXPECT_GT(model.LeastTension(y.data()), 0.0);
  exact::ElasticCatenary c;
  c.length = model.length();
  c.axial_stiffness = p.steady.axial_stiffness;
  // the hose weight of the lumped end node is counted in the end force, the rest as w (L - l0/2)
  c.weight_per_length = p.steady.linear_density * p.steady.gravity;
  c.end_horizontal = -end_force.x();
  c.end_vertical = end_force.z() - 0.5 * c.weight_per_length * model.segment_length();
  double worst = 0.0;
  for (int i = 1; i <= n; ++i) {
    const exact::CatenaryPoint e = exact::Catenary(c, l_r + (i - 1) * model.segment_length());
    const Vec3 x = model.Node(y.data(), i);
    worst = std::max(worst, std::hypot(-x.x() - e.x, x.z() - e.z) + std::abs(x.y()));
  }
  return worst;
}

TEST(ReferenceModel, AeroOffReproducesTheCatenaryAtSecondOrder) {
  const double e10 = CatenaryError(10);
  const double e20 = CatenaryError(20);
  const double e40 = CatenaryError(40);
  const double order = std::log2(e20 / e40);
  std::printf("[measured] catenary error N=10 %.3e N=20 %.3e N=40 %.3e m, order %.3f\n", e10, e20,
              e40, order);
  // lumping the weight at the nodes replaces each arc by its chord: an O(l0^2) shape error
  constexpr double kExpectedOrder = 2.0;
  constexpr double kOrderTolerance = 0.15;  // pre-asymptotic drift at N = 20..40
  EXPECT_NEAR(order, kExpectedOrder, kOrderTolerance);
  // chord-to-arc offset of a segment: sagitta kappa l0^2 / 8 with kappa <= w / H (the flattest
  // tension); summed over the hose's turn it stays below L kappa l0 / 8
  const double l0 = 30.0 / 40.0;
  const double kappa = 4.1 * 9.80665 / 900.0;
  const double kCatenaryBound = 30.0 * kappa * l0 / 8.0;
  EXPECT_LT(e40, kCatenaryBound);
}

TEST(ReferenceModel, AShortOrLongRootSegmentHangsOnTheCatenaryOfItsLength) {
  // the reel's root segment at the ends of its range before a node is taken in or paid out: its
  // strain, its node's mass and weight follow l_r, so the hose hangs on the catenary of
  // L = l_r + (N - 1) l0 with the fixed length's bound (the test above)
  const double l0 = 30.0 / 40.0;
  const double kappa = 4.1 * 9.80665 / 900.0;
  const double kCatenaryBound = 30.0 * kappa * l0 / 8.0;
  for (const double share : {0.5, 1.5}) {
    const double e = CatenaryError(40, share);
    std::printf("[measured] catenary error N=40, root segment %.1f l0: %.3e m\n", share, e);
    EXPECT_LT(e, kCatenaryBound) << share;
  }
}

/// The default hose on its free steady shape with every node moving (a velocity that varies
/// along the hose), and its state.
struct MovingHose {
  ReferenceModel model{ReferenceModelParams{}};
  std::vector<double> y;
  MovingHose() {
    const SteadyStateResult steady = SolveFreeSteadyState(model.params().steady);
    EXPECT_TRUE(steady.ok()) << steady.message;
    y = model.StateOnSteadyShape(steady);
    for (int i = 1; i <= model.segments(); ++i) {
      for (int k = 0; k < 3; ++k) {
        y[ReferenceModel::StateIndex(i, 3 + k)] = 0.1 * std::sin(0.7 * i + k);
      }
    }
  }
  [[nodiscard]] double Mass() const {
    double m = 0.0;
    for (int i = 0; i <= model.segments(); ++i) m += model.NodeMass(i);
    return m;
  }
};

TEST(ReferenceModel, ANodeTakenInAndPaidOutAgainKeepsTheNodesAndTheMass) {
  MovingHose h;
  ReferenceModel& model = h.model;
  const double mu = model.params().steady.linear_density;
  const double l0 = model.segment_length();
  const int n = model.segments();
  // round-off of summing N + 1 masses of O(mu l0) to O(mu L)
  const double kMassRoundOff = 4.0 * (n + 1) * std::numeric_limits<double>::epsilon() * mu * 30.0;
  EXPECT_NEAR(h.Mass(), mu * model.length(), kMassRoundOff);
  // taking in: the root segment at 0.45 l0 takes in the second one
  model.SetRoot(0.45 * l0, -1.0);
  const std::vector<double> before = h.y;
  ASSERT_TRUE(model.TakeInRootNode(h.y));
  EXPECT_EQ(model.segments(), n - 1);
  EXPECT_DOUBLE_EQ(model.root_length(), 1.45 * l0);
  EXPECT_NEAR(model.length(), 0.45 * l0 + (n - 1) * l0, kMassRoundOff / mu);
  EXPECT_NEAR(h.Mass(), mu * model.length(), kMassRoundOff);
  ASSERT_EQ(h.y.size(), static_cast<std::size_t>(model.size()));
  // every node but the one taken in, and the basket, exactly where and as fast as they were
  EXPECT_TRUE(std::equal(h.y.begin(), h.y.end(), before.begin() + 6));
  // paying out at 1.55 l0: a node on the root segment, l0 from node 1
  model.SetRoot(1.55 * l0, 1.0);
  const Vec3 x1 = model.Node(h.y.data(), 1);
  const Vec3 v1 = model.NodeVelocity(h.y.data(), 1);
  const std::vector<double> taken_in = h.y;
  ASSERT_TRUE(model.PayOutRootNode(h.y));
  EXPECT_EQ(model.segments(), n);
  EXPECT_NEAR(model.root_length(), 0.55 * l0, kMassRoundOff / mu);
  EXPECT_NEAR(h.Mass(), mu * model.length(), kMassRoundOff);
  EXPECT_TRUE(std::equal(taken_in.begin(), taken_in.end(), h.y.begin() + 6));
  // on the straight root segment, its share of the way out, moving as the segment's point
  constexpr double kOnSegment = 1e-12;  // [m, m/s]: round-off of the interpolation
  EXPECT_LT((model.Node(h.y.data(), 1) - x1 * (0.55 / 1.55)).norm(), kOnSegment);
  EXPECT_LT((model.NodeVelocity(h.y.data(), 1) - v1 * (0.55 / 1.55)).norm(), kOnSegment);
  // neither below two segments nor with less than a segment's length at the root
  ReferenceModelParams two;
  two.segments = 2;
  ReferenceModel short_hose(two);
  std::vector<double> y2(static_cast<std::size_t>(short_hose.size()), 0.0);
  EXPECT_FALSE(short_hose.TakeInRootNode(y2));
  EXPECT_FALSE(short_hose.PayOutRootNode(y2));  // l_r = l0
  EXPECT_EQ(short_hose.segments(), 2);
}

TEST(ReferenceModel, TheReelRateLoadsTheRootThroughItsStrainRate) {
  // the reel moving unstretched hose through the exit at rate L' strains the root segment at
  // -L' |d_1| / l_r^2: the root tension falls linearly in L' by RootTensionPerReelRate
  MovingHose h;
  ReferenceModel& model = h.model;
  const double l_r = 0.8 * model.segment_length();
  model.SetRoot(l_r, 0.0);
  const double t0 = model.RootTension(h.y.data());
  const double a = model.RootTensionPerReelRate(h.y.data());
  const Vec3 d1 = model.Node(h.y.data(), 1);
  const ReferenceModelParams& p = model.params();
  const double w = l_r / (l_r + model.segment_length());
  EXPECT_DOUBLE_EQ(
      a, (1.0 + w) * p.steady.axial_stiffness * p.internal_damping * d1.norm() / (l_r * l_r));
  constexpr double kRate = 1.5;  // [m/s]
  model.SetRoot(l_r, -kRate);
  // round-off of O(1e3) N tensions
  constexpr double kTensionRoundOff = 1e-9;  // [N]
  EXPECT_NEAR(model.RootTension(h.y.data()), t0 + a * kRate, kTensionRoundOff);
}

/// Lowest three transverse angular frequencies [rad/s] of the hose hanging vertically (no air)
/// with the basket as its end mass, from the eigenvalues of the linearised dy/dt.
std::array<double, 3> HangingFrequencies(int segments) {
  ReferenceModelParams p = AeroOffParams(segments);
  p.steady.drogue.cg_offset = 0.0;
  // the exact chain is inextensible: a strain of 1e-6 shifts omega by 5e-7, far below the
  // discretisation error (at EA = 1e6 N the 9e-4 mean strain would lengthen it by 0.09 %)
  p.steady.axial_stiffness = 1e9;
  const ReferenceModel model(p);
  const int n = model.size();
  std::vector<double> y(static_cast<std::size_t>(n), 0.0);
  const double w = p.steady.linear_density * p.steady.gravity;
  const double m = p.steady.drogue.mass;
  const double l0 = model.segment_length();
  double z = 0.0;
  for (int i = 1; i <= segments; ++i) {
    // segment i carries the basket and the hose nodes below it
    const double tension = p.steady.gravity * m + w * (p.steady.length - (i - 0.5) * l0);
    z += l0 * (1.0 + tension / p.steady.axial_stiffness);
    y[ReferenceModel::StateIndex(i, 2)] = z;
  }
  y[ReferenceModel::StateIndex(segments + 1, 0)] = -1.0;  // basket axis horizontal, no air
  ReferenceLoadsInput still;
  still.air_A.fill(Vec3::Zero());
  still.density = 0.0;
  const ReferenceAirSampler none = [](const Vec3*, int count, Vec3* air) {
    std::fill(air, air + count, Vec3::Zero());
    return true;
  };
  model.SolveStatic(none, still, y);
  Eigen::MatrixXd jac(n, n);
  std::vector<double> yp = y, fp(y.size()), fm(y.size());
  constexpr double kStep = 1e-6;
  for (int c = 0; c < n; ++c) {
    const auto cc = static_cast<std::size_t>(c);
    yp[cc] = y[cc] + kStep;
    model.Derivative(yp.data(), still, fp.data());
    yp[cc] = y[cc] - kStep;
    model.Derivative(yp.data(), still, fm.data());
    yp[cc] = y[cc];
    for (int r = 0; r < n; ++r) {
      const auto rr = static_cast<std::size_t>(r);
      jac(r, c) = (fp[rr] - fm[rr]) / (2.0 * kStep);
    }
  }
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(jac, false);
  std::vector<double> omegas;
  for (int i = 0; i < n; ++i) {
    const double im = solver.eigenvalues()(i).imag();
    if (im > 1e-3) omegas.push_back(im);
  }
  std::sort(omegas.begin(), omegas.end());
  // each transverse mode twice (x and y); the lowest six are the first three pairs
  return {omegas[0], omegas[2], omegas[4]};
}

TEST(ReferenceModel, HangingChainFrequenciesConvergeToBessel) {
  const ReferenceModelParams p = AeroOffParams(10);
  const exact::HangingChain chain{p.steady.length, p.steady.linear_density, p.steady.drogue.mass,
                                  p.steady.gravity};
  const std::vector<double> exact_omega = chain.Frequencies(3);
  const std::array<double, 3> coarse = HangingFrequencies(20);
  const std::array<double, 3> fine = HangingFrequencies(40);
  for (int k = 0; k < 3; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const double e20 = std::abs(coarse[kk] / exact_omega[kk] - 1.0);
    const double e40 = std::abs(fine[kk] / exact_omega[kk] - 1.0);
    std::printf("[measured] chain mode %d exact %.6f N=20 %.6f N=40 %.6f rad/s, order %.2f\n",
                k + 1, exact_omega[kk], coarse[kk], fine[kk], std::log2(e20 / e40));
    // lumped string: omega_h / omega = 1 - (omega l0 / c)^2 / 24 + ..., c = sqrt(T/mu) >= sqrt(m g
    // / mu): relative error below (omega l0)^2 mu / (24 m g), doubled for the varying tension
    const double l0 = p.steady.length / 40.0;
    const double kRelativeBound = 2.0 * std::pow(exact_omega[kk] * l0, 2) *
                                  p.steady.linear_density /
                                  (24.0 * p.steady.drogue.mass * p.steady.gravity);
    EXPECT_LT(e40, kRelativeBound) << "mode " << k + 1;
    constexpr double kExpectedOrder = 2.0;  // the lumped string's O(l0^2) dispersion
    constexpr double kOrderTolerance = 0.15;
    EXPECT_NEAR(std::log2(e20 / e40), kExpectedOrder, kOrderTolerance) << "mode " << k + 1;
  }
}

}  // namespace
}  // namespace aar
