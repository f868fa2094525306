#include "core/hose/modal_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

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
  f.reserve(static_cast<std::size_t>(es.eigenvalues().size()));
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
  // the lowest three transverse frequencies within 0.5 % with the default count (12),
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
  for (int k = 0; k < shape.size(); ++k)
    y[static_cast<std::size_t>(n_t) + static_cast<std::size_t>(k)] = shape(k);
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

/// The default hose and basket in the free stream, the tanker's flow fields off (a planar shape,
/// curved by gravity and drag).
ModalModel TowedModel(double axial_stiffness, bool companions = true) {
  const Config config = LoadConfig(
      kDefaultConfig, {"flow.tanker_wake.enabled=false", "flow.slipstream.enabled=false"});
  ModalModelParams p = ModalModelParamsFromConfig(config);
  p.steady.axial_stiffness = axial_stiffness;
  p.inextensional_companions = companions;
  const SteadyStateResult steady = SolveFreeSteadyState(p.steady);
  if (!steady.ok()) throw std::runtime_error(steady.message);
  return ModalModel(p, steady);
}

TEST(ModalModel, EveryTransverseFunctionIsFreeOfFirstOrderStrain) {
  // t_0 . delta r' = U' - kappa_d B vanishes at every quadrature point: U' is taken from the same
  // kappa, so the rest is rounding (the stretch |r0'| ~ 1 and a displacement h = 1e-3 m: a few
  // eps / h of the slope); the bare functions strain by kappa_d B ~ 1e-2 per metre
  constexpr double kStrainTol = 1e-10;  // per metre of coefficient [1/m]
  constexpr double kBareStrain = 1e-3;  // the bare functions' strain is far above it [1/m]
  constexpr double kStep = 1e-3;        // [m]
  for (const bool companions : {true, false}) {
    const ModalModel model = TowedModel(1e7, companions);
    const int n = model.size();
    const int n_t = model.functions()[0];
    std::vector<double> q(static_cast<std::size_t>(n), 0.0), v(q);
    ModalShape rest, moved;
    model.Shape(q.data(), v.data(), rest, false);
    double worst = 0.0;
    for (int j = n_t; j < n - 2; ++j) {
      q[static_cast<std::size_t>(j)] = kStep;
      model.Shape(q.data(), v.data(), moved, false);
      q[static_cast<std::size_t>(j)] = 0.0;
      for (int i = 0; i < model.points(); ++i) {
        const auto k = static_cast<std::size_t>(i);
        const Vec3 t0 = rest.dr_ds[k].normalized();
        worst = std::max(worst, std::abs(t0.dot(moved.dr_ds[k] - rest.dr_ds[k])) / kStep);
      }
    }
    std::printf("companions %d: largest first-order strain of a transverse function %.3e 1/m\n",
                companions, worst);
    if (companions) {
      EXPECT_LT(worst, kStrainTol);
    } else {
      EXPECT_GT(worst, kBareStrain);
    }
  }
}

TEST(ModalModel, CompanionsAreTheIntegralOfCurvatureTimesTheFunction) {
  // U_{n,k}(s) = int_0^s kappa_n B_k, checked at the end against an independent trapezoidal rule
  // (20000 intervals) on kappa_n from central differences of the steady tangent over 2 mm: the
  // model's piecewise-linear curvature of the steady samples (spacing L/600) and these differ
  // by O(h kappa') ~ 1e-4 of kappa
  constexpr double kIntegralRelTol = 1e-3;
  constexpr int kIntervals = 20000;
  constexpr double kDelta = 1e-3;  // [m]
  const ModalModel model = TowedModel(1e7);
  const double length = model.length();
  for (int k = 0; k < model.functions()[1]; ++k) {
    double sum = 0.0, scale = 0.0;
    for (int i = 0; i <= kIntervals; ++i) {
      const double s = length * i / kIntervals;
      const double lo = std::max(s - kDelta, 0.0);
      const double hi = std::min(s + kDelta, length);
      const Vec3 kappa = (model.FrameVector(0, hi) - model.FrameVector(0, lo)) / (hi - lo);
      const double f = kappa.dot(model.FrameVector(1, s)) * model.BasisValue(1, k, s / length);
      const double weight = (i == 0 || i == kIntervals) ? 0.5 : 1.0;
      sum += weight * f * length / kIntervals;
      scale += std::abs(f) * length / kIntervals;
    }
    EXPECT_EQ(model.Companion(1, k, 0.0), 0.0);
    EXPECT_NEAR(model.Companion(1, k, length), sum, kIntegralRelTol * scale) << k;
  }
}

