#include <cmath>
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

TEST(AarSimResponse, PrintsBothModelsTransferFunctionsAsJson) {
  constexpr int kPoints = 5;
  const auto r = test::RunCommand(kSim + " response --config " + kDefault +
                                  " --json --to-hz 0.5 --points " + std::to_string(kPoints));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["frequencies_Hz"].size(), static_cast<std::size_t>(kPoints));
  // below the second in-plane resonance the two models agree (the linear_plant tests bound it
  // at 3 % to 1 Hz on planar hoses; here with the tanker's flow fields and the reference at its
  // configured N = 40)
  constexpr double kAgreement = 0.03;
  for (const char* input : {"heave", "sway"}) {
    for (const char* output : {"trail", "lateral", "drop", "tension"}) {
      const auto& modal = j["models"]["modal"][input][output];
      const auto& reference = j["models"]["reference"][input][output];
      ASSERT_EQ(modal["amplitude"].size(), static_cast<std::size_t>(kPoints));
      ASSERT_EQ(modal["phase_deg"].size(), static_cast<std::size_t>(kPoints));
      EXPECT_EQ(modal["unit"], std::string(output) == "tension" ? "N/m" : "m/m");
      const bool main_path = (std::string(input) == "heave") != (std::string(output) == "lateral");
      if (!main_path) continue;  // the cross paths of a nearly planar hose are small
      for (std::size_t k = 0; k < static_cast<std::size_t>(kPoints); ++k) {
        const double a = modal["amplitude"][k].get<double>();
        const double b = reference["amplitude"][k].get<double>();
        EXPECT_NEAR(a, b, kAgreement * b) << input << " to " << output << " at " << k;
      }
    }
  }
}

TEST(AarSimResponse, WritesCsvAndABodePlot) {
  const std::string dir = std::string(AAR_BINARY_DIR) + "/response_out";
  const auto r = test::RunCommand(kSim + " response --config " + kDefault + " --out " + dir +
                                  " --plot --points 11 --model modal");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream csv(dir + "/response_modal.csv");
  ASSERT_TRUE(csv.good());
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("frequency_Hz,sway_trail_m_per_m,sway_trail_phase_deg,", 0), 0u) << header;
  EXPECT_NE(header.find("heave_tension_N_per_m"), std::string::npos);
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 11);
  EXPECT_TRUE(std::ifstream(dir + "/bode.png").good());
}

TEST(AarSimResponse, BadFrequencyRangeExitsTwo) {
  const auto r = test::RunCommand(kSim + " response --config " + kDefault + " --from-hz 0");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--from-hz 0 Hz"), std::string::npos) << r.err;
}

TEST(AarSimResponse, PlotWithoutAnOutputFolderExitsTwo) {
  const auto r = test::RunCommand(kSim + " response --config " + kDefault + " --plot");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--plot"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace aar
