#include "core/drogue/coupling_events.hpp"

#include <gtest/gtest.h>

namespace aar {
namespace {

TEST(CouplingEvents, BufferKeepsOrderAndCountsWhatItDrops) {
  DockingEventBuffer buffer;
  for (int i = 0; i < kMaxFrameEvents; ++i) {
    DockingEvent e;
    e.time_s = i;
    EXPECT_TRUE(buffer.Push(e));
  }
  EXPECT_EQ(buffer.count, kMaxFrameEvents);
  EXPECT_FALSE(buffer.Push(DockingEvent{}));
  EXPECT_FALSE(buffer.Push(DockingEvent{}));
  EXPECT_EQ(buffer.dropped, 2);
  for (int i = 0; i < kMaxFrameEvents; ++i) {
    EXPECT_EQ(buffer.events[static_cast<std::size_t>(i)].time_s, i);
  }
  buffer.Clear();
  EXPECT_EQ(buffer.count, 0);
  EXPECT_EQ(buffer.dropped, 0);
}

TEST(CouplingEvents, KindNamesFollowTheIdlOrder) {
  EXPECT_EQ(static_cast<int>(DockingEventKind::kContact), 0);
  EXPECT_EQ(static_cast<int>(DockingEventKind::kHoseWhipWarning), 4);
  EXPECT_STREQ(DockingEventKindName(DockingEventKind::kContact), "contact");
  EXPECT_STREQ(DockingEventKindName(DockingEventKind::kCapture), "capture");
  EXPECT_STREQ(DockingEventKindName(DockingEventKind::kDisconnect), "disconnect");
  EXPECT_STREQ(DockingEventKindName(DockingEventKind::kBreakaway), "breakaway");
  EXPECT_STREQ(DockingEventKindName(DockingEventKind::kHoseWhipWarning), "hose_whip_warning");
}

}  // namespace
}  // namespace aar
