#include "core/config/receiver_table_file.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/errors.hpp"
#include "core/common/units.hpp"
#include "core/config/config.hpp"
#include "tests/support/flow_table_data.hpp"
#include "tests/support/test_config.hpp"

namespace aar {
namespace {

using test::kExactTolerance;
using test::LinearField;
using test::MakeData;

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
  const Config c = LoadConfig(test::ShippedConfigPath());
  ASSERT_FALSE(c.receiver.flow_table.empty());
  const ReceiverFlowTable t = LoadReceiverFlowTable(c.receiver.flow_table);
  // the probe tip lies in the box, so the bow wave reaches the basket at contact
  const Vec3 probe(c.receiver.probe_tip_m[0], c.receiver.probe_tip_m[1], c.receiver.probe_tip_m[2]);
  EXPECT_TRUE(t.Contains(probe));
}

}  // namespace
}  // namespace aar
