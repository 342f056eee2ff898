// The overload policies in isolation: LATEST_ONLY keeps the newest frame and counts drops;
// QUEUE is a bounded FIFO that refuses (never drops) when full.
#include "server/pending_frames.h"

#include <gtest/gtest.h>

namespace aura::server {
namespace {

SourceFrame Frame(uint64_t n) {
  SourceFrame f;
  f.frame_number = n;
  return f;
}

TEST(PendingFrames, LatestOnlyKeepsNewestAndCountsDrops) {
  PendingFrames p({StreamPolicy::Overload::kLatestOnly, 1});
  EXPECT_EQ(p.Push(Frame(1)), PendingFrames::PushResult::kQueued);
  EXPECT_EQ(p.Push(Frame(2)), PendingFrames::PushResult::kReplacedOldest);
  EXPECT_EQ(p.Push(Frame(3)), PendingFrames::PushResult::kReplacedOldest);
  EXPECT_EQ(p.dropped(), 2u);
  SourceFrame out;
  ASSERT_TRUE(p.Pop(&out));
  EXPECT_EQ(out.frame_number, 3u);
  EXPECT_FALSE(p.Pop(&out));
}

TEST(PendingFrames, QueueIsFifoAndRefusesWhenFull) {
  PendingFrames p({StreamPolicy::Overload::kQueue, 3});
  for (uint64_t n = 0; n < 3; ++n) EXPECT_EQ(p.Push(Frame(n)), PendingFrames::PushResult::kQueued);
  EXPECT_TRUE(p.full());
  EXPECT_EQ(p.Push(Frame(9)), PendingFrames::PushResult::kFull);
  SourceFrame out;
  for (uint64_t n = 0; n < 3; ++n) {
    ASSERT_TRUE(p.Pop(&out));
    EXPECT_EQ(out.frame_number, n);
    p.Push(Frame(10 + n));  // wrap the ring
  }
  ASSERT_TRUE(p.Pop(&out));
  EXPECT_EQ(out.frame_number, 10u);
  EXPECT_EQ(p.dropped(), 0u);
  EXPECT_EQ(p.Clear(), 2);
  EXPECT_TRUE(p.empty());
}

}  // namespace
}  // namespace aura::server
