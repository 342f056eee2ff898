#include "core/metrics/timing.h"

#include <algorithm>
#include <numeric>

#include "core/metrics/percentile.h"

namespace aura::metrics {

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
  std::vector<double> copy = samples_;
  return aura::Percentile(copy, q);
}

}  // namespace aura::metrics
