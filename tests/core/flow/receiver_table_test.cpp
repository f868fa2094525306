#include "core/flow/receiver_table.hpp"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/app/program.hpp"
#include "core/common/units.hpp"
#include "core/config/config.hpp"
#include "tests/support/alloc_counter.hpp"

namespace aar {
namespace {

/// Interpolation of a field linear in each variable is exact up to round-off: the 64 weights sum
/// to one and each product costs a few ulps; values are O(100): 64 terms x 4 eps x 100.
constexpr double kExactTolerance = 64 * 4 * 2.3e-16 * 100.0;
/// Step used to probe continuity across a cell face [m]; the field changes by at most
/// |grad| h = 10 m/s/m x 1e-9 m across it.
constexpr double kFaceStep = 1e-9;
/// Continuity bound: the largest gradient of the random table (|u| <= 10 over 1 m) times the
/// step, times 3 components, plus round-off.
constexpr double kContinuityTolerance = 3 * 20.0 * kFaceStep + kExactTolerance;

/// A field linear in each variable separately (multilinear terms included), in R [m/s].
Vec3 LinearField(const Vec3& p, double v, double a, double b) {
  return {1.0 + 2.0 * p.x() - 0.5 * p.y() + 0.25 * p.z() + 0.1 * v + 3.0 * a + 0.3 * p.x() * v,
          -1.0 + 0.7 * p.y() + 5.0 * b - 0.2 * p.x() * p.y() * p.z(),
          0.5 * p.z() - 0.02 * v + 4.0 * a * b + 0.1 * p.x() * a};
}

/// A table over box [-1, 3] x [-2, 2] x [0, 1.5] sampling `field` at 3 x 2 x 2 conditions.
template <class F>
ReceiverFlowTableData MakeData(F field) {
  ReceiverFlowTableData d;
  d.box_min_R = Vec3(-1.0, -2.0, 0.0);
  d.spacing_R = Vec3(1.0, 2.0, 0.5);
  d.points = {5, 3, 4};
  d.airspeeds = {80.0, 110.0, 140.0};
  d.alphas = {0.0, 8.0 * kDegToRad};
  d.betas = {-4.0 * kDegToRad, 4.0 * kDegToRad};
  for (double v : d.airspeeds)
    for (double a : d.alphas)
      for (double b : d.betas)
        for (int k = 0; k < d.points[2]; ++k)
          for (int j = 0; j < d.points[1]; ++j)
            for (int i = 0; i < d.points[0]; ++i) {
              const Vec3 p =
                  d.box_min_R + Vec3(i * d.spacing_R.x(), j * d.spacing_R.y(), k * d.spacing_R.z());
              d.increments_R.push_back(field(p, v, a, b));
            }
  return d;
}

TEST(ReceiverFlowTable, InterpolationIsExactOnAMultilinearField) {
  const ReceiverFlowTable table(MakeData(LinearField), "linear");
  double worst = 0.0;
  for (int n = 0; n < 500; ++n) {
    // a deterministic scatter of points and conditions inside the ranges
    const double s = 0.618033988749895 * n;
    const Vec3 p(-1.0 + 4.0 * (s - std::floor(s)), -2.0 + 4.0 * std::fmod(0.7548776662 * n, 1.0),
                 1.5 * std::fmod(0.5698402910 * n, 1.0));
    const double v = 80.0 + 60.0 * std::fmod(0.3 * n + 0.1, 1.0);
    const double a = 8.0 * kDegToRad * std::fmod(0.37 * n, 1.0);
    const double b = (-4.0 + 8.0 * std::fmod(0.41 * n, 1.0)) * kDegToRad;
    worst = std::max(worst, (table.Increment_R(p, v, a, b) - LinearField(p, v, a, b)).norm());
  }
  EXPECT_LT(worst, kExactTolerance);
}

TEST(ReceiverFlowTable, IsContinuousAcrossCellFaces) {
  // a rough field: independent values at every node
  std::uint32_t seed = 7;  // linear congruential generator, unsigned wrap-around
  auto rough = [&](const Vec3&, double, double, double) {
    seed = (seed * 1103515245u + 12345u) & 0x7fffffffu;
    return Vec3(std::fmod(seed * 1e-3, 10.0), std::fmod(seed * 7e-4, 10.0) - 5.0,
                std::fmod(seed * 3e-4, 10.0));
  };
  const ReceiverFlowTable table(MakeData(rough), "rough");
  // interior faces x = 0, 1, 2; y = 0; z = 0.5, 1 and condition faces V = 110
  double worst = 0.0;
  for (double face : {0.0, 1.0, 2.0}) {
    const Vec3 p(face, 0.3, 0.7);
    worst = std::max(worst, (table.Increment_R(p + Vec3(kFaceStep, 0, 0), 100, 0.05, 0.01) -
                             table.Increment_R(p - Vec3(kFaceStep, 0, 0), 100, 0.05, 0.01))
                                .norm());
  }
  for (double face : {0.5, 1.0}) {
    const Vec3 p(0.4, 0.3, face);
    worst = std::max(worst, (table.Increment_R(p + Vec3(0, 0, kFaceStep), 100, 0.05, 0.01) -
                             table.Increment_R(p - Vec3(0, 0, kFaceStep), 100, 0.05, 0.01))
                                .norm());
  }
  const Vec3 p(0.4, 0.0, 0.7);
  worst = std::max(worst, (table.Increment_R(p + Vec3(0, kFaceStep, 0), 100, 0.05, 0.01) -
                           table.Increment_R(p - Vec3(0, kFaceStep, 0), 100, 0.05, 0.01))
                              .norm());
  worst = std::max(worst, (table.Increment_R(p, 110.0 + kFaceStep, 0.05, 0.01) -
                           table.Increment_R(p, 110.0 - kFaceStep, 0.05, 0.01))
                              .norm());
  EXPECT_LT(worst, kContinuityTolerance);
}

TEST(ReceiverFlowTable, IsZeroOutsideTheBoxAndAtNodesEqualsTheData) {
  const ReceiverFlowTable table(MakeData(LinearField), "linear");
  for (const Vec3& p : {Vec3(-1.001, 0, 0.5), Vec3(3.001, 0, 0.5), Vec3(0, -2.001, 0.5),
                        Vec3(0, 2.001, 0.5), Vec3(0, 0, -0.001), Vec3(0, 0, 1.501)}) {
    EXPECT_EQ(table.Increment_R(p, 110.0, 0.0, 0.0), Vec3::Zero()) << p.transpose();
  }
  // the far corner belongs to the box
  const Vec3 corner(3.0, 2.0, 1.5);
  EXPECT_LT(
      (table.Increment_R(corner, 140.0, 0.0, 0.0) - LinearField(corner, 140.0, 0.0, 0.0)).norm(),
      kExactTolerance);
}

TEST(ReceiverFlowTable, ClampsTheFlightConditionOutsideItsRange) {
  const ReceiverFlowTable table(MakeData(LinearField), "linear");
  const Vec3 p(0.5, 0.5, 0.5);
  const double a_max = 8.0 * kDegToRad;
  const double b_min = -4.0 * kDegToRad;
  EXPECT_LT((table.Increment_R(p, 200.0, 1.0, -1.0) - LinearField(p, 140.0, a_max, b_min)).norm(),
            kExactTolerance);
  EXPECT_LT(
      (table.Increment_R(p, 10.0, -1.0, 1.0) - LinearField(p, 80.0, 0.0, 4.0 * kDegToRad)).norm(),
      kExactTolerance);
}

TEST(ReceiverFlowTable, LookupAllocatesNothing) {
  const ReceiverFlowTable table(MakeData(LinearField), "linear");
  Vec3 sum = Vec3::Zero();
  const test::AllocationCounter counter;
  for (int n = 0; n < 1000; ++n) {
    sum += table.Increment_R(Vec3(-1.5 + 0.005 * n, 0.3, 0.7), 70.0 + 0.1 * n, 0.01, 0.0);
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(sum.allFinite());
}

TEST(ReceiverFlowTable, BatchLookupIsBitIdenticalToThePointLookup) {
  // a field that is not multilinear, so that every corner's weight matters
  const ReceiverFlowTable table(MakeData([](const Vec3& p, double v, double a, double b) {
                                  return Vec3(std::sin(p.x() * v * 0.01), std::cos(p.y() + a),
                                              p.z() * p.z() + b * v);
                                }),
                                "smooth");
  std::vector<Vec3> points;
  for (int n = 0; n < 200; ++n) {
    // through the box and out of it, on nodes and faces as well as inside cells
    points.emplace_back(-1.5 + 0.025 * n, -2.5 + 0.0251 * n, -0.2 + 0.01 * n);
  }
  points.emplace_back(1.0, 0.0, 0.5);  // a node
  points.emplace_back(3.0, 2.0, 1.5);  // the far corner
  std::vector<Vec3> batch(points.size());
  // inside the flight-condition range, on its nodes, and clamped outside it
  for (const Vec3& condition : {Vec3(95.0, 0.03, 0.01), Vec3(110.0, 0.0, -4.0 * kDegToRad),
                                Vec3(200.0, 1.0, -1.0), Vec3(10.0, -1.0, 1.0)}) {
    table.Increments_R(points, condition.x(), condition.y(), condition.z(), batch);
    for (std::size_t i = 0; i < points.size(); ++i) {
      EXPECT_EQ(batch[i], table.Increment_R(points[i], condition.x(), condition.y(), condition.z()))
          << "point " << i << " condition " << condition.transpose();
    }
  }
  const test::AllocationCounter counter;
  table.Increments_R(points, 100.0, 0.02, 0.0, batch);
  EXPECT_EQ(counter.count(), 0u);
}

TEST(ReceiverFlowTable, WriteThenParseRoundTrips) {
  const ReceiverFlowTableData data = MakeData(LinearField);
  std::ostringstream text;
  WriteReceiverFlowTable(data, text, 6);
  const ReceiverFlowTable table = ParseReceiverFlowTable(text.str(), "round.txt");
  // written with 6 decimals: rounding error at most 0.5e-6 per component
  constexpr double kPrintTolerance = 1.7320508075688772 * 0.5e-6 + kExactTolerance;
  const Vec3 p(0.3, -1.1, 1.2);
  EXPECT_LT((table.Increment_R(p, 95.0, 0.05, 0.02) - LinearField(p, 95.0, 0.05, 0.02)).norm(),
            kPrintTolerance);
  EXPECT_EQ(table.data().points, data.points);
}

// ---- loader rejections: one test per rule, each matching its message --------------------------

/// A small valid table (2 x 2 x 2 nodes, V in {100, 120}, one alpha, one beta) as text.
std::string ValidText() {
  std::string s =
      "aar_flow_table 1\n"
      "# test table\n"
      "frame R\n"
      "box_min_m 0 -1 -1\n"
      "spacing_m 2 2 2\n"
      "points 2 2 2\n"
      "airspeed_mps 2 100 120\n"
      "alpha_deg 1 0\n"
      "beta_deg 1 0\n";
  for (const char* v : {"100", "120"}) {
    s += std::string("case ") + v + " 0 0\n";
    for (int n = 0; n < 8; ++n) s += "1 0 0\n";
  }
  return s + "end\n";
}

/// Replaces the first occurrence of `from` in the valid text by `to`.
std::string Edit(const std::string& from, const std::string& to) {
  std::string s = ValidText();
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

/// Expects rejection with a one-line message containing every fragment.
void ExpectRejected(const std::string& text, const std::vector<std::string>& fragments) {
  try {
    (void)ParseReceiverFlowTable(text, "t.txt");
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_EQ(m.rfind("t.txt:", 0), 0u) << m;
    for (const auto& f : fragments) EXPECT_NE(m.find(f), std::string::npos) << f << " / " << m;
  }
}

TEST(ReceiverFlowTableLoader, AcceptsTheValidText) {
  const ReceiverFlowTable t = ParseReceiverFlowTable(ValidText(), "t.txt");
  EXPECT_EQ(t.Increment_R(Vec3(1, 0, 0), 110, 0, 0), Vec3(1, 0, 0));
}

TEST(ReceiverFlowTableLoader, RejectsAnEmptyFile) {
  ExpectRejected("# nothing\n", {"t.txt:2:", "truncated: empty file"});
}

TEST(ReceiverFlowTableLoader, RejectsAFileThatIsNotATable) {
  ExpectRejected(Edit("aar_flow_table 1", "hello world"), {"t.txt:1:", "not a flow table"});
}

TEST(ReceiverFlowTableLoader, RejectsAnUnknownVersion) {
  ExpectRejected(Edit("aar_flow_table 1", "aar_flow_table 2"),
                 {"t.txt:1:", "unsupported version '2'"});
}

TEST(ReceiverFlowTableLoader, RejectsAnotherFrame) {
  ExpectRejected(Edit("frame R", "frame T"), {"t.txt:3: frame:", "expected 'frame R'"});
}

TEST(ReceiverFlowTableLoader, RejectsAWrongKeywordOrOrder) {
  ExpectRejected(Edit("box_min_m", "box_max_m"),
                 {"t.txt:4: box_min_m:", "expected keyword 'box_min_m', got 'box_max_m'"});
}

TEST(ReceiverFlowTableLoader, RejectsAMissingField) {
  ExpectRejected(Edit("box_min_m 0 -1 -1", "box_min_m 0 -1"),
                 {"t.txt:4: box_min_m:", "expected 3 values, got 2"});
}

TEST(ReceiverFlowTableLoader, RejectsAFieldThatIsNotANumber) {
  ExpectRejected(Edit("box_min_m 0 -1 -1", "box_min_m 0 -1x -1"),
                 {"t.txt:4: box_min_m:", "'-1x' is not a number"});
}

TEST(ReceiverFlowTableLoader, RejectsANonFiniteHeaderValue) {
  ExpectRejected(Edit("box_min_m 0 -1 -1", "box_min_m 0 inf -1"),
                 {"t.txt:4: box_min_m:", "non-finite value 'inf'"});
}

TEST(ReceiverFlowTableLoader, RejectsANonFiniteIncrement) {
  ExpectRejected(Edit("case 120 0 0\n1 0 0", "case 120 0 0\n1 nan 0"),
                 {"t.txt:20: increment:", "non-finite value 'nan'"});
}

TEST(ReceiverFlowTableLoader, RejectsAnOverflowingIncrement) {
  ExpectRejected(Edit("case 120 0 0\n1 0 0", "case 120 0 0\n1 0 1e999"),
                 {"t.txt:20: increment:", "non-finite value '1e999'"});
}

TEST(ReceiverFlowTableLoader, RejectsAnIncrementBeyondTwiceTheLargestAirspeed) {
  // bound 2 x 120 m/s = 240 m/s; |(1, 0, 241)| = 241.002 m/s
  ExpectRejected(Edit("case 120 0 0\n1 0 0", "case 120 0 0\n1 0 241"),
                 {"t.txt:20: increment:", "node (0, 0, 0) at R = (0, -1, -1) m of case 2 of 2",
                  "|increment| 241 m/s exceeds 2 V_max = 240 m/s"});
  // |(1, 0, 239)| = 239.002 m/s is within it
  const ReceiverFlowTable t =
      ParseReceiverFlowTable(Edit("case 120 0 0\n1 0 0", "case 120 0 0\n1 0 239"), "t.txt");
  EXPECT_EQ(t.data().increments_R[8], Vec3(1.0, 0.0, 239.0));
}

TEST(ReceiverFlowTable, RejectsDataWithAnIncrementBeyondTheBound) {
  ReceiverFlowTableData d = MakeData(LinearField);
  EXPECT_EQ(FindUnboundedIncrement(d), "");
  EXPECT_DOUBLE_EQ(IncrementBound(d), 280.0);
  // case 4 of 12 (V 80 m/s, alpha 8 deg, beta 4 deg), node 7 = (2, 1, 0): x 1, y 0, z 0 m
  const std::size_t nodes = 5 * 3 * 4;
  d.increments_R[3 * nodes + 7] = Vec3(0.0, 2.3e21, 0.0);
  try {
    const ReceiverFlowTable t(d, "generated");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "generated: case V 80 m/s, alpha 8 deg, beta 4 deg, node (2, 1, 0) at R = (1, 0, "
                 "0) m: |increment| 2.3e+21 m/s exceeds 2 V_max = 280 m/s (a potential-flow "
                 "increment is bounded by the free stream)");
  }
}

TEST(ReceiverFlowTableLoader, RejectsANonPositiveSpacing) {
  ExpectRejected(Edit("spacing_m 2 2 2", "spacing_m 2 0 2"),
                 {"t.txt:5: spacing_m:", "spacing must be positive, got 0"});
}

TEST(ReceiverFlowTableLoader, RejectsTooFewPoints) {
  ExpectRejected(Edit("points 2 2 2", "points 2 1 2"),
                 {"t.txt:6: points:", "each must be an integer >= 2, got '1'"});
}

TEST(ReceiverFlowTableLoader, RejectsACountThatDoesNotMatchTheValues) {
  ExpectRejected(Edit("airspeed_mps 2 100 120", "airspeed_mps 3 100 120"),
                 {"t.txt:7: airspeed_mps:", "count 3 does not match the 2 values listed"});
}

TEST(ReceiverFlowTableLoader, RejectsAnAxisThatIsNotIncreasing) {
  ExpectRejected(Edit("airspeed_mps 2 100 120", "airspeed_mps 2 120 100"),
                 {"t.txt:7: airspeed_mps:", "strictly increasing"});
}

TEST(ReceiverFlowTableLoader, RejectsAnAxisValueOutOfRange) {
  ExpectRejected(Edit("alpha_deg 1 0", "alpha_deg 1 95"),
                 {"t.txt:8: alpha_deg:", "value 95 outside (-90, 90)"});
}

TEST(ReceiverFlowTableLoader, RejectsACaseLineThatDoesNotMatchTheAxes) {
  ExpectRejected(Edit("case 120 0 0", "case 130 0 0"),
                 {"t.txt:19: case:", "expected 'case 120 0 0' (case 2 of 2", "got 'case 130 0 0'"});
}

TEST(ReceiverFlowTableLoader, RejectsAnIncrementLineWithTwoValues) {
  ExpectRejected(Edit("case 100 0 0\n1 0 0", "case 100 0 0\n1 0"),
                 {"t.txt:11: increment:", "expected 3 values U V W (node 1 of 8 of case 1 of 2)"});
}

TEST(ReceiverFlowTableLoader, RejectsAFileTruncatedInsideACase) {
  const std::string s = ValidText();
  const std::string cut = s.substr(0, s.find("case 120 0 0")) + "case 120 0 0\n1 0 0\n";
  ExpectRejected(
      cut, {"t.txt:21: increment:", "truncated: end of file after 1 of 8 nodes of case 2 of 2"});
}

TEST(ReceiverFlowTableLoader, RejectsAFileTruncatedBeforeACase) {
  const std::string s = ValidText();
  ExpectRejected(s.substr(0, s.find("case 120 0 0")),
                 {"t.txt:19: case:", "truncated: end of file before case 2 of 2"});
}

TEST(ReceiverFlowTableLoader, RejectsAFileTruncatedInTheHeader) {
  const std::string s = ValidText();
  ExpectRejected(s.substr(0, s.find("alpha_deg")),
                 {"t.txt:8: alpha_deg:", "truncated: end of file, expected alpha_deg"});
}

TEST(ReceiverFlowTableLoader, RejectsAMissingEnd) {
  const std::string s = ValidText();
  ExpectRejected(s.substr(0, s.find("end")), {"t.txt:28: end:", "truncated"});
}

TEST(ReceiverFlowTableLoader, RejectsMoreNodesThanDeclared) {
  ExpectRejected(Edit("end", "1 0 0\nend"),
                 {"t.txt:28: end:", "more nodes or cases than the header declares"});
}

TEST(ReceiverFlowTableLoader, RejectsContentAfterEnd) {
  ExpectRejected(ValidText() + "1 0 0\n", {"t.txt:29: end:", "unexpected content after 'end'"});
}

TEST(ReceiverFlowTableLoader, NamesAMissingFile) {
  try {
    (void)LoadReceiverFlowTable("/nonexistent/table.txt");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/table.txt: cannot open"), std::string::npos);
  }
}

TEST(ReceiverFlowTableLoader, LoadsTheTableOfTheDefaultConfiguration) {
  const Config c = LoadConfig(std::string(AAR_SOURCE_DIR) + "/config/c130_gripen.yaml");
  ASSERT_FALSE(c.receiver.flow_table.empty());
  const ReceiverFlowTable t = LoadReceiverFlowTable(c.receiver.flow_table);
  // the probe tip lies in the box, so the bow wave reaches the basket at contact
  const Vec3 probe(c.receiver.probe_tip_m[0], c.receiver.probe_tip_m[1], c.receiver.probe_tip_m[2]);
  EXPECT_TRUE(t.Contains(probe));
}

}  // namespace
}  // namespace aar
