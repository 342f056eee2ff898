#include "core/metrics/timing.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

namespace aura::metrics {

double PercentileOfSorted(const std::vector<double>& sorted, double q) {
  assert(!sorted.empty() && "PercentileOfSorted: no samples");
  q = std::clamp(q, 0.0, 1.0);
  const double rank = q * static_cast<double>(sorted.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double t = rank - static_cast<double>(lo);
  return sorted[lo] + t * (sorted[hi] - sorted[lo]);
}

SampleSummary PercentileAccumulator::Summary() const {
  SampleSummary s;
  s.count = samples_.size();
  if (samples_.empty()) return s;
  std::vector<double> sorted = samples_;
  std::sort(sorted.begin(), sorted.end());
  s.mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(s.count);
  s.p50 = PercentileOfSorted(sorted, 0.50);
  s.p95 = PercentileOfSorted(sorted, 0.95);
  s.p99 = PercentileOfSorted(sorted, 0.99);
  s.max = sorted.back();
  return s;
}

double PercentileAccumulator::Percentile(double q) const {
  if (samples_.empty()) return 0.0;
  std::vector<double> sorted = samples_;
  std::sort(sorted.begin(), sorted.end());
  return PercentileOfSorted(sorted, q);
}

}  // namespace aura::metrics
