#include "core/hose/galerkin.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "core/common/units.hpp"
#include "core/config/config.hpp"
#include "tests/exact/beam.hpp"
#include "tests/exact/hanging_chain.hpp"
#include "tests/exact/string.hpp"

namespace aar {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// the basis functions are the exact eigenfunctions: the Ritz matrices are diagonal up to the
// quadrature rounding of the Gram matrix (<= 1e-12, basis_test) scaled by the eigenvalue spread;
// the generalised eigen-solve adds n eps cond: 1e-10 relative covers both for n <= 30
constexpr double kExactByConstructionRelTol = 1e-10;

QuadratureVector Constant(const GalerkinProjector& p, double value) {
  return QuadratureVector::Constant(p.rule().size(), value);
}

TEST(Galerkin, MatricesAreSymmetricAndTheGramOfOnesIsTheIdentity) {
  const GalerkinProjector p(Basis::Bending(RootCondition::kClamped, 12));
  const ModalMatrix gram = p.WeightedGram(Constant(p, 1.0), 0);
  EXPECT_LT((gram - ModalMatrix::Identity(12, 12)).cwiseAbs().maxCoeff(), 1e-12);
  const ModalMatrix K = p.GeometricStiffness(p.ArcLengths(30.0), 30.0);
  EXPECT_EQ((K - K.transpose()).cwiseAbs().maxCoeff(), 0.0);
  const ModalMatrix tip = p.PointMass(1.0, 2.0);
  // clamped-free functions end at |B_k(1)| = 2, each to 16 beta eps (basis_test): m 2 2 (2 x that)
  const double tip_tol = 2.0 * 2.0 * 2.0 * 2.0 * 16.0 * p.basis().beta(5) * kEps;
  EXPECT_NEAR(std::abs(tip(3, 5)), 8.0, tip_tol);
}

TEST(Galerkin, TautStringFromTheStringBasisIsExact) {
  // T y'' = mu y'', fixed-free: the string basis are its modes, omega_k = (k - 1/2) pi c/L
  const double T = 1500.0, mu = 4.1, L = 30.0;
  const GalerkinProjector p(Basis::AxialFixedFree(24));
  const NaturalModes modes =
      SolveNaturalModes(p.GeometricStiffness(Constant(p, T), L), p.Mass(Constant(p, mu), L, 0.0));
  for (int k = 0; k < 24; ++k) {
    const double exact = exact::StringFrequency(k + 1, T, mu, L, 0.0);
    EXPECT_NEAR(modes.omega[k], exact, kExactByConstructionRelTol * exact) << k;
  }
}

TEST(Galerkin, TautStringWithAnEndMassConverges) {
  // every string function has B'(1) = 0 while the end mass needs T y'(L) = M omega^2 y(L): the
  // Ritz value converges from above like 1/n; the lowest mode within 0.5 % at 12 functions
  // (measured 1.2e-3)
  constexpr double kStringTipMassRelTol = 5e-3;
  const double T = 1500.0, mu = 4.1, L = 30.0, M = 29.5;
  double previous_error = INFINITY;
  for (int n : {4, 8, 12, 16, 24}) {
    const GalerkinProjector p(Basis::AxialFixedFree(n));
    const NaturalModes modes =
        SolveNaturalModes(p.GeometricStiffness(Constant(p, T), L), p.Mass(Constant(p, mu), L, M));
    const double exact = exact::StringFrequency(1, T, mu, L, M);
    const double error = modes.omega[0] / exact - 1.0;
    std::printf("string + end mass  n %2d  mode 1 rel. error %.3e\n", n, error);
    EXPECT_GE(error, -kExactByConstructionRelTol);  // Rayleigh–Ritz bounds from above
    EXPECT_LT(error, previous_error);
    if (n >= 12) {
      EXPECT_LT(error, kStringTipMassRelTol);
    }
    previous_error = error;
  }
}

TEST(Galerkin, AxialStiffnessOfTheStringBasisIsExact) {
  // EA u'' = mu u'', fixed-free bar: omega_k = (k - 1/2) pi sqrt(EA/mu)/L
  const double EA = 1e6, mu = 4.1, L = 30.0;
  const GalerkinProjector p(Basis::AxialFixedFree(12));
  const NaturalModes modes =
      SolveNaturalModes(p.AxialStiffness(Constant(p, EA), L), p.Mass(Constant(p, mu), L, 0.0));
  for (int k = 0; k < 12; ++k) {
    const double exact = (k + 0.5) * std::numbers::pi * std::sqrt(EA / mu) / L;
    EXPECT_NEAR(modes.omega[k], exact, kExactByConstructionRelTol * exact) << k;
  }
}

TEST(Galerkin, CantileverFromTheBeamBasisIsExact) {
  // bending only (no tension, no gravity): the beam basis are the modes of both root conditions
  const double EI = 30.0, mu = 4.1, L = 30.0;
  for (RootCondition root : {RootCondition::kClamped, RootCondition::kPinned}) {
    const GalerkinProjector p(Basis::Bending(root, 30));
    const NaturalModes modes =
        SolveNaturalModes(p.BendingStiffness(Constant(p, EI), L), p.Mass(Constant(p, mu), L, 0.0));
    for (int k = 0; k < 30; ++k) {
      if (root == RootCondition::kPinned && k == 0) {
        // rigid rotation: omega^2 = 0 up to rounding of the largest eigenvalue
        EXPECT_NEAR(modes.eigenvalue[0], 0.0, kExactByConstructionRelTol * modes.eigenvalue[29]);
        continue;
      }
      const double beta = root == RootCondition::kClamped ? exact::BeamClampedFreeRoot(k + 1)
                                                          : exact::BeamPinnedFreeRoot(k);
      const double exact = exact::BeamFrequency(beta, EI, mu, L);
      EXPECT_NEAR(modes.omega[k], exact, kExactByConstructionRelTol * exact) << k;
    }
  }
}

// hanging chain with the basket as end mass (default config: mu, L, drogue mass), gravity only
struct ChainErrors {
  double error[3];
};

ChainErrors HangingChainErrors(RootCondition root, int n) {
  const HoseConfig hose;
  const DrogueConfig drogue;
  const double L = hose.length_m, mu = hose.linear_density_kg_per_m, M = drogue.mass_kg;
  const exact::HangingChain chain{
      .length = L, .mu = mu, .tip_mass = M, .gravity = kStandardGravity};
  const auto exact_omega = chain.Frequencies(3);
  const GalerkinProjector p(Basis::Bending(root, n));
  const QuadratureVector s = p.ArcLengths(L);
  QuadratureVector tension(s.size());
  for (int i = 0; i < s.size(); ++i) tension[i] = chain.Tension(s[i]);
  const NaturalModes modes =
      SolveNaturalModes(p.GeometricStiffness(tension, L), p.Mass(Constant(p, mu), L, M));
  ChainErrors e{};
  for (int k = 0; k < 3; ++k) {
    e.error[k] = modes.omega[k] / exact_omega[static_cast<size_t>(k)] - 1.0;
  }
  return e;
}

// The lowest three transverse frequencies within 0.5 % at the default mode count
constexpr double kChainRelTol = 5e-3;
// the clamped basis forces y'(0) = 0 on a chain whose root slope is free: the Ritz error falls
// like C/n (measured n * error = 0.066, 0.089, 0.10 for modes 1..3 from n = 8 on); C = 0.12
constexpr double kClampedChainErrorTimesN = 0.12;

TEST(Galerkin, HangingChainWithTheBasketConvergesFromAbove) {
  const int n_default = HoseConfig{}.lateral_modes;
  for (RootCondition root : {RootCondition::kClamped, RootCondition::kPinned}) {
    ChainErrors previous{{INFINITY, INFINITY, INFINITY}};
    for (int n : {4, 8, 12, 16, 24, 32}) {
      const ChainErrors e = HangingChainErrors(root, n);
      std::printf("chain %s  n %2d  rel. error %.3e %.3e %.3e\n",
                  root == RootCondition::kClamped ? "clamped" : "pinned ", n, e.error[0],
                  e.error[1], e.error[2]);
      for (int k = 0; k < 3; ++k) {
        EXPECT_GE(e.error[k], -kExactByConstructionRelTol);
        EXPECT_LT(e.error[k], previous.error[k]);
        if (root == RootCondition::kPinned && n >= n_default) {
          EXPECT_LT(e.error[k], kChainRelTol) << k;
        }
        if (root == RootCondition::kClamped && n >= 8) {
          EXPECT_LT(e.error[k] * n, kClampedChainErrorTimesN) << k;
        }
      }
      previous = e;
    }
  }
}

TEST(Galerkin, CrossProductsBetweenBasesMatchClosedForms) {
  // int_0^1 sqrt(2) sin((j + 1/2) pi u) d/du[sqrt(2) sin((k + 1/2) pi u)] du: with a_j = (j + 1/2)
  // pi, 2 a_k int sin(a_j u) cos(a_k u) du = a_k [(1 - cos(a_j + a_k))/(a_j + a_k)
  // + (1 - cos(a_j - a_k))/(a_j - a_k)] (the second term 0 for j = k); 40 points for n = 6
  // integrate to rounding: 64 eps times the largest term
  const GalerkinProjector axial(Basis::AxialFixedFree(6));
  const GalerkinProjector other(Basis::Bending(RootCondition::kClamped, 5), axial.rule().size());
  const ModalMatrix P = axial.WeightedProduct(Constant(axial, 1.0), 0, axial, 1);
  for (int j = 0; j < 6; ++j) {
    for (int k = 0; k < 6; ++k) {
      const double aj = (j + 0.5) * std::numbers::pi, ak = (k + 0.5) * std::numbers::pi;
      double expected = ak * (1.0 - std::cos(aj + ak)) / (aj + ak);
      if (j != k) expected += ak * (1.0 - std::cos(aj - ak)) / (aj - ak);
      EXPECT_NEAR(P(j, k), expected, 64 * kEps * ak) << j << " " << k;
    }
  }
  const ModalMatrix X = axial.WeightedProduct(Constant(axial, 1.0), 1, other, 2);
  EXPECT_EQ(X.rows(), 6);
  EXPECT_EQ(X.cols(), 5);
}

TEST(Galerkin, RejectsMismatchedSamplesAndIndefiniteMass) {
  const GalerkinProjector p(Basis::AxialFixedFree(4), 20);
  EXPECT_THROW(p.WeightedGram(QuadratureVector::Ones(19), 0), std::invalid_argument);
  EXPECT_THROW(p.WeightedGram(QuadratureVector::Ones(20), 4), std::invalid_argument);
  EXPECT_THROW(SolveNaturalModes(ModalMatrix::Identity(4, 4), -ModalMatrix::Identity(4, 4)),
               std::invalid_argument);
}

}  // namespace
}  // namespace aar
