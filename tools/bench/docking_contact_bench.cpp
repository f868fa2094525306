/// \file
/// Benchmark of the docking contact step (core/drogue/docking_contact.hpp) and of one docking
/// frame (core/drogue/docking.hpp) with the default configuration: a probe far from the basket
/// (one swept test per frame), a probe striking the rim within the frame, a probe pressed into
/// the canopy for the whole frame (every sub-step in contact), at the frame rates range(0) [Hz].
/// Each iteration steps the same frame from the same state, so the cost is stationary. Compare
/// with BM_ModalStepDefault (modal_simulator_bench.cpp), the free modal step, in the same run.

#include <cmath>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>

#include "core/config/config.hpp"
#include "core/config/docking_config.hpp"
#include "core/drogue/docking.hpp"

namespace {

const std::string kSource = AAR_SOURCE_DIR;

aar::DockingParams Params() {
  return aar::DockingParamsFromConfig(aar::LoadConfig(kSource + "/config/c130_gripen.yaml"));
}

/// The default basket as a free rigid body at the origin of A, axis along x_A.
aar::BasketMotion FreeBasket() {
  aar::BasketMotion b;
  b.mobility =
      aar::RigidBasketMobility(29.5, aar::Vec3::Zero(), aar::Vec3(1.3, 1.0, 1.0).asDiagonal());
  return b;
}

enum class Case { kFar, kRimStrike, kCanopyPress };

aar::DockingInputs Inputs(const aar::DockingParams& params, Case c, double dt) {
  const aar::BasketGeometry& g = params.contact.basket;
  const double reach = params.contact.probe_types[0].tip_radius + g.rim_tube_radius;
  aar::DockingInputs in;
  in.basket = FreeBasket();
  in.probe_count = 1;
  in.receiver_ids[0] = 2;
  aar::ProbeMotion& p = in.probes[0];
  p.active = true;
  p.v_AP = aar::Vec3(2.0, 0.0, 0.0);
  switch (c) {
    case Case::kFar:
      p.p_AP = aar::Vec3(g.rim_x() - 5.0, 0.3, 0.4);
      break;
    case Case::kRimStrike:  // touches a quarter into the frame
      p.p_AP = aar::Vec3(g.rim_x() - reach - 0.25 * dt * 2.0, g.rim_radius, 0.0);
      break;
    case Case::kCanopyPress: {
      // 5 mm into the canopy at mid-depth from inside, pushing on at 0.2 m/s, the basket's
      // drag holding it back (free acceleration aft)
      const double dx = -g.canopy_depth;
      const double drho = g.rim_radius - g.throat_radius;
      const double len = std::hypot(dx, drho);
      const aar::Vec3 n_out(drho / len, -dx / len, 0.0);
      const aar::Vec3 surface(-g.throat_depth - 0.5 * g.canopy_depth,
                              0.5 * (g.throat_radius + g.rim_radius), 0.0);
      p.p_AP = surface - (params.contact.probe_types[0].tip_radius - 0.005) * n_out;
      p.v_AP = aar::Vec3(0.2, 0.0, 0.0);
      in.basket.a_free_AD = aar::Vec3(-30.0, 0.0, 0.0);
      break;
    }
  }
  return in;
}

void RunContact(benchmark::State& state, Case c) {
  const aar::DockingParams params = Params();
  const double dt = 1.0 / static_cast<double>(state.range(0));
  const aar::DockingInputs docking_in = Inputs(params, c, dt);
  aar::DockingContactInputs in;
  in.basket = docking_in.basket;
  in.probe_count = docking_in.probe_count;
  in.probes = docking_in.probes;
  auto ws = std::make_unique<aar::DockingContactWorkspace>();
  auto out = std::make_unique<aar::DockingContactResult>();
  double substeps = 0.0;
  for (auto _ : state) {
    aar::DockingContactState s;
    benchmark::DoNotOptimize(aar::StepDockingContact(params.contact, s, *ws, in, dt, *out));
    benchmark::ClobberMemory();
    substeps += out->substeps;
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["substeps"] = substeps / iterations;
  state.counters["time_per_substep"] =
      benchmark::Counter(substeps > 0.0 ? substeps : iterations,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_ContactFar(benchmark::State& state) { RunContact(state, Case::kFar); }
BENCHMARK(BM_ContactFar)->Arg(50)->Arg(1000)->Unit(benchmark::kMicrosecond);

void BM_ContactRimStrike(benchmark::State& state) { RunContact(state, Case::kRimStrike); }
BENCHMARK(BM_ContactRimStrike)->Arg(50)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

void BM_ContactCanopyPress(benchmark::State& state) { RunContact(state, Case::kCanopyPress); }
BENCHMARK(BM_ContactCanopyPress)->Arg(50)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

/// One whole docking frame (latch, contact, episodes, approaches) with the canopy press.
void BM_DockingFrameCanopyPress(benchmark::State& state) {
  const aar::DockingParams params = Params();
  const double dt = 1.0 / static_cast<double>(state.range(0));
  const aar::DockingInputs in = Inputs(params, Case::kCanopyPress, dt);
  auto ws = std::make_unique<aar::DockingWorkspace>();
  auto out = std::make_unique<aar::DockingOutputs>();
  for (auto _ : state) {
    aar::DockingState s;
    benchmark::DoNotOptimize(aar::StepDocking(params, s, *ws, in, dt, *out));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_DockingFrameCanopyPress)->Arg(50)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace
