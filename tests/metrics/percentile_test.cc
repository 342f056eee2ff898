// Known answers of the one percentile definition (percentile.h): linear interpolation between
// the closest ranks, NumPy's default (numpy.percentile(x, 100 q)).
#include "core/metrics/percentile.h"

#include <vector>

#include <gtest/gtest.h>

namespace aura {
namespace {

TEST(Percentile, InterpolatesBetweenTheClosestRanks) {
  const std::vector<double> x = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(PercentileOfSorted(x, 0.50), 2.5);
  EXPECT_DOUBLE_EQ(PercentileOfSorted(x, 0.25), 1.75);  // rank 0.75
  EXPECT_DOUBLE_EQ(PercentileOfSorted(x, 0.99), 3.97);  // rank 2.97
  EXPECT_DOUBLE_EQ(PercentileOfSorted(x, 0.0), 1.0);    // the min
  EXPECT_DOUBLE_EQ(PercentileOfSorted(x, 1.0), 4.0);    // the max
  EXPECT_DOUBLE_EQ(PercentileOfSorted(x, -1.0), 1.0);   // q is clamped to [0, 1]
  EXPECT_DOUBLE_EQ(PercentileOfSorted(x, 2.0), 4.0);
}

TEST(Percentile, UnsortedSamplesGiveTheSortedAnswer) {
  for (double q : {0.0, 0.25, 0.5, 0.95, 0.99, 1.0}) {
    std::vector<double> x = {4, 1, 3, 2};
    EXPECT_DOUBLE_EQ(Percentile(x, q), PercentileOfSorted(std::vector<double>{1, 2, 3, 4}, q)) << q;
  }
  std::vector<double> ties = {5, 5, 1, 5};
  EXPECT_DOUBLE_EQ(Percentile(ties, 0.5), 5.0);
}

TEST(Percentile, OneSampleIsEveryPercentileAndNoneIsZero) {
  std::vector<double> one = {3.5};
  for (double q : {0.0, 0.5, 0.99, 1.0}) {
    EXPECT_DOUBLE_EQ(PercentileOfSorted(one, q), 3.5);
    EXPECT_DOUBLE_EQ(Percentile(one, q), 3.5);
  }
  std::vector<double> none;
  EXPECT_EQ(PercentileOfSorted(none, 0.5), 0.0);
  EXPECT_EQ(Percentile(none, 0.5), 0.0);
}

}  // namespace
}  // namespace aura
