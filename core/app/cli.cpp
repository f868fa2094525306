#include "core/app/cli.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <yaml-cpp/yaml.h>

namespace aar::cli {
namespace {

nlohmann::json ToJson(const YAML::Node& n) {
  if (n.IsMap()) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& kv : n) j[kv.first.as<std::string>()] = ToJson(kv.second);
    return j;
  }
  if (n.IsSequence()) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& e : n) j.push_back(ToJson(e));
    return j;
  }
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (n.Tag() == "!") return s;  // quoted in the source: a string
    bool b = false;
    if ((s == "true" || s == "false") && YAML::convert<bool>::decode(n, b)) return b;
    long long i = 0;
    if (YAML::convert<long long>::decode(n, i) && s.find_first_of(".eE") == std::string::npos) {
      return i;
    }
    double d = 0.0;
    if (YAML::convert<double>::decode(n, d) && std::isfinite(d)) return d;
    return s;
  }
  return nullptr;
}

}  // namespace

void AddConfigOptions(CLI::App& app, ConfigOptions& options) {
  app.add_option("--config", options.path, "configuration file (YAML, see config/)")
      ->required()
      ->type_name("FILE");
  app.add_option("--set", options.sets,
                 "override a configuration key after loading, e.g. --set hose.length_m=25")
      ->type_name("KEY=VALUE")
      ->take_all()
      ->allow_extra_args(false);
}

Config Load(const ConfigOptions& options) { return LoadConfig(options.path, options.sets); }

const CLI::Validator& FiniteNumber() {
  static const CLI::Validator check(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || !std::isfinite(v)) return "value " + text + " is not finite";
        return "";
      },
      "FINITE", "FINITE");
  return check;
}

int Parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s (see --help)\n", app.get_name().c_str(), e.what());
    return 2;
  }
  return -1;
}

nlohmann::json YamlToJson(const std::string& yaml_text) { return ToJson(YAML::Load(yaml_text)); }

}  // namespace aar::cli
