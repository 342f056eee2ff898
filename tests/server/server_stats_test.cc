// GetStats' rates: frames_per_second is over a recent window, whatever the stats log
// interval (the periodic log line is off in these tests).
#include "server/server_stats.h"

#include <gtest/gtest.h>

#include <thread>

namespace aura::server {
namespace {

using namespace std::chrono_literals;

TEST(ServerStats, FramesPerSecondIsOverTheRecentWindow) {
  ServerStats stats(300ms);
  for (int i = 0; i < 30; ++i) stats.FrameProcessed(100);
  // Within the window (and before it has once elapsed): 30 frames over the uptime so far.
  const StatsSnapshot now = stats.Snapshot();
  EXPECT_GT(now.frames_per_second, 30 / 0.3);
  std::this_thread::sleep_for(400ms);
  // Nothing in the last 300 ms: the rate is 0, not the average since start.
  EXPECT_EQ(stats.Snapshot().frames_per_second, 0);
  EXPECT_EQ(stats.Snapshot().frames_processed, 30u);
  for (int i = 0; i < 15; ++i) stats.FrameProcessed(100);
  EXPECT_NEAR(stats.Snapshot().frames_per_second, 15 / 0.3, 1e-6);
}

}  // namespace
}  // namespace aura::server
