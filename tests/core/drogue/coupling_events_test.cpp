#include "core/drogue/coupling_events.hpp"

#include <gtest/gtest.h>

namespace aar {
namespace {

TEST(CouplingEvents, BufferKeepsOrderAndCountsWhatItDrops) {
  CouplingEventBuffer buffer;
  for (int i = 0; i < kMaxFrameEvents; ++i) {
    CouplingEvent e;
    e.time_s = i;
    EXPECT_TRUE(buffer.Push(e));
  }
  EXPECT_EQ(buffer.count, kMaxFrameEvents);
  EXPECT_FALSE(buffer.Push(CouplingEvent{}));
  EXPECT_FALSE(buffer.Push(CouplingEvent{}));
  EXPECT_EQ(buffer.dropped, 2);
  for (int i = 0; i < kMaxFrameEvents; ++i) {
    EXPECT_EQ(buffer.events[static_cast<std::size_t>(i)].time_s, i);
  }
  buffer.Clear();
  EXPECT_EQ(buffer.count, 0);
  EXPECT_EQ(buffer.dropped, 0);
}

TEST(CouplingEvents, KindNamesFollowTheIdlOrder) {
  EXPECT_EQ(static_cast<int>(CouplingEventKind::kContact), 0);
  EXPECT_EQ(static_cast<int>(CouplingEventKind::kHoseWhipWarning), 4);
  EXPECT_STREQ(CouplingEventKindName(CouplingEventKind::kContact), "contact");
  EXPECT_STREQ(CouplingEventKindName(CouplingEventKind::kCapture), "capture");
  EXPECT_STREQ(CouplingEventKindName(CouplingEventKind::kDisconnect), "disconnect");
  EXPECT_STREQ(CouplingEventKindName(CouplingEventKind::kBreakaway), "breakaway");
  EXPECT_STREQ(CouplingEventKindName(CouplingEventKind::kHoseWhipWarning), "hose_whip_warning");
}

}  // namespace
}  // namespace aar
