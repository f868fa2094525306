/// \file
/// Benchmark of one modal-simulator step (DESIGN §9): the default configuration (C-130/Gripen)
/// with every flow field on (vortices, slipstreams, the receiver's bow wave with the receiver
/// of approach.yaml, moderate turbulence), against the number of functions per direction
/// (axial = lateral = 4, 8, 12, 16, 24), and the default size. Inputs cycle through the approach
/// scenario. Report µs per step; the real-time factor at the default rate is 1 / (rate x step).

#include <memory>
#include <string>

#include <benchmark/benchmark.h>

#include "core/config/config.hpp"
#include "core/config/model_params.hpp"
#include "core/config/scenario_file.hpp"
#include "core/hose/modal_model.hpp"
#include "core/sim/modal_simulator.hpp"
#include "core/sim/scenario.hpp"

namespace {

const std::string kSource = AAR_SOURCE_DIR;

void Run(benchmark::State& state, std::vector<std::string> sets) {
  sets.push_back("flow.receiver_bow_wave.enabled=true");
  sets.push_back("flow.turbulence.enabled=true");
  sets.push_back("flow.turbulence.severity=moderate");
  const aar::Config config = aar::LoadConfig(kSource + "/config/c130_gripen.yaml", sets);
  const aar::Scenario scenario = aar::LoadScenario(kSource + "/config/scenarios/approach.yaml");
  const aar::ScenarioGeometry geometry = aar::ScenarioGeometryFromConfig(config);
  aar::ModalSimulator sim(aar::HoseSimParamsFromConfig(config));
  const auto frames = static_cast<long>(scenario.duration_s / sim.dt());
  long k = 0;
  for (auto _ : state) {
    const aar::SimInputs in =
        aar::ScenarioInputsAt(scenario, geometry, sim.dt() * static_cast<double>(k % frames));
    benchmark::DoNotOptimize(sim.Step(in));
    ++k;
  }
  state.counters["coordinates"] = static_cast<double>(sim.model().size());
  state.counters["states"] = 2.0 * sim.model().size();
  state.counters["realtime_factor"] =
      benchmark::Counter(sim.dt(), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_ModalStepFunctions(benchmark::State& state) {
  const std::string n = std::to_string(state.range(0));
  Run(state, {"hose.modes.axial=" + n, "hose.modes.lateral=" + n});
}
BENCHMARK(BM_ModalStepFunctions)
    ->Arg(4)
    ->Arg(8)
    ->Arg(12)
    ->Arg(16)
    ->Arg(24)
    ->Unit(benchmark::kMicrosecond);

void BM_ModalStepDefault(benchmark::State& state) { Run(state, {}); }
BENCHMARK(BM_ModalStepDefault)->Unit(benchmark::kMicrosecond);

void BM_ModalStepDefaultSdirk2(benchmark::State& state) {
  Run(state, {"hose.integrator.implicit_table=ARKODE_SDIRK_2_1_2",
              "hose.integrator.explicit_table=ARKODE_ERK_NONE"});
}
BENCHMARK(BM_ModalStepDefaultSdirk2)->Unit(benchmark::kMicrosecond);

}  // namespace
