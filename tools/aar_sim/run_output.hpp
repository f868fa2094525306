#pragma once
/// \file
/// One offline run of a scenario and what `aar_sim run` writes of it: history.csv,
/// coefficients.csv and summary.json in a folder, fig12.png on request. `aar_sim run` and
/// `aar_sim batch` both write through here, so a batch's runs are the single runs' files. Not
/// real-time safe.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/config/config.hpp"
#include "core/sim/scenario.hpp"
#include "core/sim/simulator.hpp"

namespace aar::sim {

/// How a run is written.
struct RunWriteOptions {
  std::string out;                ///< output folder (created)
  bool plot = false;              ///< also draw fig12.png
  std::vector<std::string> sets;  ///< the --set list the configuration was loaded with (recorded)
  /// Called after every frame with the frames done and the simulated time [s] (may be empty).
  std::function<void(std::int64_t, double)> on_frame;
};

/// Steps `sim` (built from `config`) through `scenario` and writes the run's files into
/// options.out. Returns the summary (also written as summary.json): frames, rejected steps,
/// completeness, CPU time of the stepping thread, basket lateral range, peak root tension,
/// re-linearisations, the final state's fingerprint. Throws InputError when the folder or a
/// file cannot be written (or a text for the plot holds a control character),
/// std::runtime_error when gnuplot fails.
nlohmann::json RunAndWrite(HoseSimulator& sim, const Scenario& scenario, const Config& config,
                           const RunWriteOptions& options);

/// The FNV-1a fingerprint of the running model's final state (its doubles) as 16 hex digits.
std::string FinalStateHash(const HoseSimulator& sim);

}  // namespace aar::sim
