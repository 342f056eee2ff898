// The one percentile definition of the project: the run report and aura-bench (timing.h),
// aura-client and aura-load (clients/cpp/latency_stats.h) and the server's GetStats
// (server/server_stats.h) all report percentiles through these, so their p99s are one
// statistic. Its own library (aura_percentile), free of every other dependency, so the
// clients and the server link it without the metrics area.
//
// Linear interpolation between the closest ranks (NumPy's default, Hyndman & Fan type 7): of
// n samples sorted x_0 <= ... <= x_(n-1), the q-quantile is x_lo + (r - lo) (x_(lo+1) - x_lo)
// with rank r = q (n - 1) and lo = floor(r). So p50 of {1, 2, 3, 4} is 2.5, q = 0 is the min
// and q = 1 the max, and a single sample is every percentile. q is clamped to [0, 1]. No
// samples: 0 (a figure of nothing; callers report the count beside it).
#pragma once

#include <span>

namespace aura {

// The q-quantile (q in [0, 1]) of `sorted`, which is in increasing order.
double PercentileOfSorted(std::span<const double> sorted, double q);

// The same of unsorted `samples`, which it reorders (a partial selection: O(n), no
// allocation).
double Percentile(std::span<double> samples, double q);

}  // namespace aura
