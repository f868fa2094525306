#include "core/hose/normal_mode_basis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "core/common/units.hpp"
#include "core/hose/galerkin.hpp"
#include "tests/exact/beam.hpp"
#include "tests/exact/hanging_chain.hpp"

namespace aar {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// Gram matrix by 128-point Gauss–Legendre of polynomials of degree <= 2 * 98 < 255 is exact, so
// only the rounding of the sampled values counts: pinned, sum_a |C_a psi_a| ~ |Psi|: 1e-12 (as
// the closed-form bases); clamped, u^2 and u^3 overlap the Shen functions and the coefficients
// cancel by ~1e2 (sum |C_a psi_a| ~ 1e2 |Psi|, measured Gram error 3e-12): 1e-11
constexpr double kOrthonormalTol = 1e-12;
constexpr double kClampedOrthonormalTol = 1e-11;
// The lowest three transverse frequencies within 0.5 %
constexpr double kChainRelTol = 5e-3;
// normal modes of the chain itself (pinned, EI = 0): the inner polynomials resolve the entire
// functions J0(c sqrt(xi)) to rounding; eigenvalues of a 96 x 96 pencil to cond * eps: 1e-9
constexpr double kSpectralRelTol = 1e-9;

// the default hose and basket (config/c130_gripen.yaml)
constexpr double kHoseLength_m = 30.0;
constexpr double kHoseDensity_kg_per_m = 4.1;
constexpr double kBasketMass_kg = 29.5;
constexpr double kHoseEI_N_m2 = 30.0;

TransverseOperator DefaultChain(double EI) {
  const double L = kHoseLength_m, mu = kHoseDensity_kg_per_m, M = kBasketMass_kg;
  TransverseOperator op;
  op.length = L;
  op.tip_mass = M;
  op.mu = [mu](double) { return mu; };
  op.tension = [=](double s) { return kStandardGravity * (mu * (L - s) + M); };
  op.EI = [EI](double) { return EI; };
  return op;
}

exact::HangingChain ExactChain() {
  return {.length = kHoseLength_m,
          .mu = kHoseDensity_kg_per_m,
          .tip_mass = kBasketMass_kg,
          .gravity = kStandardGravity};
}

// Galerkin frequencies of the operator on `basis` (the same assembly as the modal model)
NaturalModes GalerkinModes(const Basis& basis, const TransverseOperator& op) {
  const GalerkinProjector p(basis);
  const QuadratureVector s = p.ArcLengths(op.length);
  QuadratureVector mu(s.size()), T(s.size()), EI(s.size());
  for (int i = 0; i < s.size(); ++i) {
    mu[i] = op.mu(s[i]);
    T[i] = op.tension(s[i]);
    EI[i] = op.EI(s[i]);
  }
  const ModalMatrix K = p.GeometricStiffness(T, op.length) + p.BendingStiffness(EI, op.length);
  return SolveNaturalModes(K, p.Mass(mu, op.length, op.tip_mass));
}

TEST(NormalModeBasis, InnerPolynomialsSatisfyTheRootCondition) {
  InnerValues psi;
  EvaluateInnerPolynomials(RootCondition::kClamped, kMaxInnerFunctions, 0.0, psi);
  for (int a = 0; a < kMaxInnerFunctions; ++a) {
    // Shen's combination cancels P_m(-1) = (-1)^m terms of size O(1) and P_m'(-1) of O(m^2)
    EXPECT_NEAR(psi.b[a], 0.0, 64 * kEps) << a;
    EXPECT_NEAR(psi.d1[a], 0.0, 64 * kEps * (a + 1.0) * (a + 1.0)) << a;
  }
  EvaluateInnerPolynomials(RootCondition::kPinned, kMaxInnerFunctions, 0.0, psi);
  for (int a = 0; a < kMaxInnerFunctions; ++a) EXPECT_NEAR(psi.b[a], 0.0, 64 * kEps) << a;
}

TEST(NormalModeBasis, IsOrthonormal) {
  for (RootCondition root : {RootCondition::kClamped, RootCondition::kPinned}) {
    const Basis basis = NormalModeBasis(root, 24, DefaultChain(30.0));
    ASSERT_EQ(basis.family(), BasisFamily::kNormalModes);
    const QuadratureRule rule = GaussLegendre(kMaxQuadraturePoints, 0.0, 1.0);
    const BasisSamples s = basis.Sample(rule.nodes);
    const ModalMatrix gram = s.b.transpose() * rule.weights.asDiagonal() * s.b;
    const double error = (gram - ModalMatrix::Identity(24, 24)).cwiseAbs().maxCoeff();
    std::printf("normal-mode basis %s: orthonormality error %.2e\n",
                root == RootCondition::kClamped ? "clamped" : "pinned", error);
    EXPECT_LT(error, root == RootCondition::kClamped ? kClampedOrthonormalTol : kOrthonormalTol);
    // the root condition carries over
    const BasisValue at_root = basis.Evaluate(5, 0.0);
    EXPECT_NEAR(at_root.b, 0.0, kClampedOrthonormalTol);
    if (root == RootCondition::kClamped) {
      // slope: the value's tolerance times the inner polynomials' slope growth O(n_inner^2)
      EXPECT_NEAR(at_root.d1, 0.0,
                  kClampedOrthonormalTol * kMaxInnerFunctions * kMaxInnerFunctions);
    }
  }
}

TEST(NormalModeBasis, HangingChainWithTheBasketIsResolvedAtEveryCount) {
  const auto exact_omega = ExactChain().Frequencies(3);
  for (int n : {4, 8, 12, 16, 24}) {
    const NaturalModes modes = GalerkinModes(
        NormalModeBasis(RootCondition::kPinned, n, DefaultChain(0.0)), DefaultChain(0.0));
    std::printf("chain, normal-mode basis (pinned, EI 0)  n %2d  rel. error", n);
    for (int k = 0; k < 3; ++k) {
      const double error = modes.omega[k] / exact_omega[static_cast<size_t>(k)] - 1.0;
      std::printf(" %.2e", error);
      EXPECT_NEAR(error, 0.0, kSpectralRelTol) << n << " " << k;
    }
    std::printf("\n");
  }
}

TEST(NormalModeBasis, ClampedHoseWithSmallBendingStiffnessIsNearTheChain) {
  // the default hose (EI = 30 N m^2, clamped root) is a chain plus a root boundary layer of width
  // delta = sqrt(EI/T(0)) = 0.14 m: the frequencies rise by O(delta/L) = 0.5 %, so the chain is
  // matched within kChainRelTol; the converged (n_inner = 96) discretisation is reproduced by n
  // functions to the eigen-solve rounding
  const TransverseOperator op = DefaultChain(kHoseEI_N_m2);
  const auto exact_omega = ExactChain().Frequencies(3);
  const Basis reference = NormalModeBasis(RootCondition::kClamped, 24, op);
  for (int n : {4, 8, 12, 16, 24}) {
    const Basis basis = NormalModeBasis(RootCondition::kClamped, n, op);
    const NaturalModes modes = GalerkinModes(basis, op);
    std::printf("clamped hose EI 30, normal-mode basis  n %2d  rel. to chain", n);
    for (int k = 0; k < 3; ++k) {
      const double to_chain = modes.omega[k] / exact_omega[static_cast<size_t>(k)] - 1.0;
      std::printf(" %.2e", to_chain);
      EXPECT_GT(to_chain, 0.0);
      EXPECT_LT(to_chain, kChainRelTol) << n << " " << k;
      EXPECT_NEAR(modes.eigenvalue[k] / reference.Eigenvalue(k), 1.0, kSpectralRelTol);
    }
    std::printf("\n");
  }
}

TEST(NormalModeBasis, PaperBasisOnTheDefaultHoseConvergesSlowlyToTheNormalModes) {
  // seed eq. (7)'s clamped beam functions on the default hose (clamped, EI = 30 N m^2, gravity
  // tension, basket end mass): Rayleigh–Ritz from above towards the converged discretisation; the
  // functions carry the clamped slope over their whole first wavelength, not just the 0.14 m
  // boundary layer, so the error falls slowly (about 1/n^1.5 here), printed for the record
  const TransverseOperator op = DefaultChain(kHoseEI_N_m2);
  const Basis reference = NormalModeBasis(RootCondition::kClamped, 3, op);
  double previous[3] = {INFINITY, INFINITY, INFINITY};
  for (int n : {4, 8, 12, 16, 24, 32}) {
    const NaturalModes modes = GalerkinModes(Basis::Bending(RootCondition::kClamped, n), op);
    std::printf("clamped hose EI 30, paper's beam basis  n %2d  rel. to normal modes", n);
    for (int k = 0; k < 3; ++k) {
      const double error = modes.omega[k] / std::sqrt(reference.Eigenvalue(k)) - 1.0;
      std::printf(" %.2e", error);
      EXPECT_GT(error, -kSpectralRelTol);
      EXPECT_LT(error, previous[k]);
      previous[k] = error;
    }
    std::printf("\n");
  }
}

TEST(NormalModeBasis, CantileverModesMatchTheBeam) {
  // bending only: the polynomial discretisation converges spectrally to beta_k^4 for k <= 12
  // (degree 98 resolves wave numbers far beyond beta_12 = 36.1)
  TransverseOperator op;
  op.length = 30.0;
  op.mu = [](double) { return 4.1; };
  op.tension = [](double) { return 0.0; };
  op.EI = [](double) { return 30.0; };
  const Basis basis = NormalModeBasis(RootCondition::kClamped, 12, op);
  for (int k = 0; k < 12; ++k) {
    const double exact = exact::BeamFrequency(exact::BeamClampedFreeRoot(k + 1), 30.0, 4.1, 30.0);
    EXPECT_NEAR(std::sqrt(basis.Eigenvalue(k)) / exact, 1.0, kSpectralRelTol) << k;
  }
}

TEST(NormalModeBasis, RejectsBadSizes) {
  EXPECT_THROW(NormalModeBasis(RootCondition::kPinned, 0, DefaultChain(0.0)),
               std::invalid_argument);
  EXPECT_THROW(NormalModeBasis(RootCondition::kPinned, 12, DefaultChain(0.0), 8),
               std::invalid_argument);
  TransverseOperator no_length = DefaultChain(0.0);
  no_length.length = 0.0;
  EXPECT_THROW(NormalModeBasis(RootCondition::kPinned, 4, no_length), std::invalid_argument);
}

}  // namespace
}  // namespace aar
