#include "core/sim/scenario_run.hpp"

#include <chrono>
#include <cmath>
#include <ctime>

namespace aar {
namespace {

double CpuSeconds() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

std::int64_t ScenarioFrames(const Scenario& scenario, double dt) noexcept {
  return dt > 0.0 ? std::llround(scenario.duration_s / dt) : 0;
}

ScenarioRunSummary RunScenario(
    HoseSimulator& sim, const Scenario& scenario, const ScenarioGeometry& geometry,
    const std::function<void(std::int64_t, const SimInputs&, const SimOutputs&)>& on_frame) {
  ScenarioRunSummary summary;
  const double dt = sim.dt();
  const std::int64_t frames = ScenarioFrames(scenario, dt);
  for (std::int64_t k = 0; k < frames; ++k) {
    const SimInputs inputs = ScenarioInputsAt(scenario, geometry, static_cast<double>(k) * dt);
    const double cpu0 = CpuSeconds();
    const auto wall0 = std::chrono::steady_clock::now();
    const SimStatus status = sim.Step(inputs);
    summary.cpu_seconds += CpuSeconds() - cpu0;
    summary.wall_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (status != SimStatus::kOk) ++summary.rejected;
    ++summary.frames;
    if (on_frame) on_frame(k, inputs, sim.outputs());
  }
  return summary;
}

}  // namespace aar
