#include "server/server_stats.h"

#include <algorithm>
#include <vector>

#include "core/metrics/percentile.h"

namespace aura::server {

ServerStats::ServerStats() : start_(Clock::now()), period_start_(start_) {}

void ServerStats::FrameProcessed(double solve_us) {
  ++frames_processed_;
  std::lock_guard lock(mu_);
  solve_us_[solve_next_] = static_cast<float>(solve_us);
  solve_next_ = (solve_next_ + 1) % kWindow;
  solve_count_ = std::min(solve_count_ + 1, kWindow);
}

void ServerStats::EndPeriod() {
  const Clock::time_point now = Clock::now();
  const uint64_t frames = frames_processed_.load();
  std::lock_guard lock(mu_);
  const double dt = std::chrono::duration<double>(now - period_start_).count();
  if (dt > 0) last_period_fps_ = static_cast<double>(frames - period_start_frames_) / dt;
  period_start_ = now;
  period_start_frames_ = frames;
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
    if (last_period_fps_ >= 0) {
      s.frames_per_second = last_period_fps_;
    } else if (s.uptime_s > 0) {
      s.frames_per_second = static_cast<double>(s.frames_processed) / s.uptime_s;
    }
  }
  // On the copy, off the hot path (percentile.h: a partial selection, O(n)).
  s.solve_p50_us = Percentile(window, 0.50);
  s.solve_p99_us = Percentile(window, 0.99);
  return s;
}

}  // namespace aura::server
