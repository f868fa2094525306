/// \file
/// Benchmark of the configuration loader (docs/reliability.md, "Fuzzing"): a six-line file (the
/// `set_fuzz` harness's base) from text, and the shipped configuration from its file with its
/// receiver table. The loader's cost per key bounds the YAML harnesses' rate and the start-up of
/// every batch run.

#include <string>

#include <benchmark/benchmark.h>

#include "core/config/config.hpp"

namespace {

/// Six lines: a nested mapping, a flow-style mapping and a list.
constexpr const char* kSmallText =
    "hose:\n  length_m: 25\n  modes: {lateral: 8}\nflight: {sideslip_deg: 2}\n"
    "node:\n  receiver_ids: [2, 3]\n";

void BM_LoadConfigSmall(benchmark::State& state) {
  for (auto _ : state) {
    aar::Config config = aar::LoadConfigFromString(kSmallText, "small.yaml");
    benchmark::DoNotOptimize(config);
  }
}
BENCHMARK(BM_LoadConfigSmall)->Unit(benchmark::kMicrosecond);

void BM_LoadConfigShipped(benchmark::State& state) {
  const std::string path = std::string(AAR_SOURCE_DIR) + "/config/c130_gripen.yaml";
  for (auto _ : state) {
    aar::Config config = aar::LoadConfig(path);
    benchmark::DoNotOptimize(config);
  }
}
BENCHMARK(BM_LoadConfigShipped)->Unit(benchmark::kMillisecond);

}  // namespace