TEST(ModalModel, TheForceBalanceTensionAtRestIsTheSteadyTension) {
  // at rest every load of the balance equals its steady value: no departure, to the bit
  const ModalModel model = TowedModel(1e6);
  const int n = model.size();
  std::vector<double> q(static_cast<std::size_t>(n), 0.0), v(q), a(q);
  ModalShape shape;
  const double root =
      model.AccelerationsAndRootTension(q.data(), v.data(), model.steady_air(), shape, a.data());
  EXPECT_EQ(root, model.steady().samples.front().tension);
  const std::array<double, 3> s = {0.0, 0.5 * model.length(), model.length()};
  std::array<double, 3> t{};
  model.TensionAlong(q.data(), v.data(), a.data(), model.steady_air(), s.data(), 3, t.data(),
                     shape);
  EXPECT_EQ(t[0], model.steady().samples.front().tension);
  EXPECT_EQ(t[2], model.steady().samples.back().tension);
}

TEST(ModalModel, TheSecondOrderTensionAtRestIsTheSteadyTension) {
  // at rest no load departs and the displaced tangent is the steady one: the steady tension
  // at every point, its share 1 to rounding of the unit tangent's normalisation
  constexpr double kShareTol = 1e-12;
  const ModalModel model = TowedModel(1e7);
  const std::vector<double> q(static_cast<std::size_t>(model.size()), 0.0);
  ModalShape shape;
  const LeastTensionEstimate least =
      model.LeastTension(q.data(), q.data(), model.steady_air(), shape);
  EXPECT_NEAR(least.share, 1.0, kShareTol);
  EXPECT_GT(least.tension_N, 0.0);
  EXPECT_LE(least.tension_N, model.steady().samples.front().tension);
}

TEST(ModalModel, TheSecondOrderTensionOfASwingingChainHasItsCentripetalPart) {
  // the hanging chain (aerodynamics off, no companions: the steady shape is straight) passing
  // its rest position in a rigid swing about the root at Omega (the pinned basis's rigid
  // rotation sqrt(3) u): no first-order load departs (q = 0, q'' = 0), and the exact tension
  // gains the centripetal load of everything beyond s,
  //   T(s) = T_0(s) + Omega^2 (mu (L^2 - s^2) / 2 + m L).
  // The estimate takes the shortening Delta(s) = Omega^2 s^2 / 2 (|delta r'_perp| = Omega t),
  // whose acceleration is Omega^2 s: the same load, with the integrals by midpoint sums over
  // the Gauss points, which place a point at most half its weight off: an error below
  // Omega^2 (mu L + m) w_max
  constexpr double kOmega = 0.5;  // [rad/s]
  const ModalModelParams p = HangingParams(12);
  const SteadyStateResult steady = SolveFreeSteadyState(p.steady);
  ASSERT_TRUE(steady.ok());
  const ModalModel model(p, steady);
  const int n = model.size();
  std::vector<double> q(static_cast<std::size_t>(n), 0.0), v(q);
  const double length = p.steady.length;
  v[static_cast<std::size_t>(model.DirectionOffset(1))] = kOmega * length / std::sqrt(3.0);
  ModalShape shape;
  const LeastTensionEstimate least =
      model.LeastTension(q.data(), v.data(), model.steady_air(), shape);
  const double mu = p.steady.linear_density;
  const double m = p.steady.drogue.mass;
  double w_max = 0.0;
  for (int i = 0; i < model.points(); ++i) w_max = std::max(w_max, model.QuadratureWeight(i));
  const double tol = kOmega * kOmega * (mu * length + m) * w_max;
  // the share Omega^2 (mu (L^2 - s^2) / 2 + m L) / (g (mu (L - s) + m)) grows towards the
  // basket, so the least is at the first point: its (s_m) exact tension
  const double s = least.s_m;
  const double t0 = p.steady.gravity * (mu * (length - s) + m);
  const double exact = t0 + kOmega * kOmega * (0.5 * mu * (length * length - s * s) + m * length);
  std::printf("swinging chain at s = %.3f m: estimate %.3f N, exact %.3f N (tolerance %.3f N)\n", s,
              least.share * t0, exact, tol);
  EXPECT_NEAR(least.share * t0, exact, tol + 1e-6 * t0);  // T_0 from the RK4 samples: 1e-9
  EXPECT_GT(least.share, 1.0);                            // the swing adds tension everywhere
}

