/// \file
/// Benchmark of one modal-simulator step (DESIGN §9): the default configuration (C-130/Gripen)
/// with every flow field on (vortices, slipstreams, the receiver's bow wave with the receiver
/// of approach.yaml, moderate turbulence), against the number of functions per direction
/// (axial = lateral = 4, 8, 12, 16, 24), at the default size, and with each
/// hose.integrator.method (arkode, stages, held). Inputs cycle through the approach scenario,
/// computed before the timing. Report µs per step; the real-time factor at the default rate is
/// 1 / (rate x step).
///
/// BM_ModalStepInMatVecs times the step and a bare dense mat-vec of the state's size (2n x 2n,
/// Eigen, double) alternately in one loop, in the thread's processor time, so that both see the
/// same machine: its counter matvecs_per_step is the step's cost in mat-vecs of its own size.

#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <Eigen/Core>

#include "core/config/config.hpp"
#include "core/config/model_params.hpp"
#include "core/config/scenario_file.hpp"
#include "core/hose/modal_model.hpp"
#include "core/sim/modal_simulator.hpp"
#include "core/sim/scenario.hpp"

namespace {

const std::string kSource = AAR_SOURCE_DIR;

/// The simulator of the default configuration with every flow field on and `sets`, and the
/// approach's inputs at every frame.
struct StepSetup {
  explicit StepSetup(std::vector<std::string> sets) {
    sets.push_back("flow.receiver_bow_wave.enabled=true");
    sets.push_back("flow.turbulence.enabled=true");
    sets.push_back("flow.turbulence.severity=moderate");
    config = aar::LoadConfig(kSource + "/config/c130_gripen.yaml", sets);
    const aar::Scenario scenario = aar::LoadScenario(kSource + "/config/scenarios/approach.yaml");
    const aar::ScenarioGeometry geometry = aar::ScenarioGeometryFromConfig(config);
    sim = std::make_unique<aar::ModalSimulator>(aar::HoseSimParamsFromConfig(config));
    const auto frames = static_cast<long>(scenario.duration_s / sim->dt());
    for (long k = 0; k < frames; ++k) {
      inputs.push_back(
          aar::ScenarioInputsAt(scenario, geometry, sim->dt() * static_cast<double>(k)));
    }
  }
  aar::Config config;
  std::unique_ptr<aar::ModalSimulator> sim;
  std::vector<aar::SimInputs> inputs;
};

void Run(benchmark::State& state, const std::vector<std::string>& sets) {
  StepSetup s(sets);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.sim->Step(s.inputs[k]));
    k = k + 1 == s.inputs.size() ? 0 : k + 1;
  }
  state.counters["coordinates"] = static_cast<double>(s.sim->model().size());
  state.counters["states"] = 2.0 * s.sim->model().size();
  state.counters["realtime_factor"] =
      benchmark::Counter(s.sim->dt(), benchmark::Counter::kIsIterationInvariantRate);
}

std::string Method(int method) {
  return std::string("hose.integrator.method=") +
         (method == 0 ? "arkode" : (method == 1 ? "stages" : "held"));
}

/// range(0) functions per direction (axial = lateral), range(1) the method (0 arkode, 1 stages,
/// 2 held).
void BM_ModalStepFunctions(benchmark::State& state) {
  const std::string n = std::to_string(state.range(0));
  Run(state, {"hose.modes.axial=" + n, "hose.modes.lateral=" + n,
              Method(static_cast<int>(state.range(1)))});
}
BENCHMARK(BM_ModalStepFunctions)
    ->ArgsProduct({{4, 8, 12, 16, 24}, {0, 2}})
    ->Unit(benchmark::kMicrosecond);

/// The default size (6 axial, 12 + 12 lateral) with the method range(0).
void BM_ModalStepDefault(benchmark::State& state) {
  Run(state, {Method(static_cast<int>(state.range(0)))});
}
BENCHMARK(BM_ModalStepDefault)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

/// The held method over exactly one pass of the approach's inputs (4000 frames): a fixed input
/// mix, for counting instructions per step (valgrind --tool=callgrind
/// --toggle-collect='aar::ModalSimulator::Step*'), which the timed runs' varying iteration
/// counts would change.
void BM_ModalStepHeldApproachPass(benchmark::State& state) { Run(state, {Method(2)}); }
BENCHMARK(BM_ModalStepHeldApproachPass)->Iterations(4000)->Unit(benchmark::kMicrosecond);

/// 6 axial and 24 + 24 lateral functions with the method range(0).
void BM_ModalStepLateral24(benchmark::State& state) {
  Run(state, {"hose.modes.lateral=24", Method(static_cast<int>(state.range(0)))});
}
BENCHMARK(BM_ModalStepLateral24)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

void BM_ModalStepDefaultSdirk2(benchmark::State& state) {
  Run(state, {"hose.integrator.implicit_table=ARKODE_SDIRK_2_1_2",
              "hose.integrator.explicit_table=ARKODE_ERK_NONE"});
}
BENCHMARK(BM_ModalStepDefaultSdirk2)->Unit(benchmark::kMicrosecond);

/// Processor time of the calling thread [s]: unlike the wall clock it does not count the time
/// the thread waits for a core on a shared machine.
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// The step with the method range(0) at range(1) lateral functions (6 axial), alternating with
/// bare mat-vecs of the state's size: each iteration is a block of kSteps consecutive steps and
/// then kSteps x kMatVecs mat-vecs, each block timed in the thread's processor time.
void BM_ModalStepInMatVecs(benchmark::State& state) {
  const int method = static_cast<int>(state.range(0));
  StepSetup s({"hose.modes.lateral=" + std::to_string(state.range(1)), Method(method)});
  const auto size = static_cast<Eigen::Index>(2 * s.sim->model().size());
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(size, size);
  Eigen::VectorXd x = Eigen::VectorXd::Random(size);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(size);
  constexpr int kSteps = 16;
  constexpr int kMatVecs = 8;
  double step_s = 0.0;
  double matvec_s = 0.0;
  std::size_t k = 0;
  for (auto _ : state) {
    const double t0 = ThreadCpuSeconds();
    for (int j = 0; j < kSteps; ++j) {
      benchmark::DoNotOptimize(s.sim->Step(s.inputs[k]));
      k = k + 1 == s.inputs.size() ? 0 : k + 1;
    }
    benchmark::ClobberMemory();
    const double t1 = ThreadCpuSeconds();
    for (int j = 0; j < kSteps * kMatVecs; ++j) {
      y.noalias() = a * x;
      benchmark::DoNotOptimize(y.data());
      benchmark::ClobberMemory();
    }
    const double t2 = ThreadCpuSeconds();
    step_s += t1 - t0;
    matvec_s += t2 - t1;
  }
  const auto steps = static_cast<double>(state.iterations()) * kSteps;
  state.counters["states"] = static_cast<double>(size);
  state.counters["step_us"] = 1e6 * step_s / steps;
  state.counters["matvec_us"] = 1e6 * matvec_s / (steps * kMatVecs);
  state.counters["matvecs_per_step"] = kMatVecs * step_s / matvec_s;
}
BENCHMARK(BM_ModalStepInMatVecs)->ArgsProduct({{0, 1, 2}, {12, 24}})->Unit(benchmark::kMicrosecond);

}  // namespace
