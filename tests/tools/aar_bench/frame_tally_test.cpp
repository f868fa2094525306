#include "tools/aar_bench/frame_tally.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/test_files.hpp"

namespace aar::bench {
namespace {

FrameTally TallyOf(const std::vector<std::uint64_t>& frames) {
  FrameTally t;
  for (const std::uint64_t f : frames) t.Add(f);
  return t;
}

TEST(FrameTally, ACompleteStreamLosesNothing) {
  const FrameTally t = TallyOf({7, 8, 9, 10});
  EXPECT_EQ(t.received(), 4U);
  EXPECT_EQ(t.lost(), 0U);
  EXPECT_EQ(t.reordered(), 0U);
  EXPECT_EQ(t.first(), 7U);
  EXPECT_EQ(t.last(), 10U);
  EXPECT_TRUE(t.gaps().empty());
}

TEST(FrameTally, AJumpLosesTheFramesBetweenAndKeepsThemAsARange) {
  const FrameTally t = TallyOf({1, 2, 6, 7, 9});
  EXPECT_EQ(t.received(), 5U);
  EXPECT_EQ(t.lost(), 4U);  // 3, 4, 5 and 8
  ASSERT_EQ(t.gaps().size(), 2U);
  EXPECT_EQ(t.gaps()[0].first, 3U);
  EXPECT_EQ(t.gaps()[0].last, 5U);
  EXPECT_EQ(t.gaps()[1].first, 8U);
  EXPECT_EQ(t.gaps()[1].last, 8U);
}

TEST(FrameTally, AnOldOrRepeatedFrameIsReorderedAndChangesNothingElse) {
  const FrameTally t = TallyOf({1, 2, 3, 2, 3, 4});
  EXPECT_EQ(t.reordered(), 2U);
  EXPECT_EQ(t.received(), 4U);
  EXPECT_EQ(t.lost(), 0U);
  EXPECT_EQ(t.last(), 4U);
}

TEST(FrameTally, MoreGapsThanItListsAreStillCounted) {
  FrameTally t;
  const std::uint64_t runs = kMaxFrameGaps + 10;
  for (std::uint64_t k = 0; k <= runs; ++k) t.Add(2 * k + 1);  // every even frame lost
  EXPECT_EQ(t.lost(), runs);
  EXPECT_EQ(t.gaps().size(), kMaxFrameGaps);
}

TEST(CompareReaders, AFrameMissingAtBothIsTheNodesAndOneMissingAtOneIsThatReaders) {
  // this reader missed 5..7; the recorder logged 1..10 but for 6 and 9
  const std::vector<FrameGap> gaps = {{5, 7}};
  const ReaderLosses r = CompareReaders(gaps, {1, 2, 3, 4, 5, 7, 8, 10}, 1, 10);
  EXPECT_EQ(r.recorder_received, 8U);
  EXPECT_EQ(r.recorder_lost, 2U);  // 6 and 9
  EXPECT_EQ(r.lost_by_both, 1U);   // 6
}

TEST(CompareReaders, FramesOutsideTheWindowAndRepeatsInTheLogDoNotCount) {
  const ReaderLosses r = CompareReaders({}, {9, 0, 3, 3, 4, 5, 11, 12}, 3, 6);
  EXPECT_EQ(r.recorder_received, 3U);  // 3, 4, 5
  EXPECT_EQ(r.recorder_lost, 1U);      // 6
  EXPECT_EQ(r.lost_by_both, 0U);
}

TEST(CompareReaders, AnEmptyLogLosesTheWholeWindowAndEveryGapIsLostByBoth) {
  const ReaderLosses r = CompareReaders({{4, 5}}, {}, 1, 10);
  EXPECT_EQ(r.recorder_received, 0U);
  EXPECT_EQ(r.recorder_lost, 10U);
  EXPECT_EQ(r.lost_by_both, 2U);
}

TEST(CompareReaders, AnEmptyWindowComparesNothing) {
  const ReaderLosses r = CompareReaders({}, {1, 2}, 5, 4);
  EXPECT_EQ(r.recorder_received, 0U);
  EXPECT_EQ(r.recorder_lost, 0U);
  EXPECT_EQ(r.lost_by_both, 0U);
}

TEST(RecordedFrames, ReadsTheFirstColumnUnderTheHeaderAndSkipsOtherRows) {
  const std::filesystem::path dir = test::FreshFolder("frame_tally_test", "recorded_frames");
  std::ofstream(dir / "hose_state.csv") << "frame,sim_time_s\n3,0.03\n4,0.04\nx,0.05\n\n6,0.06\n";
  EXPECT_EQ(RecordedFrames(dir / "hose_state.csv"), (std::vector<std::uint64_t>{3, 4, 6}));
  EXPECT_TRUE(RecordedFrames(dir / "missing.csv").empty());
}

}  // namespace
}  // namespace aar::bench
