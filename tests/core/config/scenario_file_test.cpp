#include "core/config/scenario_file.hpp"

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/errors.hpp"
#include "core/common/units.hpp"
#include "core/config/input_file.hpp"
#include "core/sim/scenario.hpp"
#include "tests/support/test_files.hpp"

namespace aar {
namespace {

const std::string kScenarioDir = std::string(AAR_SOURCE_DIR) + "/config/scenarios";

/// A fresh folder under the build tree for one test's files.
std::filesystem::path Folder(const std::string& name) {
  return test::FreshFolder("scenario_file_test", name);
}

/// The InputError message LoadScenario gives for `path`, checking that it is one line.
std::string LoadScenarioError(const std::string& path) {
  return test::OneLineError<InputError>([&] { (void)LoadScenario(path); }, path);
}

TEST(ScenarioFile, LoadsAShippedScenario) {
  const Scenario sc = LoadScenario(kScenarioDir + "/approach.yaml");
  EXPECT_EQ(sc.source, kScenarioDir + "/approach.yaml");
  EXPECT_EQ(sc.plan.starts.size(), sc.segments.size() + 1);
}

TEST(ScenarioFile, AReceiverOfAnotherTypeFliesItsOwnProbeTipAlongThePath) {
  // the scenario's receiver (id 2) with the probe of receiver.other_types: the tip keeps the
  // path, the aircraft sits behind its own tip
  constexpr double kRoundOff = 1e-9;  // [m] on positions of O(1e3) m
  const Scenario scenario = LoadScenario(kScenarioDir + "/rim_hit.yaml");
  const std::string config_path = std::string(AAR_SOURCE_DIR) + "/config/c130_gripen.yaml";
  const Config plain = LoadConfigForScenario(config_path, scenario, {});
  const Config typed = LoadConfigForScenario(
      config_path, scenario, {"receiver.other_types=[{ids: [2], probe_tip_m: [7.2, 0.9, -1.1]}]"});
  const ScenarioGeometry g0 = ScenarioGeometryFromConfig(plain);
  const ScenarioGeometry g1 = ScenarioGeometryFromConfig(typed);
  const Vec3 tip1(7.2, 0.9, -1.1);
  EXPECT_EQ(g1.ProbeTipOf(2), tip1);
  EXPECT_EQ(g1.ProbeTipOf(5), g0.probe_tip_R);
  EXPECT_EQ(g0.ProbeTipOf(2), g0.probe_tip_R);
  for (const double t : {0.0, 1.0, 2.5}) {
    const SimInputs a = ScenarioInputsAt(scenario, g0, t);
    const SimInputs b = ScenarioInputsAt(scenario, g1, t);
    ASSERT_TRUE(a.receiver_present && b.receiver_present);
    const Vec3 tip_a = a.receiver.p_WB + a.receiver.q_WB * g0.probe_tip_R;
    const Vec3 tip_b = b.receiver.p_WB + b.receiver.q_WB * tip1;
    EXPECT_LT((tip_a - tip_b).norm(), kRoundOff) << t;
    EXPECT_LT(
        ((a.receiver.p_WB - b.receiver.p_WB) - a.receiver.q_WB * (tip1 - g0.probe_tip_R)).norm(),
        kRoundOff)
        << t;
  }
}

TEST(ScenarioFile, RefusesAnEmptyFile) {
  const std::filesystem::path file = Folder("empty") / "s.yaml";
  std::ofstream(file) << "\n";
  EXPECT_EQ(LoadScenarioError(file),
            file.string() + ":1: no keys (the file is empty or only comments)");
}

TEST(ScenarioFile, RefusesADirectoryAFifoAndADevice) {
  const std::filesystem::path dir = Folder("special");
  EXPECT_NE(LoadScenarioError(dir).find("not a regular file but a directory"), std::string::npos);
  const std::filesystem::path fifo = dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(LoadScenarioError(fifo).find("not a regular file but a FIFO"), std::string::npos);
  EXPECT_NE(LoadScenarioError("/dev/urandom").find("not a regular file but a device"),
            std::string::npos);
}

TEST(ScenarioFile, RefusesAFileOverTheLimit) {
  const std::filesystem::path file = Folder("big") / "s.yaml";
  std::ofstream(file) << "duration_s: 10\n";
  std::filesystem::resize_file(file, kMaxYamlFileBytes + 1);
  EXPECT_NE(LoadScenarioError(file).find("exceeds the limit of 1 MiB"), std::string::npos);
}

TEST(ScenarioFile, RefusesAKeyGivenTwiceAndAComplexKey) {
  const std::filesystem::path dir = Folder("keys");
  std::ofstream(dir / "twice.yaml") << "duration_s: 10\ntanker: {}\nduration_s: 20\n";
  EXPECT_EQ(LoadScenarioError(dir / "twice.yaml"),
            (dir / "twice.yaml").string() + ":3: key 'duration_s' is given twice (lines 1 and 3)");
  std::ofstream(dir / "complex.yaml") << "duration_s: 10\n? [a, b]\n: 1\n";
  EXPECT_NE(LoadScenarioError(dir / "complex.yaml").find("complex.yaml:2:"), std::string::npos);
}

TEST(ScenarioFile, TextWithoutKeysGivesTheDefaults) {
  const Scenario sc = LoadScenarioFromString("", "s.yaml");
  EXPECT_EQ(sc.duration_s, Scenario{}.duration_s);
}

/// Rows of straight and level flight east at 110 m/s, 3048 m up, at 10 Hz for `span_s` [s].
std::string StraightTable(double span_s) {
  std::string csv = "time_s,north_m,east_m,down_m,roll_deg,pitch_deg,yaw_deg\n";
  for (int i = 0; i * 0.1 <= span_s + 1e-9; ++i) {
    csv += std::to_string(0.1 * i) + ",0," + std::to_string(11.0 * i) + ",-3048,0,3,90\n";
  }
  return csv;
}

TEST(ScenarioFile, ATrajectoryFileBesideTheScenarioFliesTheTankerForItsSpan) {
  const std::filesystem::path dir = Folder("trajectory");
  std::filesystem::create_directories(dir / "tables");
  std::ofstream(dir / "tables" / "east.csv") << StraightTable(6.0);
  std::ofstream(dir / "s.yaml") << "tanker: {id: 3, trajectory_file: tables/east.csv}\n";
  const Scenario sc = LoadScenario(dir / "s.yaml");
  EXPECT_EQ(sc.trajectory.source, (dir / "tables" / "east.csv").string());
  EXPECT_NEAR(sc.duration_s, 6.0, 1e-12);  // no duration_s: the table's span
  EXPECT_EQ(sc.tanker_id, 3u);
  // the start state is the table's first row: east at 110 m/s, alpha = pitch in level flight
  constexpr double kTol = 1e-9;  // rows printed to 1e-6 s and m: 110 m/s to ~1e-5 relative
  EXPECT_NEAR(sc.tanker_start_W.z(), -3048.0, kTol);
  EXPECT_NEAR(sc.tanker_heading_rad, 0.5 * std::numbers::pi, 1e-6);
  EXPECT_NEAR(sc.tanker_airspeed_mps, 110.0, 1e-3);
  EXPECT_NEAR(sc.tanker_alpha_rad, 3.0 * kDegToRad, 1e-6);
  const SimInputs in = ScenarioInputsAt(sc, ScenarioGeometry{}, 2.05);
  EXPECT_NEAR(in.tanker.p_WB.y(), 225.5, 1e-3);
  EXPECT_NEAR(in.tanker.true_airspeed_mps, 110.0, 1e-3);
  EXPECT_NEAR(in.tanker.alpha_rad, 3.0 * kDegToRad, 1e-6);
  EXPECT_NEAR(in.tanker.beta_rad, 0.0, 1e-6);
}

TEST(ScenarioFile, RefusesATrajectoryShorterThanTheRun) {
  const std::filesystem::path dir = Folder("trajectory_short");
  std::ofstream(dir / "t.csv") << StraightTable(2.0);
  std::ofstream(dir / "s.yaml") << "duration_s: 2.5\ntanker:\n  trajectory_file: t.csv\n";
  EXPECT_EQ(LoadScenarioError(dir / "s.yaml"),
            (dir / "s.yaml").string() +
                ":1: duration_s = 2.5 s: must be <= the trajectory's span 2 s (" +
                (dir / "t.csv").string() + ", first row to last)");
}

TEST(ScenarioFile, RefusesSegmentsOrAStartStateBesideATrajectory) {
  const std::filesystem::path dir = Folder("trajectory_keys");
  std::ofstream(dir / "t.csv") << StraightTable(2.0);
  for (const char* key : {"segments: []", "start_position_m: [0, 0, -3000]", "heading_deg: 10",
                          "true_airspeed_mps: 110", "alpha_deg: 3"}) {
    std::ofstream(dir / "s.yaml") << "tanker:\n  trajectory_file: t.csv\n  " << key << "\n";
    const std::string name = std::string(key).substr(0, std::string(key).find(':'));
    EXPECT_EQ(LoadScenarioError(dir / "s.yaml"),
              (dir / "s.yaml").string() + ":3: tanker." + name +
                  ": not allowed with tanker.trajectory_file (the table gives the tanker's whole "
                  "path and attitude)");
  }
}

TEST(ScenarioFile, ATableErrorNamesTheTablesLineThenTheScenarioKey) {
  const std::filesystem::path dir = Folder("trajectory_bad");
  std::ofstream(dir / "t.csv") << StraightTable(1.0) << "0.9,0,99,-3048,0,3,90\n";
  std::ofstream(dir / "s.yaml") << "description: bad table\ntanker:\n  trajectory_file: t.csv\n";
  EXPECT_EQ(LoadScenarioError(dir / "s.yaml"),
            (dir / "t.csv").string() +
                ":13: time_s: 0.9 s: must be > the previous row's 1 s (times strictly increasing) "
                "(tanker.trajectory_file, " +
                (dir / "s.yaml").string() + ":3)");
  std::ofstream(dir / "m.yaml") << "tanker:\n  trajectory_file: missing.csv\n";
  EXPECT_NE(LoadScenarioError(dir / "m.yaml").find("missing.csv: cannot open trajectory file"),
            std::string::npos);
}

}  // namespace
}  // namespace aar
