#include "core/solver/linear_rk.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/alloc_counter.hpp"

namespace aar {
namespace {

// Machine epsilon of double [-].
constexpr double kEps = 2.220446049250313e-16;

/// The ARKODE tables the comparisons run over: ARK pairs and DIRKs alone, SDIRK (all stages
/// implicit) and ESDIRK (explicit first stage), 2 to 8 stages.
struct TablePair {
  const char* implicit_table;
  const char* explicit_table;
};
constexpr TablePair kTables[] = {
    {"ARKODE_ARK324L2SA_DIRK_4_2_3", "ARKODE_ARK324L2SA_ERK_4_2_3"},
    {"ARKODE_ARK436L2SA_DIRK_6_3_4", "ARKODE_ARK436L2SA_ERK_6_3_4"},
    {"ARKODE_ARK548L2SA_DIRK_8_4_5", "ARKODE_ARK548L2SA_ERK_8_4_5"},
    {"ARKODE_SDIRK_2_1_2", "ARKODE_ERK_NONE"},
    {"ARKODE_TRBDF2_3_3_2", "ARKODE_ERK_NONE"},
    {"ARKODE_KVAERNO_4_2_3", "ARKODE_ERK_NONE"},
    {"ARKODE_ARK324L2SA_DIRK_4_2_3", "ARKODE_ERK_NONE"},
    {"ARKODE_SDIRK_5_3_4", "ARKODE_ERK_NONE"},
};

ImexParams ParamsOf(const TablePair& t, double dt) {
  return {.dt = dt, .implicit_table = t.implicit_table, .explicit_table = t.explicit_table};
}

// A chain of n unit masses between springs (stiffness k, neighbours coupled, ends fixed) with
// light damping: a stiff, oscillatory first-order system y = (q, q dot) of 2n states whose
// fastest mode (2 sqrt(k) = 200 rad/s at k = 1e4) is far beyond an explicit method's limit at
// dt = 0.01 s.
Eigen::MatrixXd ChainMatrix(int n, double k, double c) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n).setIdentity();
  for (int i = 0; i < n; ++i) {
    a(n + i, i) = -2.0 * k;
    a(n + i, n + i) = -c;
    if (i > 0) a(n + i, i - 1) = k;
    if (i + 1 < n) a(n + i, i + 1) = k;
  }
  return a;
}

constexpr int kChainMasses = 10;     // [-]
constexpr double kChainK = 1e4;      // [N/m per kg]
constexpr double kChainC = 0.5;      // [1/s]
constexpr double kCubic = 50.0;      // cubic softening of every mass [1/(m^2 s^2)]
constexpr double kDrive = 3.0;       // [m/s^2], forcing of the first mass
constexpr double kDriveOmega = 7.0;  // [rad/s]

/// A nonlinear remainder: g = (0, -kCubic q^3 + drive cos(omega t) on the first mass).
void ChainRemainder(double t, const double* y, double* g, void*) noexcept {
  const int n = kChainMasses;
  for (int i = 0; i < n; ++i) {
    g[i] = 0.0;
    g[n + i] = -kCubic * y[i] * y[i] * y[i];
  }
  g[n] += kDrive * std::cos(kDriveOmega * t);
}

std::vector<double> ChainStart() {
  std::vector<double> y(2 * kChainMasses, 0.0);
  for (int i = 0; i < kChainMasses; ++i) y[static_cast<std::size_t>(i)] = 0.05 * std::sin(0.7 * i);
  y[static_cast<std::size_t>(kChainMasses + 2)] = 0.3;
  return y;
}

