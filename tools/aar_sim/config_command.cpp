#include <iostream>
#include <memory>

#include "core/app/cli.hpp"
#include "core/config/config.hpp"
#include "tools/aar_sim/commands.hpp"

namespace aar::sim {

Command AddConfigCommand(CLI::App& root) {
  struct Options {
    cli::ConfigOptions config;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* app = root.add_subcommand(
      "config", "load and validate a configuration, print it resolved (every key, SI units)");
  cli::AddConfigOptions(*app, options->config);
  app->add_flag("--json", options->json, "print JSON to stdout instead of YAML to stderr");
  return {app, [options] {
            const Config config = cli::Load(options->config);
            const std::string yaml = ConfigToYaml(config);
            if (options->json) {
              std::cout << cli::YamlToJson(yaml).dump(2) << "\n";
            } else {
              std::cerr << "# resolved configuration of " << config.source << "\n" << yaml;
            }
            return 0;
          }};
}

}  // namespace aar::sim
