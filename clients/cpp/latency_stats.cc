#include "clients/cpp/latency_stats.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/metrics/percentile.h"

namespace aura::client {

LatencySummary Summarize(std::vector<double> samples_us) {
  LatencySummary s;
  s.count = samples_us.size();
  if (samples_us.empty()) return s;
  std::sort(samples_us.begin(), samples_us.end());
  s.p50_ms = PercentileOfSorted(samples_us, 0.50) / 1e3;
  s.p95_ms = PercentileOfSorted(samples_us, 0.95) / 1e3;
  s.p99_ms = PercentileOfSorted(samples_us, 0.99) / 1e3;
  s.max_ms = samples_us.back() / 1e3;
  s.mean_ms = std::accumulate(samples_us.begin(), samples_us.end(), 0.0) / s.count / 1e3;
  return s;
}

nlohmann::json ToJson(const LatencySummary& s) {
  auto r3 = [](double v) { return std::round(v * 1000.0) / 1000.0; };  // 1 us resolution
  return {{"count", s.count},         {"p50_ms", r3(s.p50_ms)}, {"p95_ms", r3(s.p95_ms)},
          {"p99_ms", r3(s.p99_ms)},   {"max_ms", r3(s.max_ms)}, {"mean_ms", r3(s.mean_ms)}};
}

}  // namespace aura::client
