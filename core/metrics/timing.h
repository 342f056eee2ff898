// Order statistics of a stream of samples (per-stage and per-frame times, interaction-point
// errors): keeps every sample, because exact tails are the point of p99 and a run of a few
// thousand frames costs a few tens of kilobytes. Percentiles are percentile.h's (linear
// interpolation between the closest ranks).
#pragma once

#include <chrono>
#include <cstddef>
#include <vector>

namespace aura::metrics {

struct SampleSummary {
  std::size_t count = 0;
  // In the samples' unit; all 0 when count == 0.
  double mean = 0.0, p50 = 0.0, p95 = 0.0, p99 = 0.0, max = 0.0;
};

class PercentileAccumulator {
 public:
  void Add(double sample) { samples_.push_back(sample); }
  void Reserve(std::size_t n) { samples_.reserve(n); }
  std::size_t count() const { return samples_.size(); }
  // Sorts a copy: O(n log n), meant for the end of a run, not per frame.
  SampleSummary Summary() const;
  // One percentile, q in [0, 1] (percentile.h); 0 when empty.
  double Percentile(double q) const;

 private:
  std::vector<double> samples_;
};

// Wall-clock milliseconds since construction or Restart (steady clock), for stage timing.
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double ElapsedMs() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
        .count();
  }
  void Restart() { start_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace aura::metrics
