// Server-wide counters for GetStats and the periodic log line. Counters are atomics (bumped
// from reactions and workers); solve times and when each solve ended go into a fixed ring
// (the recent frames) under a mutex held for a few nanoseconds per frame.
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
  // Frames processed in the last rate window (kRateWindow unless constructed otherwise),
  // divided by that window, or by the uptime while the server is younger; when the last
  // kWindow frames all fall in the window, over their span. The log interval plays no part.
  double frames_per_second = 0;
  double solve_p50_us = 0;  // over the last kWindow solves (core/metrics/percentile.h)
  double solve_p99_us = 0;
  double uptime_s = 0;
};

class ServerStats {
 public:
  static constexpr int kWindow = 4096;
  static constexpr std::chrono::milliseconds kRateWindow{10000};

  explicit ServerStats(std::chrono::milliseconds rate_window = kRateWindow);

  void StreamOpened() { ++streams_total_; ++active_streams_; }
  void StreamClosed() { --active_streams_; }
  void StreamRejected() { ++streams_rejected_; }
  void FrameReceived() { ++frames_received_; }
  void FramesDropped(uint64_t n) { frames_dropped_ += n; }
  void FrameProcessed(double solve_us);

  StatsSnapshot Snapshot() const;

 private:
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start_;
  const std::chrono::milliseconds rate_window_;
  std::atomic<int> active_streams_{0};
  std::atomic<uint64_t> streams_total_{0}, streams_rejected_{0}, frames_received_{0},
      frames_processed_{0}, frames_dropped_{0};

  mutable std::mutex mu_;
  std::array<float, kWindow> solve_us_{};             // ring of recent solve times
  std::array<Clock::time_point, kWindow> done_at_{};  // when each of them ended
  int solve_count_ = 0;                               // valid entries, <= kWindow
  int solve_next_ = 0;
};

}  // namespace aura::server