TEST(LinearRk, LoadsArkodeTablesByName) {
  const RkTables t = LoadRkTables("ARKODE_ARK324L2SA_DIRK_4_2_3", "ARKODE_ARK324L2SA_ERK_4_2_3");
  EXPECT_EQ(t.stages, 4);
  EXPECT_EQ(t.order, 3);
  EXPECT_TRUE(t.imex);
  // both tables satisfy the row-sum condition c = A 1 and sum(b) = 1 (to the digits printed in
  // ARKODE's source: 20 significant digits, so a few eps)
  constexpr double kTableTol = 8 * kEps;
  for (int i = 0; i < t.stages; ++i) {
    EXPECT_NEAR(t.a_implicit.row(i).sum(), t.c_implicit(i), kTableTol);
    EXPECT_NEAR(t.a_explicit.row(i).sum(), t.c_explicit(i), kTableTol);
  }
  EXPECT_NEAR(t.b_implicit.sum(), 1.0, kTableTol);
  EXPECT_NEAR(t.b_explicit.sum(), 1.0, kTableTol);
  const RkTables d = LoadRkTables("ARKODE_SDIRK_2_1_2", "ARKODE_ERK_NONE");
  EXPECT_EQ(d.stages, 2);
  EXPECT_EQ(d.order, 2);
  EXPECT_FALSE(d.imex);
}

TEST(LinearRk, UnusableTableNamesAreRejected) {
  EXPECT_THROW(LoadRkTables("ARKODE_NO_SUCH_TABLE", "ARKODE_ERK_NONE"), std::invalid_argument);
  EXPECT_THROW(LoadRkTables("ARKODE_ARK324L2SA_DIRK_4_2_3", "ARKODE_ARK436L2SA_ERK_6_3_4"),
               std::invalid_argument);
  EXPECT_THROW(LinearRkOperators(ChainMatrix(2, 1.0, 0.0), {.dt = 0.0}), std::invalid_argument);
  EXPECT_THROW(LinearRkOperators(Eigen::MatrixXd::Zero(2, 3), {.dt = 0.01}), std::invalid_argument);
}

TEST(LinearRk, SameResultsAsArkodeOnANonlinearStiffChain) {
  // Same stage arithmetic up to the order of the additions and the LU solve against the
  // precomputed inverse: round-off of k eps per step relative to |y|, amplified by the
  // condition of I - h a_ii A (< 10 at h |lambda|_max a_ii = 0.9 here), accumulated over the
  // steps: 200 steps x 10 x 2.2e-16 = 4.4e-13; 1e-12 relative to max |y|.
  constexpr double kSameMethodRel = 1e-12;
  constexpr double kDt = 0.01;  // [s]
  constexpr int kSteps = 200;
  const Eigen::MatrixXd a = ChainMatrix(kChainMasses, kChainK, kChainC);
  for (const TablePair& table : kTables) {
    SCOPED_TRACE(std::string(table.implicit_table) + " + " + table.explicit_table);
    const ImexParams p = ParamsOf(table, kDt);
    ImexIntegrator arkode(a, &ChainRemainder, nullptr, p);
    const LinearRkOperators ops(a, p);
    LinearRkWorkspace ws(ops);
    std::vector<double> y_arkode = ChainStart();
    std::vector<double> y_fast = ChainStart();
    double largest = 0.0;
    double difference = 0.0;
    for (int k = 0; k < kSteps; ++k) {
      ASSERT_EQ(arkode.Step(k * kDt, y_arkode.data()), IntegratorStatus::kOk);
      ASSERT_EQ(LinearRkStep(ops, ws, k * kDt, y_fast.data(), &ChainRemainder, nullptr),
                IntegratorStatus::kOk);
      for (std::size_t i = 0; i < y_fast.size(); ++i) {
        largest = std::max(largest, std::abs(y_arkode[i]));
        difference = std::max(difference, std::abs(y_fast[i] - y_arkode[i]));
      }
    }
    EXPECT_LT(difference, kSameMethodRel * largest);
    EXPECT_EQ(ops.order(), arkode.order());
  }
}

// q'' + w^2 q = cos t as y = [q, q'] with q(0) = 1, q'(0) = 0, w = 2:
// q(t) = (2/3) cos 2t + (1/3) cos t (as in imex_integrator_test.cpp).
constexpr double kOmega = 2.0;

Eigen::MatrixXd Oscillator() {
  Eigen::MatrixXd a(2, 2);
  a << 0.0, 1.0, -kOmega * kOmega, 0.0;
  return a;
}

void CosineForcing(double t, const double*, double* g, void*) noexcept {
  g[0] = 0.0;
  g[1] = std::cos(t);
}

double ExactQ(double t) { return 2.0 / 3.0 * std::cos(2.0 * t) + 1.0 / 3.0 * std::cos(t); }

