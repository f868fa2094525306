/// \file
/// aar_sim: the offline command line of aar (DESIGN.md §8). JSON goes to stdout with --json,
/// everything else to stderr; exit codes 0 ok, 2 bad input or configuration.

#include <vector>

#include "core/app/cli.hpp"
#include "core/app/program.hpp"
#include "tools/aar_sim/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"aar_sim: offline tools of the aar hose-drogue simulator", "aar_sim"};
  app.require_subcommand(1);
  app.footer("Exit codes: 0 ok, 1 the computation failed, 2 bad input or configuration.");

  std::vector<aar::sim::Command> commands;
  commands.push_back(aar::sim::AddConfigCommand(app));
  commands.push_back(aar::sim::AddSteadyCommand(app));
  commands.push_back(aar::sim::AddFlowCommand(app));
  commands.push_back(aar::sim::AddModesCommand(app));
  commands.push_back(aar::sim::AddResponseCommand(app));
  commands.push_back(aar::sim::AddRunCommand(app));
  commands.push_back(aar::sim::AddCompareCommand(app));

  if (const int code = aar::cli::Parse(app, argc, argv); code >= 0) return code;
  for (const auto& command : commands) {
    if (command.app->parsed()) return aar::RunGuarded("aar_sim", command.run);
  }
  return aar::kExitBadInput;
}
