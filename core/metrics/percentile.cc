#include "core/metrics/percentile.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace aura {
namespace {

// Rank r = q (n - 1) of a non-empty sample of n: its floor and the fraction past it.
struct Rank {
  std::size_t lo;
  double t;
};

Rank RankOf(std::size_t n, double q) {
  const double r = std::clamp(q, 0.0, 1.0) * static_cast<double>(n - 1);
  const std::size_t lo = std::min(static_cast<std::size_t>(std::floor(r)), n - 1);
  return {lo, r - static_cast<double>(lo)};
}

}  // namespace

double PercentileOfSorted(std::span<const double> sorted, double q) {
  if (sorted.empty()) return 0.0;
  const Rank r = RankOf(sorted.size(), q);
  const std::size_t hi = std::min(r.lo + 1, sorted.size() - 1);
  return sorted[r.lo] + r.t * (sorted[hi] - sorted[r.lo]);
}

double Percentile(std::span<double> samples, double q) {
  if (samples.empty()) return 0.0;
  const Rank r = RankOf(samples.size(), q);
  const auto lo = samples.begin() + static_cast<std::ptrdiff_t>(r.lo);
  std::nth_element(samples.begin(), lo, samples.end());
  if (r.t == 0.0 || lo + 1 == samples.end()) return *lo;
  // Everything after the lo-th is >= it, so the next order statistic is their minimum.
  const double next = *std::min_element(lo + 1, samples.end());
  return *lo + r.t * (next - *lo);
}

}  // namespace aura
