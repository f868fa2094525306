/// \file
/// aar_node: the hard-real-time hose-drogue simulator node (DESIGN.md §5, §8). Subscribes to the
/// aircraft states over DDS, steps the modal simulator at node.rate_hz and publishes HoseModel,
/// HoseState, NodeHealth and CouplingEvent. --demo plays the approach scenario in the same
/// process, with a live status line. Exit codes: 0 ok (also after SIGINT/SIGTERM), 2 bad input.

#include <filesystem>
#include <string>

#include "core/app/cli.hpp"
#include "core/app/program.hpp"
#include "core/config/scenario_file.hpp"
#include "core/sim/scenario.hpp"
#include "core/sim/scenario_run.hpp"
#include "node/app/node_app.hpp"
#include "node/app/stop_signal.hpp"

int main(int argc, char** argv) {
  const std::atomic<bool>& stop = aar::node::InstallStopSignals();
  CLI::App app{"aar_node: real-time hose-drogue simulator node (DDS)", "aar_node"};
  aar::cli::ConfigOptions config_options;
  aar::cli::AddConfigOptions(app, config_options);
  aar::node::NodeRunOptions options;
  app.add_flag("--demo", options.demo,
               "play the approach scenario in this process and show a live status");
  app.add_option("--scenario", options.scenario,
                 "scenario of the demo (default: scenarios/approach.yaml beside the config)")
      ->type_name("FILE");
  app.add_option("--duration", options.duration_s, "stop after this many seconds (0 = never)")
      ->check(aar::cli::FiniteNumber())
      ->check(CLI::NonNegativeNumber)
      ->type_name("S");
  bool quiet = false;
  app.add_flag("--quiet", quiet, "no status line or summary");
  app.footer("Exit codes: 0 ok (also after SIGINT/SIGTERM), 1 failure, 2 bad input.");
  if (const int code = aar::cli::Parse(app, argc, argv); code >= 0) return code;

  return aar::RunGuarded("aar_node", [&] {
    if (options.demo && options.scenario.empty()) {
      options.scenario =
          (std::filesystem::path(config_options.path).parent_path() / "scenarios/approach.yaml")
              .string();
    }
    // the demo's scenario may switch parts of the physics on (its config_overrides, e.g. the
    // receiver's bow wave): applied before the command line's --set, as aar_sim run does
    const aar::Config config =
        options.demo
            ? aar::LoadConfigForScenario(config_options.path, aar::LoadScenario(options.scenario),
                                         config_options.sets)
            : aar::cli::Load(config_options);
    options.status_line = !quiet;
    return aar::node::RunNode(config, options, stop);
  });
}