double ErrorAt(const ImexParams& base, double dt) {
  constexpr double kEnd = 2.0;  // [s], a few periods of both frequencies
  ImexParams p = base;
  p.dt = dt;
  const LinearRkOperators ops(Oscillator(), p);
  LinearRkWorkspace ws(ops);
  double y[2] = {1.0, 0.0};
  const int steps = static_cast<int>(std::lround(kEnd / dt));
  for (int k = 0; k < steps; ++k) LinearRkStep(ops, ws, k * dt, y, &CosineForcing, nullptr);
  return std::abs(y[0] - ExactQ(kEnd));
}

double ObservedOrder(const ImexParams& p, double dt) {
  return std::log2(ErrorAt(p, dt) / ErrorAt(p, dt / 2.0));
}

// Asymptotic range as in imex_integrator_test.cpp: the next error term's influence of 0.3 in
// the exponent below and 0.5 above.
constexpr double kOrderBelow = 0.3;
constexpr double kOrderAbove = 0.5;

TEST(LinearRk, ObservedOrdersAreTheTables) {
  struct Case {
    TablePair table;
    double dt;  // in the asymptotic range [s]
    double order;
  };
  const Case cases[] = {
      {{"ARKODE_ARK324L2SA_DIRK_4_2_3", "ARKODE_ARK324L2SA_ERK_4_2_3"}, 0.02, 3.0},
      {{"ARKODE_ARK436L2SA_DIRK_6_3_4", "ARKODE_ARK436L2SA_ERK_6_3_4"}, 0.04, 4.0},
      {{"ARKODE_SDIRK_2_1_2", "ARKODE_ERK_NONE"}, 0.01, 2.0},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.table.implicit_table);
    const double order = ObservedOrder(ParamsOf(c.table, 0.0), c.dt);
    EXPECT_GT(order, c.order - kOrderBelow);
    EXPECT_LT(order, c.order + kOrderAbove);
  }
}

/// A g constant in time and state: (0, ..., 0, 1, -2, ...) on the velocities [m/s^2].
void ConstantForcing(double, const double*, double* g, void*) noexcept {
  const int n = kChainMasses;
  for (int i = 0; i < n; ++i) {
    g[i] = 0.0;
    g[n + i] = (i % 2 == 0 ? 1.0 : -2.0) * kDrive;
  }
}

TEST(LinearRk, HeldStepIsTheMethodForAConstantRemainder) {
  // The collapsed maps R, S are the stage recursion run on matrices: the same sums in another
  // order, eps per stage amplified by the condition of I - h a_ii A (< 10), over the stages
  // (<= 8) and the steps (100): 100 x 8 x 10 eps = 1.8e-12 relative to |y|.
  constexpr int kSteps = 100;
  constexpr double kCollapsedRel = kSteps * kMaxRkStages * 10 * kEps;
  constexpr double kDt = 0.01;  // [s]
  const Eigen::MatrixXd a = ChainMatrix(kChainMasses, kChainK, kChainC);
  const int n = static_cast<int>(a.rows());
  for (const TablePair& table : kTables) {
    SCOPED_TRACE(std::string(table.implicit_table) + " + " + table.explicit_table);
    const LinearRkOperators ops(a, ParamsOf(table, kDt));
    LinearRkWorkspace ws(ops);
    const HeldRemainderMaps maps(ops, Eigen::MatrixXd::Identity(n, n), Eigen::MatrixXd());
    std::vector<double> g(static_cast<std::size_t>(n));
    ConstantForcing(0.0, nullptr, g.data(), nullptr);
    std::vector<double> y_stages = ChainStart();
    std::vector<double> y_held = ChainStart();
    std::vector<double> scratch(static_cast<std::size_t>(n));
    double largest = 0.0;
    double difference = 0.0;
    for (int k = 0; k < kSteps; ++k) {
      LinearRkStep(ops, ws, k * kDt, y_stages.data(), &ConstantForcing, nullptr);
      ASSERT_EQ(HeldRemainderStep(maps, g.data(), y_held.data(), scratch.data()),
                IntegratorStatus::kOk);
      for (std::size_t i = 0; i < y_held.size(); ++i) {
        largest = std::max(largest, std::abs(y_stages[i]));
        difference = std::max(difference, std::abs(y_held[i] - y_stages[i]));
      }
    }
    EXPECT_LT(difference, kCollapsedRel * largest);
  }
}

