#include "core/config/trajectory_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/common/errors.hpp"
#include "core/common/units.hpp"
#include "tests/support/test_files.hpp"

namespace aar {
namespace {

/// A fresh folder under the build tree for one test's files.
std::filesystem::path Folder(const std::string& name) {
  return test::FreshFolder("trajectory_file_test", name);
}

/// Rows of straight and level flight north at 100 m/s, 3000 m up, at 10 Hz from t = `t0`.
std::string Straight(int rows, double t0 = 0.0) {
  std::ostringstream out;
  for (int i = 0; i < rows; ++i) {
    const double t = t0 + 0.1 * i;
    out << t << "," << 100.0 * (t - t0) << ",0,-3000,0,2.5,0\n";
  }
  return out.str();
}

/// The header line and `body`.
std::string Csv(const std::string& body) { return std::string(kTrajectoryHeader) + "\n" + body; }

/// The InputError message of parsing `text` as "t.csv", checking it is one line.
std::string ParseError(const std::string& text) {
  return test::OneLineError<InputError>([&] { (void)ParseTrajectory(text, "t.csv"); },
                                        ":\n" + text);
}

/// A row after two of straight flight (file line 4) and the message its rejection must give.
struct BadRow {
  const char* row;
  const char* message;
};

/// Expects each row of `cases` to be rejected with exactly its message.
void ExpectRowsRejected(std::initializer_list<BadRow> cases) {
  for (const BadRow& c : cases) {
    EXPECT_EQ(ParseError(Csv(Straight(2) + c.row + "\n")), c.message) << c.row;
  }
}

TEST(TrajectoryFile, ReadsRowsShiftedToStartAtZeroWithCommentsAndBlanks) {
  const TankerTrajectory tr =
      ParseTrajectory("# recorded by a host\n\n" + Csv(Straight(5, 12.5)) + "\r\n", "t.csv");
  ASSERT_EQ(tr.time_s.size(), 5u);
  EXPECT_EQ(tr.time_s.front(), 0.0);
  EXPECT_NEAR(tr.span_s(), 0.4, 1e-12);
  EXPECT_EQ(tr.value[2][kTrajectoryDown], -3000.0);
  EXPECT_NEAR(tr.value[2][kTrajectoryPitch], 2.5 * kDegToRad, 1e-15);
  EXPECT_EQ(tr.second.size(), 5u);
  EXPECT_EQ(tr.source, "t.csv");
  // as a spreadsheet saves it: a UTF-8 byte-order mark first
  EXPECT_EQ(ParseTrajectory("\xEF\xBB\xBF" + Csv(Straight(4)), "t.csv").time_s.size(), 4u);
}

TEST(TrajectoryFile, UnwrapsTheYawAcross180Degrees) {
  // flying south with the heading through 180 deg, written in (-180, 180]: the table's yaw
  // goes on smoothly
  const std::string body =
      "0,0,0,-3000,0,0,178\n0.1,-10,0,-3000,0,0,179.5\n0.2,-20,0,-3000,0,0,-179\n"
      "0.3,-30,0,-3000,0,0,-177.5\n";
  const TankerTrajectory tr = ParseTrajectory(Csv(body), "t.csv");
  EXPECT_NEAR(tr.value[2][kTrajectoryYaw], 181.0 * kDegToRad, 1e-12);
  EXPECT_NEAR(tr.value[3][kTrajectoryYaw], 182.5 * kDegToRad, 1e-12);
}

TEST(TrajectoryFile, RowsWrittenAreReadBack) {
  std::ostringstream out;
  WriteTrajectoryHeader(out);
  const Quat q(Eigen::AngleAxisd(2.0, Vec3::UnitZ()) * Eigen::AngleAxisd(0.1, Vec3::UnitY()) *
               Eigen::AngleAxisd(-0.3, Vec3::UnitX()));
  // flown along the yaw of 2 rad at 120 m/s (the attitude follows the path)
  auto north = [](int i) { return 120.0 * std::cos(2.0) * 0.02 * i + 0.125; };
  for (int i = 0; i < 4; ++i) {
    WriteTrajectoryRow(out, 0.02 * i, Vec3(north(i), 120.0 * std::sin(2.0) * 0.02 * i, -2500.0), q);
  }
  const TankerTrajectory tr = ParseTrajectory(out.str(), "t.csv");
  ASSERT_EQ(tr.time_s.size(), 4u);
  // %.17g round-trips a double; the angles pass deg <-> rad once each way (~1 ulp)
  EXPECT_EQ(tr.value[3][kTrajectoryNorth], north(3));
  EXPECT_NEAR(tr.value[3][kTrajectoryRoll], -0.3, 1e-15);
  EXPECT_NEAR(tr.value[3][kTrajectoryPitch], 0.1, 1e-15);
  EXPECT_NEAR(tr.value[3][kTrajectoryYaw], 2.0, 1e-15);
}

TEST(TrajectoryFile, RejectsAWrongOrMissingHeader) {
  EXPECT_EQ(
      ParseError("time_s,north_m,east_m,down_m,roll_deg,pitch_deg,heading_deg\n" + Straight(4)),
      "t.csv:1: header: column 7 is 'heading_deg', expected 'yaw_deg' (the header is "
      "time_s,north_m,east_m,down_m,roll_deg,pitch_deg,yaw_deg)");
  EXPECT_EQ(ParseError("time_s,north_m,east_m,down_m,roll_deg,pitch_deg\n"),
            "t.csv:1: header: column 7 is '', expected 'yaw_deg' (the header is "
            "time_s,north_m,east_m,down_m,roll_deg,pitch_deg,yaw_deg)");
  EXPECT_NE(ParseError(std::string(kTrajectoryHeader) + ",v_north_mps\n" + Straight(4))
                .find("t.csv:1: header: column 8 'v_north_mps': expected exactly the columns"),
            std::string::npos);
  EXPECT_EQ(ParseError("# only a comment\n"),
            "t.csv:2: header: missing: expected "
            "time_s,north_m,east_m,down_m,roll_deg,pitch_deg,yaw_deg");
  // numbers where the header should be
  EXPECT_NE(ParseError(Straight(4)).find("t.csv:1: header: column 1 is '0'"), std::string::npos);
}

TEST(TrajectoryFile, RejectsARowWithTooFewOrTooManyValues) {
  EXPECT_EQ(ParseError(Csv(Straight(2) + "0.2,20,0,-3000,0\n")),
            "t.csv:4: pitch_deg: expected 7 values "
            "(time_s,north_m,east_m,down_m,roll_deg,pitch_deg,yaw_deg), got 5");
  EXPECT_EQ(ParseError(Csv(Straight(2) + "0.2,20,0,-3000,0,2.5,0,1\n")),
            "t.csv:4: row: expected 7 values "
            "(time_s,north_m,east_m,down_m,roll_deg,pitch_deg,yaw_deg), got 8");
}

TEST(TrajectoryFile, RejectsAValueThatIsNotAFiniteNumber) {
  ExpectRowsRejected({{"0.2,20,x,-3000,0,2.5,0", "t.csv:4: east_m: 'x' is not a number"},
                      {"0.2,20,,-3000,0,2.5,0", "t.csv:4: east_m: '' is not a number"},
                      {"0.2,20,0,-3000,nan,2.5,0", "t.csv:4: roll_deg: non-finite value 'nan'"},
                      {"0.2,20,0,-3000,0,2.5,-inf", "t.csv:4: yaw_deg: non-finite value '-inf'"},
                      {"1e999,20,0,-3000,0,2.5,0", "t.csv:4: time_s: non-finite value '1e999'"}});
}

TEST(TrajectoryFile, RejectsTimesThatDoNotIncrease) {
  EXPECT_EQ(ParseError(Csv(Straight(3) + "0.2,30,0,-3000,0,2.5,0\n")),
            "t.csv:5: time_s: 0.2 s: must be > the previous row's 0.2 s (times strictly "
            "increasing)");
  EXPECT_NE(ParseError(Csv(Straight(3) + "0.1,30,0,-3000,0,2.5,0\n")).find("t.csv:5: time_s"),
            std::string::npos);
}

TEST(TrajectoryFile, RejectsTooFewRows) {
  EXPECT_EQ(ParseError(Csv(Straight(3))),
            "t.csv:5: time_s: 3 rows: a trajectory needs at least 4 (the cubic spline's "
            "not-a-knot ends)");
}

TEST(TrajectoryFile, RejectsValuesOutOfRange) {
  ExpectRowsRejected(
      {{"0.2,20,0,-20001,0,2.5,0", "t.csv:4: down_m: -20001 m: must be in [-20000, 500] m"},
       {"0.2,20,0,-3000,0,61,0", "t.csv:4: pitch_deg: 61 deg: must be in [-60, 60] deg"},
       {"0.2,20,2e6,-3000,0,2.5,0", "t.csv:4: east_m: 2000000 m: must be in [-1000000, 1000000] m"},
       {"0.2,20,0,-3000,181,2.5,0", "t.csv:4: roll_deg: 181 deg: must be in [-180, 180] deg"},
       {"0.2,20,0,-3000,0,2.5,361", "t.csv:4: yaw_deg: 361 deg: must be in [-360, 360] deg"}});
}

TEST(TrajectoryFile, RejectsAPathOutsideTheFlightEnvelope) {
  // 10 m/s: below the 20 m/s least airspeed (in still air the speed is the airspeed)
  std::string slow;
  for (int i = 0; i < 5; ++i)
    slow += std::to_string(0.1 * i) + "," + std::to_string(i) + ",0,-3000,0,2,0\n";
  EXPECT_EQ(ParseError(Csv(slow)),
            "t.csv:2: north_m,east_m,down_m: the path's speed here is 10 m/s: must be in [20, "
            "340] m/s (the airspeed, in still air)");
  // one row 0.5 m off a straight line at 10 Hz: the spline bends by ~6 x 0.5 / 0.1^2 = 300 m/s^2
  // over it, a load factor far above 2.5
  EXPECT_NE(ParseError(Csv("0,0,0,-3000,0,2,0\n0.1,10,0,-3000,0,2,0\n0.2,20,0,-2999.5,0,2,0\n"
                           "0.3,30,0,-3000,0,2,0\n0.4,40,0,-3000,0,2,0\n0.5,50,0,-3000,0,2,0\n"))
                .find("north_m,east_m,down_m: the path's acceleration here"),
            std::string::npos);
}

TEST(TrajectoryFile, RejectsAnAttitudeThatDoesNotFollowThePath) {
  // level flight north at 100 m/s: pitch 25 deg is 25 deg of angle of attack, yaw 40 deg is
  // -40 deg of sideslip (still air), both beyond the node's limits
  std::string pitched, yawed, rolling;
  for (int i = 0; i < 5; ++i) {
    const std::string t = std::to_string(0.1 * i) + "," + std::to_string(10 * i) + ",0,-3000,";
    pitched += t + "0,25,0\n";
    yawed += t + "0,2,40\n";
    rolling += t + std::to_string(40 * i) + ",2,0\n";  // 400 deg/s = 7 rad/s
  }
  EXPECT_EQ(ParseError(Csv(pitched)),
            "t.csv:2: roll_deg,pitch_deg,yaw_deg: the velocity's angle of attack here is 25 deg: "
            "must be in [-10, 20] deg (still air)");
  EXPECT_EQ(ParseError(Csv(yawed)),
            "t.csv:2: roll_deg,pitch_deg,yaw_deg: the velocity's sideslip here is -40 deg: must "
            "be within +-30 deg (still air: the attitude must follow the path)");
  EXPECT_NE(ParseError(Csv(rolling))
                .find("t.csv:2: roll_deg,pitch_deg,yaw_deg: the attitude "
                      "turns at 6.98"),
            std::string::npos);
}

TEST(TrajectoryFile, RefusesMoreRowsThanTheLimit) {
  std::string body;
  body.reserve((kMaxTrajectoryRows + 1) * 24);
  for (std::size_t i = 0; i <= kMaxTrajectoryRows; ++i) {
    body += std::to_string(i) + ",0,0,-3000,0,2,0\n";
  }
  EXPECT_EQ(ParseError(Csv(body)),
            "t.csv:" + std::to_string(kMaxTrajectoryRows + 2) + ": time_s: more than 524288 rows");
}

TEST(TrajectoryFile, RefusesAFileLargerThanTheLimitADirectoryAndAMissingFile) {
  const std::filesystem::path dir = Folder("limits");
  const std::filesystem::path big = dir / "big.csv";
  std::ofstream(big) << Csv(Straight(4));
  std::filesystem::resize_file(big, kMaxTrajectoryFileBytes + 1);  // sparse: nothing written
  auto message = [](const std::filesystem::path& p) -> std::string {
    try {
      (void)LoadTrajectory(p.string());
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(message(big), big.string() +
                              ": trajectory file of 67108865 bytes exceeds the limit "
                              "of 64 MiB");
  EXPECT_NE(message(dir).find("not a regular file but a directory"), std::string::npos);
  EXPECT_NE(message(dir / "none.csv").find("cannot open trajectory file"), std::string::npos);
  const std::filesystem::path good = dir / "good.csv";
  std::ofstream(good) << Csv(Straight(4));
  EXPECT_EQ(LoadTrajectory(good.string()).time_s.size(), 4u);
}

}  // namespace
}  // namespace aar
