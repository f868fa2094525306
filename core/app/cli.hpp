#pragma once
/// \file
/// What every aar program's command line shares: the --config and --set options, parsing with
/// exit code 2 on bad input, and JSON output of YAML documents. Not real-time safe.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/config/config.hpp"

namespace aar::cli {

/// The configuration options of a program or subcommand.
struct ConfigOptions {
  std::string path;               ///< --config FILE
  std::vector<std::string> sets;  ///< --set dotted.key=value, repeatable
};

/// Adds --config FILE (required) and --set KEY=VALUE (repeatable) to `app`.
void AddConfigOptions(CLI::App& app, ConfigOptions& options);

/// Loads and validates the configuration named by `options` (throws ConfigError).
Config Load(const ConfigOptions& options);

/// A CLI11 check that refuses a number that is not finite (nan, inf): CLI11's own ranges let NaN
/// through, since every comparison with it is false. Put it before a range check.
const CLI::Validator& FiniteNumber();

/// Parses argv; returns -1 when the program should go on, otherwise the exit code to return
/// (0 after --help, 2 after a bad command line, with one line on stderr).
int Parse(CLI::App& app, int argc, char** argv);

/// A YAML document as JSON: mappings, sequences, and scalars typed as bool, number or string.
nlohmann::json YamlToJson(const std::string& yaml_text);

}  // namespace aar::cli
