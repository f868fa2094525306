#pragma once
/// \file
/// Subcommands of aar_sim. Each Add* function adds one subcommand to the root app and returns how
/// to run it once the command line has been parsed.

#include <functional>
#include <vector>

#include <CLI/CLI.hpp>

namespace aar::sim {

/// A subcommand and the function that runs it (returns the exit code; may throw ConfigError or
/// InputError, which main() turns into exit code 2).
struct Command {
  CLI::App* app = nullptr;   ///< the subcommand's parser
  std::function<int()> run;  ///< its body
};

/// `aar_sim config`: load, validate and print the resolved configuration.
Command AddConfigCommand(CLI::App& root);

/// `aar_sim steady`: the nonlinear steady state of hose and basket, free or held end.
Command AddSteadyCommand(CLI::App& root);
/// `aar_sim flow`: the tanker's flow field at a point, or a slice as CSV and PNG.
Command AddFlowCommand(CLI::App& root);

/// `aar_sim modes`: natural frequencies and damping of the linearised hose-basket system.
Command AddModesCommand(CLI::App& root);

/// `aar_sim response`: transfer functions of both linearised models from exit sway and heave.
Command AddResponseCommand(CLI::App& root);

/// `aar_sim run`: an offline run of a scenario (time histories, summary, plot).
Command AddRunCommand(CLI::App& root);

/// `aar_sim compare`: the modal and the reference model on one scenario, side by side.
Command AddCompareCommand(CLI::App& root);

}  // namespace aar::sim