TEST(ModalModel, TheRealTimeRootTensionIsTheFullBalance) {
  // RootTension eliminates the accelerations with precomputed weights; the full balance of
  // AccelerationsAndRootTension computes them: the same linear algebra in another order, so
  // rounding of the sums of loads of ~1e3 N (a displaced, moving hose in a gusty, accelerating,
  // turning frame with a contact force)
  constexpr double kRoundingTol = 1e-8;  // [N]
  const ModalModel model = TowedModel(1e7);
  const int n = model.size();
  std::vector<double> q(static_cast<std::size_t>(n)), v(q), a(q);
  for (int j = 0; j < n; ++j) {
    q[static_cast<std::size_t>(j)] = 0.005 * std::sin(0.7 + j);
    v[static_cast<std::size_t>(j)] = 0.02 * std::cos(1.3 * j);
  }
  ModalLoadsInput in = model.steady_air();
  for (int i = 0; i < model.points(); ++i) {
    in.air_A[static_cast<std::size_t>(i)] += Vec3(0.5, -1.0, 2.0 * std::sin(0.1 * i));
  }
  in.air_basket_A += Vec3(0.3, 0.8, -1.5);
  in.a_origin_A = Vec3(0.4, -0.6, 1.2);
  in.w_A = Vec3(0.0, 0.0, 0.05);
  in.dw_A = Vec3(0.0, 0.0, 0.01);
  in.contact_force_A = Vec3(-50.0, 20.0, 10.0);
  in.contact_point_A = Vec3(-0.2, 0.1, 0.0);
  ModalShape shape;
  const double full = model.AccelerationsAndRootTension(q.data(), v.data(), in, shape, a.data());
  model.Shape(q.data(), v.data(), shape);
  const double fast = model.RootTension(shape, q.data(), in);
  std::printf("root tension: full balance %.9f N, real-time form %.9f N\n", full, fast);
  EXPECT_NEAR(fast, full, kRoundingTol);
  EXPECT_GT(std::abs(full - model.steady().samples.front().tension), 10.0);  // really moved
}

