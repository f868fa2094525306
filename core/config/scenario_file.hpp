#pragma once
/// \file
/// Scenario files (config/scenarios/*.yaml; format in docs/scenario_format.md): reading and
/// validating them into the trajectory of core/sim/scenario.hpp, and the configuration a scenario
/// runs with. Not real-time safe (throws InputError or ConfigError with file, line and key).

#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/sim/scenario.hpp"

namespace aar {

/// Loads and validates a scenario file; unknown keys, a key given twice and a file without keys
/// are errors, and the file must be a regular file of at most kMaxYamlFileBytes
/// (core/config/input_file.hpp). Throws InputError naming the file, line, key and value.
Scenario LoadScenario(const std::string& path);

/// Validates and prepares a scenario given as YAML text (`origin` names it in messages). Throws
/// InputError.
Scenario LoadScenarioFromString(const std::string& yaml_text, const std::string& origin);

/// The hose exit and probe tips of a configuration (tanker.hose_exit_m, receiver.probe_tip_m,
/// and the tips of receiver.other_types by their ids).
ScenarioGeometry ScenarioGeometryFromConfig(const Config& config);

/// Loads a configuration for a scenario: the scenario's config_overrides first, then `sets`
/// (the command line's --set, which win). Throws ConfigError.
Config LoadConfigForScenario(const std::string& config_path, const Scenario& scenario,
                             const std::vector<std::string>& sets);

}  // namespace aar
