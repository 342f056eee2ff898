// Percentile summaries of latency samples, shared by aura-client and aura-load so that both
// report the same figures the same way (microseconds in, ms out), with the percentiles of
// the run report, aura-bench and the server (core/metrics/percentile.h).
#pragma once

#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

namespace aura::client {

struct LatencySummary {
  size_t count = 0;
  double p50_ms = 0, p95_ms = 0, p99_ms = 0, max_ms = 0, mean_ms = 0;
};

// Summary of microsecond samples, in milliseconds. Copies, so the caller's order is kept.
LatencySummary Summarize(std::vector<double> samples_us);

nlohmann::json ToJson(const LatencySummary& s);

}  // namespace aura::client
