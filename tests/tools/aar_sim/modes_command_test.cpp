#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/run_command.hpp"
#include "tests/support/test_config.hpp"

namespace aar {
namespace {

const std::string kSim = AAR_SIM_EXE;
const std::string kDefault = test::TestConfigPath();

TEST(AarSimModes, ListsStableModesInAndOutOfPlaneAsJson) {
  const auto r = test::RunCommand(kSim + " modes --config " + kDefault + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_GE(j["modes"].size(), 10u);
  int in = 0, out = 0;
  double previous = 0.0;
  for (const auto& m : j["modes"]) {
    EXPECT_GE(m["frequency_Hz"].get<double>(), previous);  // ascending
    previous = m["frequency_Hz"].get<double>();
    EXPECT_GT(m["damping_ratio"].get<double>(), 0.0) << previous;  // every mode is damped
    (m["plane"] == "in" ? in : out)++;
  }
  EXPECT_GT(in, 0);
  EXPECT_GT(out, 0);
  // the lowest mode of a 30 m towed hose is a slow pendulum-like swing, well below 1 Hz
  EXPECT_LT(j["modes"][0]["frequency_Hz"].get<double>(), 1.0);
}

TEST(AarSimModes, WritesModeShapes) {
  const std::string path = std::string(AAR_BINARY_DIR) + "/mode_shapes.csv";
  const auto r = test::RunCommand(kSim + " modes --config " + kDefault + " --shapes " + path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto head = test::RunCommand("head -1 " + path);
  EXPECT_EQ(head.out, "mode,frequency_Hz,s_m,dx_A_m,dy_A_m,dz_A_m\n");
}

TEST(AarSimModes, BadTableNameExitsTwo) {
  const auto r = test::RunCommand(kSim + " modes --config " + kDefault +
                                  " --set hose.integrator.implicit_table=NOPE");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("not an ARKODE DIRK table"), std::string::npos) << r.err;
}

TEST(AarSimModes, ABasketWithoutARestoringMomentIsBadInput) {
  // found at validation, not as a failed computation
  const auto r = test::RunCommand(kSim + " modes --config " + kDefault +
                                  " --set drogue.moment_curve_slope_per_rad=0");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("drogue.moment_curve_slope_per_rad"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
}

}  // namespace
}  // namespace aar
