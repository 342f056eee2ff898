#include "clients/cpp/latency_stats.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace aura::client {

double Percentile(std::vector<double>& samples, double p) {
  if (samples.empty()) return 0;
  std::sort(samples.begin(), samples.end());
  // Nearest rank: the smallest sample with at least p% of the samples at or below it.
  const double rank = std::ceil(p / 100.0 * static_cast<double>(samples.size()));
  const size_t index = static_cast<size_t>(std::clamp(rank, 1.0, double(samples.size()))) - 1;
  return samples[index];
}

LatencySummary Summarize(std::vector<double> samples_us) {
  LatencySummary s;
  s.count = samples_us.size();
  if (samples_us.empty()) return s;
  s.p50_ms = Percentile(samples_us, 50) / 1e3;
  s.p95_ms = Percentile(samples_us, 95) / 1e3;
  s.p99_ms = Percentile(samples_us, 99) / 1e3;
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
