/// \file
/// Benchmark of the total flow field (DESIGN §9): the default configuration, 64 points along a
/// sagging 30 m hose behind the hose exit. Each term alone (free stream plus that term), and
/// everything on: wing-tip vortices, slipstreams, the receiver's bow wave (its reference point
/// 10 m behind and 1 m below the basket, so that the hose's last metres lie in its table's box)
/// and the Dryden turbulence with a state.

#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/config/config.hpp"
#include "core/config/model_params.hpp"
#include "core/flow/flow_field.hpp"

namespace {

/// The points, the inputs and the parameters of one benchmark.
struct Setup {
  aar::FlowFieldParams params;
  aar::DrydenState turbulence;
  aar::FlowFieldInputs inputs;
  std::vector<aar::Vec3> p;
  int in_box = 0;  ///< points inside the receiver table's box [-]
};

Setup MakeSetup(int n) {
  const aar::Config config =
      aar::LoadConfig(std::string(AAR_SOURCE_DIR) + "/config/c130_gripen.yaml",
                      {"flow.tanker_wake.enabled=true", "flow.slipstream.enabled=true",
                       "flow.receiver_bow_wave.enabled=true", "flow.turbulence.enabled=true"});
  Setup s{aar::FlowFieldParamsFromConfig(config), {}, {}, {}, 0};
  s.turbulence = s.params.turbulence.MakeState();
  const aar::Vec3 exit = s.params.turbulence_reference_T;
  for (int i = 0; i < n; ++i) {
    const double arc = 30.0 * i / (n - 1);  // along a sagging 30 m hose
    s.p.push_back(exit + aar::Vec3(-0.95 * arc, 0.0, 0.3 * arc * arc / 30.0));
  }
  aar::FlowFieldInputs& in = s.inputs;
  in.alpha = 0.04;
  in.q_WT = aar::QuatFromEuler(0.0, 0.04, 0.0);
  in.receiver_present = true;
  in.p_TR = s.p.back() + aar::Vec3(-10.0, 0.0, 1.0);
  in.q_TR = aar::Quat::Identity();  // the tanker's attitude, speed and angles
  in.receiver_airspeed_mps = s.params.airspeed;
  in.receiver_alpha_rad = in.alpha;
  in.receiver_beta_rad = in.beta;
  for (const aar::Vec3& p_T : s.p) s.in_box += s.params.receiver_table->Contains(p_T - in.p_TR);
  return s;
}

void Run(benchmark::State& state, const Setup& s) {
  auto workspace = std::make_unique<aar::FlowFieldWorkspace>();
  std::vector<aar::Vec3> v(s.p.size());
  std::vector<aar::FlowTermIncrements> terms(s.p.size());
  aar::FlowFieldInputs inputs = s.inputs;
  inputs.turbulence = &s.turbulence;
  for (auto _ : state) {
    const auto status = aar::EvaluateFlowField(s.params, *workspace, inputs, s.p, v, terms);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(v.data());
    benchmark::ClobberMemory();
  }
  const double points = static_cast<double>(state.iterations()) * static_cast<double>(s.p.size());
  state.SetItemsProcessed(static_cast<int64_t>(points));
  state.counters["ns_per_point"] =
      benchmark::Counter(points, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["points_in_box"] = s.in_box;
}

/// Everything on at range(0) points.
void BM_FlowFieldEverything(benchmark::State& state) {
  Run(state, MakeSetup(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_FlowFieldEverything)->Arg(64);

/// The free stream plus the one term range(1) (0 = the free stream alone) at range(0) points.
void BM_FlowFieldOneTerm(benchmark::State& state) {
  Setup s = MakeSetup(static_cast<int>(state.range(0)));
  const auto term = static_cast<aar::FlowTerm>(state.range(1));
  s.params.tanker_wake_enabled = term == aar::kFlowTankerWake;
  s.params.slipstream_enabled = term == aar::kFlowSlipstream;
  s.params.bow_wave_enabled = term == aar::kFlowReceiverBowWave;
  s.params.turbulence_enabled = term == aar::kFlowTurbulence;
  state.SetLabel(aar::FlowTermName(term));
  Run(state, s);
}
BENCHMARK(BM_FlowFieldOneTerm)
    ->Args({64, aar::kFlowFreeStream})
    ->Args({64, aar::kFlowTankerWake})
    ->Args({64, aar::kFlowSlipstream})
    ->Args({64, aar::kFlowReceiverBowWave})
    ->Args({64, aar::kFlowTurbulence});

/// The worst case for the bow wave: 64 points inside the receiver table's box, everything on.
void BM_FlowFieldInsideBowWaveBox(benchmark::State& state) {
  Setup s = MakeSetup(static_cast<int>(state.range(0)));
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(s.p.size() - 1);
    s.p[i] = s.inputs.p_TR + aar::Vec3(1.5 + 9.0 * t, 0.3 - 2.0 * t, -0.7 - 2.0 * t);
  }
  s.in_box = 0;
  for (const aar::Vec3& p_T : s.p) {
    s.in_box += s.params.receiver_table->Contains(p_T - s.inputs.p_TR);
  }
  Run(state, s);
}
BENCHMARK(BM_FlowFieldInsideBowWaveBox)->Arg(64);

/// The worst case for the slipstream: 64 points inside the outer right propeller's slipstream,
/// everything on.
void BM_FlowFieldInsideSlipstream(benchmark::State& state) {
  Setup s = MakeSetup(static_cast<int>(state.range(0)));
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    s.p[i] = aar::Vec3(2.0 - 0.5 * static_cast<double>(i), 9.9 + 1.2, 0.6 + 0.3);
  }
  s.in_box = 0;
  Run(state, s);
}
BENCHMARK(BM_FlowFieldInsideSlipstream)->Arg(64);

}  // namespace

BENCHMARK_MAIN();
