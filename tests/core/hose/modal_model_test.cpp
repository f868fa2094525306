#include "core/hose/modal_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "core/config/config.hpp"
#include "core/hose/galerkin.hpp"
#include "core/solver/imex_integrator.hpp"
#include "tests/exact/hanging_chain.hpp"
#include "tests/support/test_config.hpp"

namespace aar {
namespace {

const std::string kDefaultConfig = test::TestConfigPath();

/// The default hose and basket hanging in still air: aerodynamics off, no wind, gravity on,
/// the basket's CG at the coupling (so its rotation decouples).
ModalModelParams HangingParams(int lateral_functions) {
  ModalModelParams p = ModalModelParamsFromConfig(LoadConfig(kDefaultConfig));
  p.steady.airspeed = 0.0;
  p.steady.hose_aero.c_ft = 0.0;
  p.steady.hose_aero.c_fn = 0.0;
  p.steady.drogue.drag_coefficient = 0.0;
  p.steady.drogue.lift_slope = 0.0;
  p.steady.drogue.cg_offset = 0.0;
  p.steady.axial_stiffness = 1.0e9;  // nearly inextensible, as the exact chain
  p.bending_stiffness = 0.0;         // the chain has no bending stiffness
  p.lateral_functions = lateral_functions;
  return p;
}

/// Rows/columns of coordinate block `d` (0 t, 1 n, 2 b) of a model.
Eigen::MatrixXd Block(const ModalModel& m, const Eigen::MatrixXd& a, int d) {
  int start = 0;
  for (int i = 0; i < d; ++i) start += m.functions()[static_cast<std::size_t>(i)];
  const int size = m.functions()[static_cast<std::size_t>(d)];
  return a.block(start, start, size, size);
}

/// Natural frequencies [Hz] of the block d of K q = omega^2 M q, ascending.
std::vector<double> BlockFrequencies(const ModalModel& m, int d) {
  const Eigen::MatrixXd k = Block(m, m.stiffness(), d);
  const Eigen::MatrixXd mm = Block(m, m.mass(), d);
  const Eigen::MatrixXd ks = 0.5 * (k + k.transpose());
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(ks, mm);
  std::vector<double> f;
  for (int i = 0; i < es.eigenvalues().size(); ++i) {
    f.push_back(std::sqrt(std::max(0.0, es.eigenvalues()(i))) / (2.0 * M_PI));
  }
  return f;
}

exact::HangingChain Chain(const ModalModelParams& p) {
  exact::HangingChain c;
  c.length = p.steady.length;
  c.mu = p.steady.linear_density;
  c.tip_mass = p.steady.drogue.mass;
  c.gravity = p.steady.gravity;
  return c;
}

TEST(ModalModel, HangingChainWithTheBasketHasItsBesselFrequencies) {
  // issue 5: the lowest three transverse frequencies within 0.5 % with the default count (12),
  // and the error falling as functions are added. The pinned basis of seed eq. (7) converges
  // like the Galerkin projection of core/hose/galerkin.hpp (1e-6, 2e-5, 1.4e-4 at 12); the
  // extensibility EA = 1e9 N moves the exact frequencies by T/EA ~ 1e-6.
  constexpr double kDefaultCountRelTol = 5e-3;
  const exact::HangingChain chain = Chain(HangingParams(12));
  const std::vector<double> exact_rad = chain.Frequencies(3);
  std::printf("functions  error of the lowest three in-plane frequencies\n");
  double previous_worst = 1.0;
  for (int n : {4, 8, 12, 16, 24}) {
    const ModalModelParams p = HangingParams(n);
    const SteadyStateResult steady = SolveFreeSteadyState(p.steady);
    ASSERT_TRUE(steady.ok()) << steady.message;
    const ModalModel model(p, steady);
    const std::vector<double> f = BlockFrequencies(model, 1);
    double worst = 0.0;
    std::printf("%9d ", n);
    for (int i = 0; i < 3; ++i) {
      const double exact_hz = exact_rad[static_cast<std::size_t>(i)] / (2.0 * M_PI);
      // the pinned basis keeps the pendulum rotation: the lowest in-plane mode is the first
      const double error = std::abs(f[static_cast<std::size_t>(i)] - exact_hz) / exact_hz;
      worst = std::max(worst, error);
      std::printf(" %.2e", error);
    }
    std::printf("\n");
    if (n == 12) {
      EXPECT_LT(worst, kDefaultCountRelTol);
    }
    EXPECT_LE(worst, previous_worst * (1.0 + 1e-6)) << n;
    previous_worst = worst;
  }
}

TEST(ModalModel, ElasticStiffnessFromTheNonlinearLoadsEqualsTheGalerkinAssembly) {
  // straight vertical hose: the central differences of the nonlinear internal force must equal
  // the independently assembled geometric (tension) stiffness of the transverse block and the
  // EA stiffness of the axial one (core/hose/galerkin.cpp). Central differences with h = 1e-6 m
  // err by h^2 |F'''| / 6 plus rounding eps |F| / h: below 1e-7 of the entries.
  constexpr double kJacobianRelTol = 1e-6;
  ModalModelParams p = HangingParams(12);
  p.bending_stiffness = 30.0;
  const SteadyStateResult steady = SolveFreeSteadyState(p.steady);
  ASSERT_TRUE(steady.ok());
  const ModalModel model(p, steady);
  const int nq = model.points();
  const double length = p.steady.length;
  // the same quadrature as the model, the tension of the steady samples
  const GalerkinProjector lateral(model.bases()[1], nq);
  const GalerkinProjector axial(model.bases()[0], nq);
  QuadratureVector tension(nq), ea(nq), ei(nq);
  const QuadratureVector s = lateral.ArcLengths(length);
  for (int i = 0; i < nq; ++i) {
    // the steady samples' tension at s (the chain's: T = g (mu (L - s) + M) to 1e-9)
    tension(i) = Chain(p).Tension(s(i));
    ea(i) = p.steady.axial_stiffness;
    ei(i) = p.bending_stiffness;
  }
  // the tension term uses T / stretch; the stretch of a 1e9 N hose is 1 + 2e-6
  const ModalMatrix k_lateral =
      lateral.GeometricStiffness(tension, length) + lateral.BendingStiffness(ei, length);
  const Eigen::MatrixXd got_lateral = Block(model, model.elastic_stiffness(), 1);
  const double scale_lateral = k_lateral.cwiseAbs().maxCoeff();
  constexpr double kStretchRelTol = 1e-5;  // T/EA below 2e-6 changes T/stretch
  EXPECT_LT((got_lateral - Eigen::MatrixXd(k_lateral)).cwiseAbs().maxCoeff(),
            (kJacobianRelTol + kStretchRelTol) * scale_lateral);
  const ModalMatrix k_axial = axial.AxialStiffness(ea, length);
  const Eigen::MatrixXd got_axial = Block(model, model.elastic_stiffness(), 0);
  EXPECT_LT((got_axial - Eigen::MatrixXd(k_axial)).cwiseAbs().maxCoeff(),
            kJacobianRelTol * k_axial.cwiseAbs().maxCoeff());
}

TEST(ModalModel, TheSteadyStateIsAnEquilibriumOfTheModalForces) {
  // the discretised forces at q = 0 vanish up to the steady state's interpolation error (linear
  // interpolation of 600 RK4 steps, h^2 kappa / 8 ~ 1e-6 of the tension) and the bending term
  // the steady state leaves out (EI kappa, 1e-4 N): bounded by 1e-3 of the hose weight mu g L.
  const Config config = LoadConfig(
      kDefaultConfig, {"flow.tanker_wake.enabled=false", "flow.slipstream.enabled=false"});
  const ModalModelParams p = ModalModelParamsFromConfig(config);
  const SteadyStateResult steady = SolveFreeSteadyState(p.steady);
  ASSERT_TRUE(steady.ok());
  const ModalModel model(p, steady);
  const int n = model.size();
  std::vector<double> q(static_cast<std::size_t>(n), 0.0), elastic(q), aero(q);
  ModalShape shape;
  model.Shape(q.data(), q.data(), shape);
  model.ElasticForces(shape, elastic.data());
  model.AeroForces(shape, model.steady_air(), aero.data());
  double worst = 0.0;
  for (int j = 0; j < n; ++j) {
    worst = std::max(
        worst, std::abs(elastic[static_cast<std::size_t>(j)] + aero[static_cast<std::size_t>(j)]));
  }
  const double weight = p.steady.linear_density * p.steady.gravity * p.steady.length;
  constexpr double kResidualShare = 1e-3;
  std::printf("largest residual generalised force at the steady state: %.3e N (weight %.0f N)\n",
              worst, weight);
  EXPECT_LT(worst, kResidualShare * weight);
}

TEST(ModalModel, AnUndampedHangingChainKeepsItsEnergy) {
  // conservative set-up (aerodynamics off, no damping): the L-stable ARK324 dissipates
  // |1 - |R(i w h)|| ~ c (w h)^4 per step for the excited lowest mode (w h = 2 pi 0.1 Hz x
  // 0.01 s = 6e-3: 1e-9 per step), so over 2000 steps the energy may drift by < 1e-5.
  constexpr double kEnergyDriftTol = 1e-5;
  const ModalModelParams p = HangingParams(12);
  const SteadyStateResult steady = SolveFreeSteadyState(p.steady);
  ASSERT_TRUE(steady.ok());
  const ModalModel model(p, steady);
  const int n = model.size();
  ImexIntegrator integrator(model.FirstOrderMatrix(), nullptr, nullptr, {.dt = 0.01});
  std::vector<double> y(static_cast<std::size_t>(2 * n), 0.0);
  const Eigen::MatrixXd ks = 0.5 * (model.stiffness() + model.stiffness().transpose());
  // the lowest in-plane mode with 0.5 m at the basket
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Block(model, ks, 1),
                                                                     Block(model, model.mass(), 1));
  const int n_t = model.functions()[0];
  const Eigen::VectorXd shape = es.eigenvectors().col(0);
  for (int k = 0; k < shape.size(); ++k) y[static_cast<std::size_t>(n_t + k)] = shape(k);
  auto energy = [&] {
    const Eigen::Map<const Eigen::VectorXd> q(y.data(), n);
    const Eigen::Map<const Eigen::VectorXd> v(y.data() + n, n);
    return 0.5 * v.dot(model.mass() * v) + 0.5 * q.dot(ks * q);
  };
  const double e0 = energy();
  for (int k = 0; k < 2000; ++k)
    ASSERT_EQ(integrator.Step(0.01 * k, y.data()), IntegratorStatus::kOk);
  EXPECT_NEAR(energy(), e0, kEnergyDriftTol * e0);
}

}  // namespace
}  // namespace aar
