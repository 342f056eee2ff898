#include "server/server_stats.h"

#include <algorithm>
#include <vector>

#include "core/metrics/percentile.h"

namespace aura::server {

ServerStats::ServerStats(std::chrono::milliseconds rate_window)
    : start_(Clock::now()), rate_window_(rate_window) {}

void ServerStats::FrameProcessed(double solve_us) {
  ++frames_processed_;
  const Clock::time_point now = Clock::now();
  std::lock_guard lock(mu_);
  solve_us_[solve_next_] = static_cast<float>(solve_us);
  done_at_[solve_next_] = now;
  solve_next_ = (solve_next_ + 1) % kWindow;
  solve_count_ = std::min(solve_count_ + 1, kWindow);
}

StatsSnapshot ServerStats::Snapshot() const {
  StatsSnapshot s;
  s.active_streams = active_streams_.load();
  s.streams_total = streams_total_.load();
  s.streams_rejected = streams_rejected_.load();
  s.frames_received = frames_received_.load();
  s.frames_processed = frames_processed_.load();
  s.frames_dropped = frames_dropped_.load();
  const Clock::time_point now = Clock::now();
  s.uptime_s = std::chrono::duration<double>(now - start_).count();

  std::vector<double> window;
  {
    std::lock_guard lock(mu_);
    window.assign(solve_us_.begin(), solve_us_.begin() + solve_count_);
    const Clock::time_point window_start = now - rate_window_;
    int recent = 0;
    for (int i = 0; i < solve_count_; ++i) recent += done_at_[i] >= window_start ? 1 : 0;
    double span_s = std::min(std::chrono::duration<double>(rate_window_).count(), s.uptime_s);
    if (recent == kWindow) {  // the ring holds less than the window: use its own span,
      // from the oldest frame's end, which the frames after it (kWindow - 1) fill
      span_s = std::chrono::duration<double>(now - done_at_[solve_next_]).count();
      --recent;
    }
    if (span_s > 0) s.frames_per_second = recent / span_s;
  }
  // On the copy, off the hot path (percentile.h: a partial selection, O(n)).
  s.solve_p50_us = Percentile(window, 0.50);
  s.solve_p99_us = Percentile(window, 0.99);
  return s;
}

}  // namespace aura::server
