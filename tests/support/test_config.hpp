#pragma once
/// \file
/// The configuration the tests build on: tests/data/test_config.yaml, a fixture frozen from the
/// shipped C-130/Gripen configuration, so that tuning config/c130_gripen.yaml does not move the
/// tests' baselines. Tests of the shipped file itself use ShippedConfigPath(). Not real-time safe.

#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/config/model_params.hpp"
#include "core/sim/scenario.hpp"

namespace aar::test {

/// Path of the test fixture configuration.
inline std::string TestConfigPath() {
  return std::string(AAR_SOURCE_DIR) + "/tests/data/test_config.yaml";
}

/// Path of the shipped default configuration.
inline std::string ShippedConfigPath() {
  return std::string(AAR_SOURCE_DIR) + "/config/c130_gripen.yaml";
}

/// Path of a shipped scenario, e.g. ScenarioPath("approach").
inline std::string ScenarioPath(const std::string& name) {
  return std::string(AAR_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml";
}

/// The fixture configuration with `overrides` ("dotted.key=value") applied.
inline Config TestConfig(const std::vector<std::string>& overrides = {}) {
  return LoadConfig(TestConfigPath(), overrides);
}

/// The simulator parameters of the fixture configuration with `overrides`.
inline HoseSimParams TestSimParams(const std::vector<std::string>& overrides = {}) {
  return HoseSimParamsFromConfig(TestConfig(overrides));
}

}  // namespace aar::test
