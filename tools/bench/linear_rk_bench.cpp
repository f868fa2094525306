/// \file
/// Benchmark of the integrators alone on the modal model's first-order matrix (default size,
/// 64 states; and 6 + 24 + 24 functions, 112 states) with no explicit part: ARKODE's ARKStep
/// (ImexIntegrator), the same stages with precomputed operators (LinearRkStep) and the collapsed
/// held step (HeldRemainderStep); next to them bare dense Eigen mat-vecs of 64, 112, 148 and 152
/// states (double), the unit of the modal step's goal.

#include <memory>
#include <string>

#include <benchmark/benchmark.h>
#include <Eigen/Core>

#include "core/config/config.hpp"
#include "core/config/model_params.hpp"
#include "core/hose/modal_model.hpp"
#include "core/sim/modal_simulator.hpp"
#include "core/solver/imex_integrator.hpp"
#include "core/solver/linear_rk.hpp"

namespace {

/// The first-order matrix of the default model with `lateral` functions per direction.
Eigen::MatrixXd ModalMatrix(int lateral) {
  const aar::Config config =
      aar::LoadConfig(std::string(AAR_SOURCE_DIR) + "/config/c130_gripen.yaml",
                      {"hose.modes.lateral=" + std::to_string(lateral)});
  return aar::ModalSimulator(aar::HoseSimParamsFromConfig(config)).model().FirstOrderMatrix();
}

void NoRemainder(double, const double*, double* g, void* user) noexcept {
  const auto n = *static_cast<const Eigen::Index*>(user);
  Eigen::Map<Eigen::VectorXd>(g, n).setZero();
}

/// ImexIntegrator::Step at range(0) lateral functions.
void BM_ImexIntegratorStep(benchmark::State& state) {
  const Eigen::MatrixXd a = ModalMatrix(static_cast<int>(state.range(0)));
  Eigen::Index n = a.rows();
  aar::ImexIntegrator integrator(a, &NoRemainder, &n, {.dt = 0.01});
  Eigen::VectorXd y = Eigen::VectorXd::Constant(n, 1e-3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(integrator.Step(0.0, y.data()));
    benchmark::ClobberMemory();
  }
  state.counters["states"] = static_cast<double>(n);
}
BENCHMARK(BM_ImexIntegratorStep)->Arg(12)->Arg(24)->Unit(benchmark::kMicrosecond);

/// LinearRkStep (the same ARK324 stages) at range(0) lateral functions.
void BM_LinearRkStep(benchmark::State& state) {
  const Eigen::MatrixXd a = ModalMatrix(static_cast<int>(state.range(0)));
  const aar::LinearRkOperators ops(a, {.dt = 0.01});
  aar::LinearRkWorkspace ws(ops);
  Eigen::VectorXd y = Eigen::VectorXd::Constant(a.rows(), 1e-3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(aar::LinearRkStep(ops, ws, 0.0, y.data(), nullptr, nullptr));
    benchmark::ClobberMemory();
  }
  state.counters["states"] = static_cast<double>(a.rows());
}
BENCHMARK(BM_LinearRkStep)->Arg(12)->Arg(24)->Unit(benchmark::kMicrosecond);

/// HeldRemainderStep (y <- Phi y + Gamma u, u on the velocities) at range(0) lateral functions.
void BM_HeldRemainderStep(benchmark::State& state) {
  const Eigen::MatrixXd a = ModalMatrix(static_cast<int>(state.range(0)));
  const Eigen::Index n = a.rows();
  const aar::LinearRkOperators ops(a, {.dt = 0.01});
  Eigen::MatrixXd input = Eigen::MatrixXd::Zero(n, n / 2);
  input.bottomRows(n / 2).setIdentity();
  const aar::HeldRemainderMaps maps(ops, input, Eigen::MatrixXd());
  Eigen::VectorXd y = Eigen::VectorXd::Constant(n, 1e-3);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(n / 2, 1e-3);
  Eigen::VectorXd scratch(n);
  for (auto _ : state) {
    benchmark::DoNotOptimize(aar::HeldRemainderStep(maps, u.data(), y.data(), scratch.data()));
    benchmark::ClobberMemory();
  }
  state.counters["states"] = static_cast<double>(n);
}
BENCHMARK(BM_HeldRemainderStep)->Arg(12)->Arg(24)->Unit(benchmark::kMicrosecond);

/// A bare dense mat-vec of range(0) states.
void BM_MatVec(benchmark::State& state) {
  const auto n = static_cast<Eigen::Index>(state.range(0));
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n);
  const Eigen::VectorXd x = Eigen::VectorXd::Random(n);
  Eigen::VectorXd y(n);
  for (auto _ : state) {
    y.noalias() = a * x;
    benchmark::DoNotOptimize(y.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_MatVec)->Arg(64)->Arg(112)->Arg(148)->Arg(152)->Unit(benchmark::kMicrosecond);

}  // namespace
