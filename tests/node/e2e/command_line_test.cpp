// The programs' command lines: bad input gives exit code 2 and one line; the built-in demo runs
// the approach scenario and exits 0 with a summary.

#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/node/e2e/e2e_support.hpp"
#include "tests/support/run_command.hpp"

namespace aar::test::e2e {
namespace {

constexpr int kTimeout_s = 60;  // only bounds a failing run

int Lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n' ? 1 : 0;
  return n;
}

TEST(CommandLine, AMissingConfigIsExitCodeTwoWithOneLine) {
  for (const char* exe : {AAR_NODE_EXE, AAR_PLAYER_EXE}) {
    const std::string extra = std::string(exe) == AAR_PLAYER_EXE ? " --scenario x.yaml" : "";
    const CommandResult r =
        RunCommand(std::string(exe) + " --config /nonexistent/aar.yaml" + extra, kTimeout_s);
    EXPECT_EQ(r.exit_code, 2) << exe << r.err;
    EXPECT_EQ(Lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("/nonexistent/aar.yaml"), std::string::npos) << r.err;
  }
}

TEST(CommandLine, ABadOverrideIsExitCodeTwoNamingTheKey) {
  const CommandResult r = RunCommand(
      std::string(AAR_NODE_EXE) + " --config " + DefaultConfigPath() + " --set node.rate_hz=-5",
      kTimeout_s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("node.rate_hz"), std::string::npos) << r.err;
}

TEST(CommandLine, AMissingScenarioIsExitCodeTwo) {
  const CommandResult r =
      RunCommand(std::string(AAR_PLAYER_EXE) + " --config " + DefaultConfigPath() +
                     " --scenario /nonexistent/scenario.yaml --set " + DomainSetting(47),
                 kTimeout_s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(Lines(r.err), 1) << r.err;
}

TEST(CommandLine, TheRecorderRefusesOnePointAndAnUnknownOption) {
  const std::string dir = ScratchDir("cli").string();
  CommandResult r =
      RunCommand(std::string(AAR_RECORDER_EXE) + " --out " + dir + " --points 1", kTimeout_s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  r = RunCommand(std::string(AAR_RECORDER_EXE) + " --out " + dir + " --bogus", kTimeout_s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

TEST(CommandLine, NumbersThatAreNotFiniteAreExitCodeTwo) {
  const std::string config = " --config " + DefaultConfigPath() + " --set " + DomainSetting(47);
  const std::string scenario =
      " --scenario " + std::string(AAR_SOURCE_DIR) + "/config/scenarios/straight.yaml";
  for (const std::string& command : {
           std::string(AAR_CONTROL_EXE) + config + " --hose-length nan",
           std::string(AAR_CONTROL_EXE) + config + " --hose-length inf",
           std::string(AAR_CONTROL_EXE) + config + " --reset --timeout nan",
           std::string(AAR_PLAYER_EXE) + config + scenario + " --duration nan",
           std::string(AAR_PLAYER_EXE) + config + scenario + " --start inf",
           std::string(AAR_NODE_EXE) + config + " --duration nan",
       }) {
    const CommandResult r = RunCommand(command, kTimeout_s);
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
    EXPECT_EQ(Lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("not finite"), std::string::npos) << r.err;
  }
}

TEST(CommandLine, AParameterTextTheNodeWouldRefuseIsExitCodeTwo) {
  const std::string control = std::string(AAR_CONTROL_EXE) + " --config " + DefaultConfigPath() +
                              " --set " + DomainSetting(47) + " --parameters ";
  for (const char* text :
       {"\"node={rate_hz: 10, publish_rate_hz: 10}\"", "receiver.flow_table=/dev/zero",
        "\"hose={linear_density_kg_per_m: 1}\"", "hose.normal_drag_coefficient=-1"}) {
    const CommandResult r = RunCommand(control + text, kTimeout_s);
    EXPECT_EQ(r.exit_code, 2) << text << ": " << r.err;
    EXPECT_EQ(Lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("SimControl parameters"), std::string::npos) << r.err;
  }
}

TEST(CommandLine, ABadQosProfileIsExitCodeTwoNamingTheKeyAndTheFile) {
  const auto dir = ScratchDir("qos");
  const std::string bad = (dir / "bad.xml").string();
  std::ofstream(bad) << "<dds><profiles><participant profile_name=\"x\">\n";
  const CommandResult r =
      RunCommand(std::string(AAR_NODE_EXE) + " --config " + DefaultConfigPath() + " --set " +
                     DomainSetting(47) + " --set node.qos_profile=" + bad + " --duration 1",
                 kTimeout_s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("node.qos_profile"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(bad), std::string::npos) << r.err;
}

TEST(CommandLine, ADemoScenarioMayNotSetTheNodesOwnSettings) {
  const auto dir = ScratchDir("demo_node_keys");
  const std::string scenario = (dir / "s.yaml").string();
  std::ofstream(scenario) << "duration_s: 1.0\nconfig_overrides:\n  - node.domain_id=0\n"
                             "tanker:\n  start_position_m: [0.0, 0.0, -3048.0]\n"
                             "  true_airspeed_mps: 110.0\n  alpha_deg: 3.0\n"
                             "  segments:\n    - {kind: straight, duration_s: 1.0}\n";
  const CommandResult r =
      RunCommand(std::string(AAR_NODE_EXE) + " --config " + DefaultConfigPath() + " --set " +
                     DomainSetting(47) + " --demo --scenario " + scenario + " --duration 1",
                 kTimeout_s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("may not set node.*"), std::string::npos) << r.err;
}

TEST(CommandLine, TheDemoRunsTheApproachAndEndsWithASummary) {
  const CommandResult r =
      RunCommand(std::string(AAR_NODE_EXE) + " --config " + ShippedConfigPath() +
                     " --demo --duration 3 --set " + DomainSetting(48),
                 kTimeout_s);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("demo played"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("HoseState written"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("basket trail"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace aar::test::e2e
