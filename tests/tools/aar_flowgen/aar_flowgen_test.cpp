#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/config/receiver_table_file.hpp"
#include "core/flow/receiver_table.hpp"
#include "tests/support/run_command.hpp"

namespace aar {
namespace {

const std::string kFlowgen = AAR_FLOWGEN_EXE;

/// Writes `text` to a file in the build tree and returns its path.
std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = std::string(AAR_BINARY_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

/// A tiny geometry: a 4 m spindle with its nose at x = 2 m, a small wing, a 3 x 3 x 2 grid ahead
/// of and around the nose, two airspeeds.
std::string TinyGeometry(const std::string& extra_receiver_key = "") {
  return "receiver:\n"
         "  name: tiny\n"
         "  nose_x_m: 2.0\n"
         "  axis_z_m: 0.0\n" +
         extra_receiver_key +
         "  fuselage_m: [[0, 0], [1, 0.3], [3, 0.3], [4, 0]]\n"
         "  lifting_surfaces:\n"
         "    - {name: wing, span_m: 3, area_m2: 2, root_quarter_chord_x_m: -0.5, z_m: 0,\n"
         "       quarter_chord_sweep_deg: 0, half_chord_sweep_deg: 0, zero_lift_alpha_deg: 0,\n"
         "       horseshoes: 4}\n"
         "table:\n"
         "  box_min_m: [2.5, -1, -1]\n"
         "  spacing_m: [1, 1, 2]\n"
         "  points: [3, 3, 2]\n"
         "  airspeeds_mps: [100, 120]\n"
         "  alphas_deg: [2]\n"
         "  betas_deg: [0]\n"
         "  altitude_m: 0\n"
         "  segments: 16\n";
}

/// Expects exit code 2, nothing on stdout and one line on stderr naming every fragment.
void ExpectBadInput(const test::CommandResult& r, const std::vector<std::string>& fragments) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
  for (const auto& f : fragments) EXPECT_NE(r.err.find(f), std::string::npos) << f << ": " << r.err;
}

TEST(AarFlowgen, BuildsATableThatTheLoaderAccepts) {
  const std::string geometry = WriteTemp("flowgen_tiny.yaml", TinyGeometry());
  const std::string table = std::string(AAR_BINARY_DIR) + "/flowgen_tiny_table.txt";
  const auto r = test::RunCommand(kFlowgen + " --geometry " + geometry + " --out " + table);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("case 2/2"), std::string::npos) << r.err;  // progress on stderr
  const ReceiverFlowTable t = LoadReceiverFlowTable(table);
  EXPECT_EQ(t.data().points, (std::array<int, 3>{3, 3, 2}));
  EXPECT_EQ(t.data().airspeeds.size(), 2u);
  // the node 0.5 m ahead of the nose on the axis... lies between z nodes -1 and 1: its
  // increment opposes the free stream (points forward)
  EXPECT_GT(t.Increment_R(Vec3(2.5, 0.0, 0.0), 110.0, 0.0349, 0.0).x(), 0.0);
  std::ifstream in(table);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "aar_flow_table 1");
}

TEST(AarFlowgen, MissingGeometryFileExitsTwo) {
  ExpectBadInput(test::RunCommand(kFlowgen + " --geometry /nonexistent/g.yaml --out /tmp/x.txt"),
                 {"aar_flowgen:", "/nonexistent/g.yaml: cannot open geometry file"});
}

TEST(AarFlowgen, AFolderAsGeometryFileExitsTwo) {
  const std::string dir = std::string(AAR_BINARY_DIR);
  ExpectBadInput(test::RunCommand(kFlowgen + " --geometry " + dir + " --out /tmp/aar_no.txt"),
                 {"aar_flowgen:", dir + ": not a regular file"});
}

TEST(AarFlowgen, UnknownKeyExitsTwo) {
  const std::string geometry = WriteTemp("flowgen_unknown.yaml", TinyGeometry("  wingspan_m: 3\n"));
  ExpectBadInput(test::RunCommand(kFlowgen + " --geometry " + geometry + " --out /tmp/x.txt"),
                 {"flowgen_unknown.yaml: receiver.wingspan_m: unknown key"});
}

TEST(AarFlowgen, OpenBodyExitsTwo) {
  std::string text = TinyGeometry();
  text.replace(text.find("[4, 0]]"), 7, "[4, 0.1]]");
  const std::string geometry = WriteTemp("flowgen_open.yaml", text);
  ExpectBadInput(test::RunCommand(kFlowgen + " --geometry " + geometry + " --out /tmp/x.txt"),
                 {"flowgen_open.yaml: fuselage[3]: the body must be closed"});
}

TEST(AarFlowgen, UnwritableOutputExitsTwo) {
  const std::string geometry = WriteTemp("flowgen_tiny2.yaml", TinyGeometry());
  ExpectBadInput(
      test::RunCommand(kFlowgen + " --geometry " + geometry + " --out /nonexistent/t.txt"),
      {"/nonexistent/t.txt: cannot write the table"});
}

TEST(AarFlowgen, MissingOptionExitsTwo) {
  const auto r = test::RunCommand(kFlowgen + " --geometry x.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace aar