/// The remainder E (F y_n + u) held at the state the step starts from (user: that state).
struct HeldLinear {
  const Eigen::MatrixXd* e;
  const Eigen::MatrixXd* f;
  const Eigen::VectorXd* u;
  Eigen::VectorXd start;
};

void HeldLinearRemainder(double, const double*, double* g, void* user) noexcept {
  const auto* h = static_cast<const HeldLinear*>(user);
  Eigen::Map<Eigen::VectorXd>(g, h->e->rows()) = *h->e * (*h->f * h->start + *h->u);
}

TEST(LinearRk, HeldMapsFoldTheLinearPartOfTheRemainder) {
  // y' = A y + E (F y + u), the bracket held at y_n: Phi = R + h S E F, Gamma = h S E against
  // the stage recursion fed that held value; tolerance as HeldStepIsTheMethodForAConstantRemainder
  constexpr int kSteps = 100;
  constexpr double kCollapsedRel = kSteps * kMaxRkStages * 10 * kEps;
  constexpr double kDt = 0.01;  // [s]
  const Eigen::MatrixXd a = ChainMatrix(kChainMasses, kChainK, kChainC);
  const int n = static_cast<int>(a.rows());
  const int m = kChainMasses;
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(n, m);
  e.bottomRows(m).setIdentity();
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(m, n);
  for (int i = 0; i < m; ++i) {
    f(i, i) = 30.0;      // a stiffness moved out of A [1/s^2]
    f(i, m + i) = -0.2;  // a damping [1/s]
  }
  const Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(m, -1.0, 2.0);
  for (const TablePair& table : kTables) {
    SCOPED_TRACE(std::string(table.implicit_table) + " + " + table.explicit_table);
    const LinearRkOperators ops(a, ParamsOf(table, kDt));
    LinearRkWorkspace ws(ops);
    const HeldRemainderMaps maps(ops, e, f);
    HeldLinear held{&e, &f, &u, Eigen::VectorXd::Zero(n)};
    std::vector<double> y_stages = ChainStart();
    std::vector<double> y_held = ChainStart();
    std::vector<double> scratch(static_cast<std::size_t>(n));
    double largest = 0.0;
    double difference = 0.0;
    for (int k = 0; k < kSteps; ++k) {
      held.start = Eigen::Map<const Eigen::VectorXd>(y_stages.data(), n);
      LinearRkStep(ops, ws, k * kDt, y_stages.data(), &HeldLinearRemainder, &held);
      HeldRemainderStep(maps, u.data(), y_held.data(), scratch.data());
      for (std::size_t i = 0; i < y_held.size(); ++i) {
        largest = std::max(largest, std::abs(y_stages[i]));
        difference = std::max(difference, std::abs(y_held[i] - y_stages[i]));
      }
    }
    EXPECT_LT(difference, kCollapsedRel * largest);
  }
  EXPECT_THROW(HeldRemainderMaps(LinearRkOperators(a, {.dt = kDt}), e, Eigen::MatrixXd::Zero(m, m)),
               std::invalid_argument);
}

TEST(LinearRk, HeldStepOfATimeDependentRemainderIsFirstOrder) {
  // holding g(t) = (0, cos t) over the step is a first-order method in g (rectangle rule)
  constexpr double kDt = 0.02;  // [s]
  constexpr double kEnd = 2.0;  // [s]
  auto error_at = [&](double dt) {
    const LinearRkOperators ops(Oscillator(), {.dt = dt});
    const HeldRemainderMaps maps(ops, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd());
    double y[2] = {1.0, 0.0};
    double g[2] = {0.0, 0.0};
    double scratch[2] = {0.0, 0.0};
    const int steps = static_cast<int>(std::lround(kEnd / dt));
    for (int k = 0; k < steps; ++k) {
      CosineForcing(k * dt, y, g, nullptr);
      HeldRemainderStep(maps, g, y, scratch);
    }
    return std::abs(y[0] - ExactQ(kEnd));
  };
  const double order = std::log2(error_at(kDt) / error_at(kDt / 2.0));
  EXPECT_GT(order, 1.0 - kOrderBelow);
  EXPECT_LT(order, 1.0 + kOrderAbove);
}

