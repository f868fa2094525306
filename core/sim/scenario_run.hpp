#pragma once
/// \file
/// Runs a hose simulator through a scenario offline: frame k starts at t_k = k dt with the
/// scenario's inputs at t_k. aar_sim run, aar_sim compare and the lock-step node tests all step
/// through this one loop, so that their input sequences are identical. Not real-time safe (the
/// per-frame callback may do anything).

#include <cstdint>
#include <functional>

#include "core/sim/scenario.hpp"
#include "core/sim/simulator.hpp"

namespace aar {

/// Number of frames of `scenario` at step `dt` [s]: round(duration / dt) [-].
std::int64_t ScenarioFrames(const Scenario& scenario, double dt) noexcept;

/// What a run did.
struct ScenarioRunSummary {
  std::int64_t frames = 0;    ///< frames stepped [-]
  std::int64_t rejected = 0;  ///< steps whose status was not kOk [-]
  double cpu_seconds = 0.0;   ///< process CPU time spent stepping [s]
  double wall_seconds = 0.0;  ///< wall-clock time spent stepping [s]
};

/// Steps `sim` through `scenario` (with `geometry`, the hose exit and probe of the parameters
/// `sim` was built from); after each frame calls `on_frame(k, inputs, outputs)` if given. Timing
/// excludes the callback.
ScenarioRunSummary RunScenario(
    HoseSimulator& sim, const Scenario& scenario, const ScenarioGeometry& geometry,
    const std::function<void(std::int64_t, const SimInputs&, const SimOutputs&)>& on_frame = {});

}  // namespace aar
