// Server-wide counters for GetStats and the periodic log line. Counters are atomics (bumped
// from reactions and workers); solve times go into a fixed ring (the recent window) under a
// mutex held for a few nanoseconds per frame.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>

namespace aura::server {

struct StatsSnapshot {
  int active_streams = 0;
  uint64_t streams_total = 0;
  uint64_t streams_rejected = 0;
  uint64_t frames_received = 0;
  uint64_t frames_processed = 0;
  uint64_t frames_dropped = 0;
  double frames_per_second = 0;  // over the last completed period (or since start)
  double solve_p50_us = 0;       // over the last kWindow solves (core/metrics/percentile.h)
  double solve_p99_us = 0;
  double uptime_s = 0;
};

class ServerStats {
 public:
  static constexpr int kWindow = 4096;

  ServerStats();

  void StreamOpened() { ++streams_total_; ++active_streams_; }
  void StreamClosed() { --active_streams_; }
  void StreamRejected() { ++streams_rejected_; }
  void FrameReceived() { ++frames_received_; }
  void FramesDropped(uint64_t n) { frames_dropped_ += n; }
  void FrameProcessed(double solve_us);

  // Closes the current period (for frames_per_second); the housekeeper calls it on its timer.
  void EndPeriod();
  StatsSnapshot Snapshot() const;

 private:
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start_;
  std::atomic<int> active_streams_{0};
  std::atomic<uint64_t> streams_total_{0}, streams_rejected_{0}, frames_received_{0},
      frames_processed_{0}, frames_dropped_{0};

  mutable std::mutex mu_;
  std::array<float, kWindow> solve_us_{};  // ring of recent solve times
  int solve_count_ = 0;                    // valid entries, <= kWindow
  int solve_next_ = 0;
  Clock::time_point period_start_;
  uint64_t period_start_frames_ = 0;
  double last_period_fps_ = -1;  // < 0: no period completed yet
};

}  // namespace aura::server