TEST(ModalModel, UnderAnExtraLoadFactorTheTensionCarriesTheWeightBelow) {
  // the hanging chain with the frame accelerating upwards at a: at the static deflection
  // K_el q = Q_f the accelerations vanish and the balance gives T(s) = T_0(s) + a (mu (L - s) +
  // m) exactly (a constant load integrates exactly; the Legendre integral of TensionAlong too):
  // rounding of sums of ~1e3 N. EA times the strain of the axial series misses the end load's
  // share that the functions with B'(1) = 0 cannot carry.
  constexpr double kTensionTol = 1e-8;   // [N]
  constexpr double kAcceleration = 2.0;  // upwards [m/s^2]
  const ModalModelParams p = HangingParams(12);
  const SteadyStateResult steady = SolveFreeSteadyState(p.steady);
  ASSERT_TRUE(steady.ok());
  const ModalModel model(p, steady);
  const int n = model.size();
  ModalLoadsInput in = model.steady_air();
  in.a_origin_A = Vec3(0.0, 0.0, -kAcceleration);
  std::vector<double> zero(static_cast<std::size_t>(n), 0.0), frame(zero), a(zero);
  ModalShape shape;
  model.Shape(zero.data(), zero.data(), shape);
  model.FrameAndContactForces(shape, in, frame.data());
  const Eigen::VectorXd q_static = model.elastic_stiffness().fullPivLu().solve(
      Eigen::Map<const Eigen::VectorXd>(frame.data(), n));
  const double root =
      model.AccelerationsAndRootTension(q_static.data(), zero.data(), in, shape, a.data());
  const double mu = p.steady.linear_density;
  const double m = p.steady.drogue.mass;
  const double length = p.steady.length;
  EXPECT_NEAR(root, steady.samples.front().tension + kAcceleration * (mu * length + m),
              kTensionTol);
  const std::array<double, 4> s = {0.0, 0.3 * length, 0.7 * length, length};
  std::array<double, 4> t{};
  model.TensionAlong(q_static.data(), zero.data(), a.data(), in, s.data(), 4, t.data(), shape);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double expected =
        p.steady.gravity * (mu * (length - s[i]) + m) + kAcceleration * (mu * (length - s[i]) + m);
    EXPECT_NEAR(t[i], expected, 1e-6 * expected) << s[i];  // T_0 from the RK4 samples: 1e-9
  }
  double strain_rate = 0.0;
  for (int k = 0; k < model.functions()[0]; ++k) {
    strain_rate += q_static(k) * model.bases()[0].Evaluate(k, 0.0).d1 / length;
  }
  std::printf(
      "root tension increment: balance %.4f N, EA x strain of the axial series %.4f N, "
      "exact %.4f N\n",
      root - steady.samples.front().tension, p.steady.axial_stiffness * strain_rate,
      kAcceleration * (mu * length + m));
}

TEST(ModalModel, PublishedCoefficientsDrawTheHoseToTheCouplingPoint) {
  // an image generator adds sum_k c_{d,k} B_{d,k} e_d to the steady shape; with the published
  // tangent coefficients (the companions' motion fitted exactly at the end) its hose ends at the
  // model's coupling point: rounding of sums of O(1) terms
  constexpr double kEndTol = 1e-12;  // [m]
  const ModalModel model = TowedModel(1e7);
  const int n = model.size();
  std::vector<double> q(static_cast<std::size_t>(n)), published(q), zero(q.size(), 0.0);
  for (int j = 0; j < n; ++j) q[static_cast<std::size_t>(j)] = 0.1 * std::sin(1.0 + j);
  model.PublishedCoefficients(q.data(), published.data());
  const double length = model.length();
  Vec3 drawn = model.SteadyPoint(length);
  int offset = 0;
  for (int d = 0; d < 3; ++d) {
    for (int k = 0; k < model.functions()[static_cast<std::size_t>(d)]; ++k) {
      drawn += published[static_cast<std::size_t>(offset) + static_cast<std::size_t>(k)] *
               model.BasisValue(d, k, 1.0) * model.FrameVector(d, length);
    }
    offset += model.functions()[static_cast<std::size_t>(d)];
  }
  ModalShape shape;
  model.Shape(q.data(), zero.data(), shape);
  EXPECT_LT((drawn - shape.x0).norm(), kEndTol);
  EXPECT_LT((model.PointAt(q.data(), length) - shape.x0).norm(), kEndTol);
  // the transverse coefficients are published as they are
  for (int j = model.functions()[0]; j < n - 2; ++j) {
    EXPECT_EQ(published[static_cast<std::size_t>(j)], q[static_cast<std::size_t>(j)]);
  }
}

}  // namespace
}  // namespace aar
