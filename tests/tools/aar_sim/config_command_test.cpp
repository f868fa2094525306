#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/run_command.hpp"
#include "tests/support/test_config.hpp"

namespace aar {
namespace {

const std::string kSim = AAR_SIM_EXE;
const std::string kDefault = test::TestConfigPath();

/// Writes `text` to a temporary file and returns its path.
std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = std::string(AAR_BINARY_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

/// Expects exit code 2 and exactly one line on stderr naming every fragment.
void ExpectBadInput(const test::CommandResult& r, const std::vector<std::string>& fragments) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
  for (const auto& f : fragments) EXPECT_NE(r.err.find(f), std::string::npos) << r.err;
}

TEST(AarSimConfig, PrintsTheResolvedDefaultAsJson) {
  const auto r = test::RunCommand(kSim + " config --config " + kDefault + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["hose"]["length_m"], 30.0);
  EXPECT_EQ(j["drogue"]["drag_coefficient"], 0.556);
  EXPECT_EQ(j["hose"]["root_condition"], "pinned");
  EXPECT_EQ(j["tanker"]["propellers"].size(), 4u);
}

TEST(AarSimConfig, PrintsYamlToStderrWithoutJson) {
  const auto r = test::RunCommand(kSim + " config --config " + kDefault);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("length_m: 30"), std::string::npos) << r.err;
}

TEST(AarSimConfig, SetOverridesAKey) {
  const auto r =
      test::RunCommand(kSim + " config --config " + kDefault + " --set hose.length_m=22.5 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["hose"]["length_m"], 22.5);
}

TEST(AarSimConfig, RejectsMalformedConfigsWithOneLine) {
  const struct {
    const char* name;
    const char* text;
    std::vector<std::string> fragments;
  } cases[] = {
      {"bad_syntax.yaml", "hose: [1, 2\n", {"bad_syntax.yaml", "YAML syntax error"}},
      {"unknown_key.yaml", "hose:\n  colour_m: 1\n", {"unknown_key.yaml:2", "hose.colour_m"}},
      {"wrong_type.yaml", "hose: {length_m: thirty}\n", {"hose.length_m", "expected a number"}},
      {"negative.yaml", "hose: {length_m: -30}\n", {"hose.length_m = -30 m"}},
      {"nan.yaml", "hose: {length_m: .nan}\n", {"hose.length_m", "must be finite"}},
      {"diameters.yaml", "hose: {inner_diameter_m: 0.08}\n", {"hose.inner_diameter_m = 0.08 m"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = WriteTemp(c.name, c.text);
    ExpectBadInput(test::RunCommand(kSim + " config --config " + path), c.fragments);
  }
}

TEST(AarSimCli, UnknownSubcommandExitsTwo) {
  ExpectBadInput(test::RunCommand(kSim + " fly --config " + kDefault), {"aar_sim"});
}

TEST(AarSimCli, MissingConfigFileExitsTwo) {
  ExpectBadInput(test::RunCommand(kSim + " config --config /nonexistent.yaml"),
                 {"/nonexistent.yaml", "cannot open"});
}

TEST(AarSimCli, MissingRequiredOptionExitsTwo) {
  ExpectBadInput(test::RunCommand(kSim + " config"), {"--config"});
}

TEST(AarSimCli, BadSetExitsTwo) {
  ExpectBadInput(test::RunCommand(kSim + " config --config " + kDefault + " --set nonsense"),
                 {"--set nonsense", "expected dotted.key=value"});
}

TEST(AarSimCli, HelpListsTheSubcommandsAndExitsZero) {
  const auto r = test::RunCommand(kSim + " --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("config"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace aar
