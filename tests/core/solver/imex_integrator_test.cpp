#include "core/solver/imex_integrator.hpp"

#include <malloc.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/alloc_counter.hpp"

namespace aar {
namespace {

// q'' + w^2 q = cos t as y = [q, q']: A = [[0, 1], [-w^2, 0]], g = [0, cos t].
// With q(0) = 1, q'(0) = 0 and w = 2: q(t) = (2/3) cos 2t + (1/3) cos t.
constexpr double kOmega = 2.0;

Eigen::MatrixXd OscillatorMatrix(double omega) {
  Eigen::MatrixXd a(2, 2);
  a << 0.0, 1.0, -omega * omega, 0.0;
  return a;
}

void CosineForcing(double t, const double*, double* g, void*) noexcept {
  g[0] = 0.0;
  g[1] = std::cos(t);
}

void NoForcing(double, const double*, double* g, void*) noexcept {
  g[0] = 0.0;
  g[1] = 0.0;
}

double ExactQ(double t) { return 2.0 / 3.0 * std::cos(2.0 * t) + 1.0 / 3.0 * std::cos(t); }

/// Error in q at t_end after integrating with step dt.
double ErrorAt(const ImexParams& base, double dt, double t_end) {
  ImexParams p = base;
  p.dt = dt;
  ImexIntegrator integrator(OscillatorMatrix(kOmega), &CosineForcing, nullptr, p);
  double y[2] = {1.0, 0.0};
  const int steps = static_cast<int>(std::lround(t_end / dt));
  for (int k = 0; k < steps; ++k) {
    EXPECT_EQ(integrator.Step(k * dt, y), IntegratorStatus::kOk);
  }
  return std::abs(y[0] - ExactQ(t_end));
}

/// Observed order from errors at dt and dt/2.
double ObservedOrder(const ImexParams& p, double dt) {
  constexpr double kEnd = 2.0;  // [s], a few periods of both frequencies
  return std::log2(ErrorAt(p, dt, kEnd) / ErrorAt(p, dt / 2.0, kEnd));
}

// Asymptotic range: the leading error term dominates when dt w << 1; allow the next term's
// influence of 0.3 in the exponent below and 0.5 above (superconvergence at a sample point).
constexpr double kOrderBelow = 0.3;
constexpr double kOrderAbove = 0.5;

TEST(ImexIntegrator, ImexArk324HasOrderThree) {
  const ImexParams p{.dt = 0.0,
                     .implicit_table = "ARKODE_ARK324L2SA_DIRK_4_2_3",
                     .explicit_table = "ARKODE_ARK324L2SA_ERK_4_2_3"};
  const double order = ObservedOrder(p, 0.02);
  EXPECT_GT(order, 3.0 - kOrderBelow);
  EXPECT_LT(order, 3.0 + kOrderAbove);
}

TEST(ImexIntegrator, ImexArk436HasOrderFour) {
  const ImexParams p{.dt = 0.0,
                     .implicit_table = "ARKODE_ARK436L2SA_DIRK_6_3_4",
                     .explicit_table = "ARKODE_ARK436L2SA_ERK_6_3_4"};
  const double order = ObservedOrder(p, 0.04);
  EXPECT_GT(order, 4.0 - kOrderBelow);
  EXPECT_LT(order, 4.0 + kOrderAbove);
}

TEST(ImexIntegrator, SdirkAloneHasOrderTwo) {
  const ImexParams p{
      .dt = 0.0, .implicit_table = "ARKODE_SDIRK_2_1_2", .explicit_table = "ARKODE_ERK_NONE"};
  const double order = ObservedOrder(p, 0.01);
  EXPECT_GT(order, 2.0 - kOrderBelow);
  EXPECT_LT(order, 2.0 + kOrderAbove);
}

TEST(ImexIntegrator, StiffModeDoesNotGrowAtTheFrameStep) {
  // an axial-like mode at 500 Hz with dt = 0.02 s: omega dt = 63, far beyond any explicit limit
  constexpr double kStiffOmega = 2.0 * 3.14159265358979 * 500.0;  // [rad/s]
  constexpr double kDt = 0.02;                                    // [s]
  // L-stable implicit part (R(inf) = 0): the mode is damped numerically and its energy never
  // exceeds the initial one; allow rounding (k eps, k = 100). After 1000 steps it has decayed.
  constexpr double kGrowthTol = 100 * 2.2e-16;
  constexpr double kDecayedFraction = 1e-6;
  ImexIntegrator integrator(OscillatorMatrix(kStiffOmega), &NoForcing, nullptr, {.dt = kDt});
  double y[2] = {1e-3, 0.0};
  auto energy = [&] { return kStiffOmega * kStiffOmega * y[0] * y[0] + y[1] * y[1]; };
  const double initial = energy();
  for (int k = 0; k < 1000; ++k) {
    ASSERT_EQ(integrator.Step(k * kDt, y), IntegratorStatus::kOk);
    ASSERT_LE(energy(), initial * (1.0 + kGrowthTol)) << "step " << k;
  }
  EXPECT_LT(energy(), kDecayedFraction * initial);
}

TEST(ImexIntegrator, FactorisesOnceBeforeRealTime) {
  ImexIntegrator integrator(OscillatorMatrix(kOmega), &CosineForcing, nullptr, {.dt = 0.01});
  EXPECT_EQ(integrator.factorisations(), 1);
  double y[2] = {1.0, 0.0};
  for (int k = 0; k < 1000; ++k) integrator.Step(k * 0.01, y);
  EXPECT_EQ(integrator.factorisations(), 1);
}

TEST(ImexIntegrator, StepsAllocateNothing) {
  ImexIntegrator integrator(OscillatorMatrix(kOmega), &CosineForcing, nullptr, {.dt = 0.01});
  double y[2] = {1.0, 0.0};
  test::AllocationCounter counter;
  for (int k = 0; k < 10000; ++k) integrator.Step(k * 0.01, y);
  EXPECT_EQ(counter.count(), 0u);
}

TEST(ImexIntegrator, StepIsAPureFunctionOfTimeAndState) {
  ImexIntegrator integrator(OscillatorMatrix(kOmega), &CosineForcing, nullptr, {.dt = 0.01});
  double y[2] = {1.0, 0.0};
  for (int k = 0; k < 50; ++k) integrator.Step(k * 0.01, y);
  const double snapshot[2] = {y[0], y[1]};
  double a[2] = {snapshot[0], snapshot[1]};
  double b[2] = {snapshot[0], snapshot[1]};
  integrator.Step(0.5, a);
  integrator.Step(0.77, y);  // something else in between
  integrator.Step(0.5, b);
  EXPECT_EQ(a[0], b[0]);  // bit-identical replay from a restored snapshot
  EXPECT_EQ(a[1], b[1]);
}

/// NaN once *user (a bool) is set, zero before.
void NanForcing(double, const double*, double* g, void* user) noexcept {
  g[0] = *static_cast<bool*>(user) ? std::nan("") : 0.0;
  g[1] = 0.0;
}

TEST(ImexIntegrator, NonFiniteResultIsReportedAndStateKept) {
  bool poison = false;
  ImexIntegrator integrator(OscillatorMatrix(kOmega), &NanForcing, &poison, {.dt = 0.01});
  double y[2] = {1.0, 0.0};
  EXPECT_EQ(integrator.Step(0.0, y), IntegratorStatus::kOk);
  const double kept[2] = {y[0], y[1]};
  poison = true;
  EXPECT_NE(integrator.Step(0.01, y), IntegratorStatus::kOk);
  EXPECT_EQ(y[0], kept[0]);
  EXPECT_EQ(y[1], kept[1]);
}

TEST(ImexIntegrator, TableNamesAreCheckedWithoutArkode) {
  EXPECT_EQ(CheckTableNames("ARKODE_ARK436L2SA_DIRK_6_3_4", "ARKODE_ARK436L2SA_ERK_6_3_4"), "");
  EXPECT_EQ(CheckTableNames("ARKODE_SDIRK_2_1_2", "ARKODE_ERK_NONE"), "");
  EXPECT_NE(CheckTableNames("ARKODE_SDIRK_2_1_2", "ARKODE_HEUN_EULER_2_1_2").find("has none"),
            std::string::npos);
  EXPECT_NE(CheckTableNames("ARKODE_ARK324L2SA_DIRK_4_2_3", "ARKODE_ARK436L2SA_ERK_6_3_4")
                .find("use ARKODE_ARK324L2SA_ERK_4_2_3"),
            std::string::npos);
  EXPECT_NE(CheckTableNames("NO_SUCH", "ARKODE_ERK_NONE").find("not an ARKODE DIRK table"),
            std::string::npos);
}

TEST(ImexIntegrator, UnknownTableNameIsRejectedAtConstruction) {
  EXPECT_THROW(ImexIntegrator(OscillatorMatrix(kOmega), &NoForcing, nullptr,
                              {.dt = 0.01, .implicit_table = "ARKODE_NO_SUCH_TABLE"}),
               std::invalid_argument);
  EXPECT_THROW(ImexIntegrator(OscillatorMatrix(kOmega), &NoForcing, nullptr,
                              {.dt = 0.01, .explicit_table = "ARKODE_NO_SUCH_ERK"}),
               std::invalid_argument);
}

// A constructor that throws after ARKODE has allocated (its first step is not finite, as with
// hose.axial_stiffness_N = 1e308) frees it all:
// the heap in use after many such throws is what it was before. One set-up holds ~27 kB in ~130
// blocks (SUNDIALS 6.4, two states); kThrows of them leaking would show as kThrows times that.
constexpr int kThrows = 50;
constexpr std::size_t kHeapSlack_bytes = 4096;  // malloc's own bookkeeping may move a page

TEST(ImexIntegrator, AThrowingConstructorFreesEverySundialsObject) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::MatrixXd a(2, 2);
  a << 0.0, nan, -1.0, 0.0;  // the first step is not finite
  auto attempt = [&] {
    try {
      ImexIntegrator integrator(a, &NoForcing, nullptr, ImexParams{});
      ADD_FAILURE() << "a non-finite first step was accepted";
    } catch (const std::runtime_error&) {
    }
  };
  attempt();  // first-use allocations of the libraries (tables, gtest) before the baseline
  const std::size_t before = mallinfo2().uordblks;
  for (int k = 0; k < kThrows; ++k) attempt();
  const std::size_t after = mallinfo2().uordblks;
  EXPECT_LE(after, before + kHeapSlack_bytes) << "heap grew by " << after - before << " bytes";
}

}  // namespace
}  // namespace aar