TEST(LinearRk, StiffModeIsDampedAtTheFrameStep) {
  // L-stable implicit table (R(-inf) = 0): a 500 Hz mode at dt = 0.02 s (|h lambda| = 63) is
  // damped, both by the stage recursion and by the collapsed propagator R(hA)
  constexpr double kStiffOmega = 2.0 * 3.14159265358979 * 500.0;  // [rad/s]
  constexpr double kDt = 0.02;                                    // [s]
  constexpr double kDecayedFraction = 1e-6;
  Eigen::MatrixXd a(2, 2);
  a << 0.0, 1.0, -kStiffOmega * kStiffOmega, 0.0;
  const LinearRkOperators ops(a, {.dt = kDt});
  LinearRkWorkspace ws(ops);
  double y[2] = {1e-3, 0.0};
  Eigen::Vector2d x(1e-3, 0.0);
  auto energy = [&](double q, double v) { return kStiffOmega * kStiffOmega * q * q + v * v; };
  const double initial = energy(y[0], y[1]);
  for (int k = 0; k < 1000; ++k) {
    LinearRkStep(ops, ws, k * kDt, y, nullptr, nullptr);
    x = ops.propagator() * x;
  }
  EXPECT_LT(energy(y[0], y[1]), kDecayedFraction * initial);
  EXPECT_LT(energy(x(0), x(1)), kDecayedFraction * initial);
}

TEST(LinearRk, StepsAllocateNothing) {
  const Eigen::MatrixXd a = ChainMatrix(kChainMasses, kChainK, kChainC);
  const int n = static_cast<int>(a.rows());
  for (const TablePair& table : kTables) {
    SCOPED_TRACE(table.implicit_table);
    const LinearRkOperators ops(a, ParamsOf(table, 0.01));
    LinearRkWorkspace ws(ops);
    const HeldRemainderMaps maps(ops, Eigen::MatrixXd::Identity(n, n), Eigen::MatrixXd());
    std::vector<double> y = ChainStart();
    std::vector<double> g(static_cast<std::size_t>(n), 0.1);
    std::vector<double> scratch(static_cast<std::size_t>(n));
    test::AllocationCounter counter;
    for (int k = 0; k < 1000; ++k) {
      LinearRkStep(ops, ws, k * 0.01, y.data(), &ChainRemainder, nullptr);
      HeldRemainderStep(maps, g.data(), y.data(), scratch.data());
    }
    EXPECT_EQ(counter.count(), 0u);
  }
}

/// NaN once *user (a bool) is set, zero before.
void NanForcing(double, const double*, double* g, void* user) noexcept {
  g[0] = *static_cast<bool*>(user) ? std::nan("") : 0.0;
  g[1] = 0.0;
}

TEST(LinearRk, NonFiniteResultIsReportedAndStateKept) {
  bool poison = false;
  const LinearRkOperators ops(Oscillator(), {.dt = 0.01});
  LinearRkWorkspace ws(ops);
  const HeldRemainderMaps maps(ops, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd());
  double y[2] = {1.0, 0.0};
  EXPECT_EQ(LinearRkStep(ops, ws, 0.0, y, &NanForcing, &poison), IntegratorStatus::kOk);
  const double kept[2] = {y[0], y[1]};
  poison = true;
  EXPECT_EQ(LinearRkStep(ops, ws, 0.01, y, &NanForcing, &poison), IntegratorStatus::kNonFinite);
  EXPECT_EQ(y[0], kept[0]);
  EXPECT_EQ(y[1], kept[1]);
  const double g[2] = {std::nan(""), 0.0};
  double scratch[2] = {0.0, 0.0};
  EXPECT_EQ(HeldRemainderStep(maps, g, y, scratch), IntegratorStatus::kNonFinite);
  EXPECT_EQ(y[0], kept[0]);
  EXPECT_EQ(y[1], kept[1]);
}

}  // namespace
}  // namespace aar
