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
///
/// BM_ModalStepDocking times docking frames of the shipped scenarios at node.rate_hz range(1)
/// (default configuration, held method): range(0) 1 the first frame of the tip's strike on the
/// rim (rim_hit.yaml), 2 its frame of largest contact force, 3 a coupled frame (dock.yaml, 1 s
/// after the capture), 0 the free frame of rim_hit at 0.25 s (the probe 2 m behind the basket).
/// Each is stepped from its snapshot, alternating in blocks with the free frame stepped the same
/// way, both in the thread's processor time: ratio_to_free is the frame's cost over the free one.

#include <cmath>
#include <ctime>
#include <memory>
#include <stdexcept>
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
#include "core/sim/sim_io.hpp"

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
  const Eigen::Index size = 2 * Eigen::Index{s.sim->model().size()};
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

/// A frame of a scenario to step again and again: the state before it and its inputs.
struct FrameAt {
  aar::ModalSimState before;
  aar::SimInputs inputs;
};

/// The scenario `name` (config/scenarios) on the default configuration at `rate_hz` [Hz], run once
/// to pick its frames: the free one at 0.25 s and that of docking case `which` (see above).
struct DockingSetup {
  DockingSetup(const std::string& name, int which, long rate_hz) {
    config = aar::LoadConfig(kSource + "/config/c130_gripen.yaml",
                             {"node.rate_hz=" + std::to_string(rate_hz),
                              "node.publish_rate_hz=" + std::to_string(rate_hz)});
    const aar::Scenario scenario = aar::LoadScenario(kSource + "/config/scenarios/" + name);
    const aar::ScenarioGeometry geometry = aar::ScenarioGeometryFromConfig(config);
    sim = std::make_unique<aar::ModalSimulator>(aar::HoseSimParamsFromConfig(config));
    const auto frames = static_cast<long>(scenario.duration_s / sim->dt());
    const auto free_frame = std::lround(0.25 / sim->dt());
    const long coupled_after = std::lround(1.0 / sim->dt());
    free_step.before = sim->MakeState();
    chosen.before = sim->MakeState();
    aar::ModalSimState before = sim->MakeState();
    double peak_N = -1.0;
    long first_coupled = -1;
    bool found = false;
    for (long k = 0; k < frames; ++k) {
      const aar::SimInputs in =
          aar::ScenarioInputsAt(scenario, geometry, sim->dt() * static_cast<double>(k));
      sim->Snapshot(before);
      sim->Step(in);
      const aar::SimOutputs& o = sim->outputs();
      if (k == free_frame) free_step = {before, in};
      const bool contact = o.coupling == aar::CouplingState::kContact;
      if (which == 1 && contact && !found) {
        chosen = {before, in};
        found = true;
      }
      if (which == 2 && contact && o.contact_force_A.norm() > peak_N) {
        peak_N = o.contact_force_A.norm();
        chosen = {before, in};
        found = true;
      }
      if (which == 3 && o.coupling == aar::CouplingState::kCoupled) {
        if (first_coupled < 0) first_coupled = k;
        if (k == first_coupled + coupled_after) {
          chosen = {before, in};
          found = true;
        }
      }
    }
    if (which == 0) {
      chosen = free_step;
      found = true;
    }
    if (!found) throw std::runtime_error(name + ": the docking frame was not reached");
  }
  aar::Config config;
  std::unique_ptr<aar::ModalSimulator> sim;
  FrameAt free_step;
  FrameAt chosen;
};

void BM_ModalStepDocking(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  DockingSetup s(which == 3 ? "dock.yaml" : "rim_hit.yaml", which, state.range(1));
  constexpr int kSteps = 16;
  double frame_s = 0.0;
  double free_s = 0.0;
  for (auto _ : state) {
    const double t0 = ThreadCpuSeconds();
    for (int j = 0; j < kSteps; ++j) {
      s.sim->Restore(s.chosen.before);
      benchmark::DoNotOptimize(s.sim->Step(s.chosen.inputs));
    }
    benchmark::ClobberMemory();
    const double t1 = ThreadCpuSeconds();
    for (int j = 0; j < kSteps; ++j) {
      s.sim->Restore(s.free_step.before);
      benchmark::DoNotOptimize(s.sim->Step(s.free_step.inputs));
    }
    benchmark::ClobberMemory();
    const double t2 = ThreadCpuSeconds();
    frame_s += t1 - t0;
    free_s += t2 - t1;
  }
  const auto steps = static_cast<double>(state.iterations()) * kSteps;
  state.counters["frame_us"] = 1e6 * frame_s / steps;
  state.counters["free_us"] = 1e6 * free_s / steps;
  state.counters["ratio_to_free"] = frame_s / free_s;
}
BENCHMARK(BM_ModalStepDocking)
    ->ArgsProduct({{0, 1, 2, 3}, {50, 100, 1000}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
