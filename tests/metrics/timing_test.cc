#include "core/metrics/timing.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "core/metrics/interaction_error.h"

namespace aura::metrics {
namespace {

TEST(Percentiles, OneToHundred) {
  PercentileAccumulator acc;
  for (int i = 100; i >= 1; --i) acc.Add(i);  // order of arrival does not matter
  const SampleSummary s = acc.Summary();
  EXPECT_EQ(s.count, 100u);
  EXPECT_DOUBLE_EQ(s.mean, 50.5);
  EXPECT_DOUBLE_EQ(s.p50, 50.5);   // rank 49.5
  EXPECT_DOUBLE_EQ(s.p95, 95.05);  // rank 94.05
  EXPECT_DOUBLE_EQ(s.p99, 99.01);  // rank 98.01
  EXPECT_DOUBLE_EQ(s.max, 100.0);
  EXPECT_DOUBLE_EQ(acc.Percentile(0.0), 1.0);
}

TEST(Percentiles, EmptyAndSingle) {
  PercentileAccumulator acc;
  EXPECT_EQ(acc.Summary().count, 0u);
  EXPECT_EQ(acc.Percentile(0.5), 0.0);
  acc.Add(3.5);
  const SampleSummary s = acc.Summary();
  EXPECT_DOUBLE_EQ(s.p50, 3.5);
  EXPECT_DOUBLE_EQ(s.p99, 3.5);
  EXPECT_DOUBLE_EQ(s.max, 3.5);
}

// A known sleep: the watch reads at least the time slept (a lower bound only: a loaded machine
// may sleep much longer), and Restart starts it again from zero.
TEST(Stopwatch, ReadsAtLeastTheTimeSleptAndRestarts) {
  Stopwatch watch;
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const double slept_ms = watch.ElapsedMs();
  EXPECT_GE(slept_ms, 50.0);
  EXPECT_GE(watch.ElapsedMs(), slept_ms);  // steady: never goes back
  watch.Restart();
  EXPECT_LT(watch.ElapsedMs(), slept_ms);
}

// Weighted mean: (1 * 1 cm + 3 * 3 cm) / 4 = 2.5 cm over two frames; p95 unweighted.
TEST(InteractionError, WeightedMeanAndP95) {
  InteractionErrorAccumulator acc;
  const std::vector<WeightedError> frame1 = {{1.0, 0.01}};
  const std::vector<WeightedError> frame2 = {{3.0, 0.03}};
  acc.AddFrame(frame1);
  acc.AddFrame({});
  acc.AddFrame(frame2);
  EXPECT_EQ(acc.num_points(), 2u);
  EXPECT_NEAR(acc.WeightedMeanCm(), 2.5, 1e-12);
  EXPECT_NEAR(acc.P95Cm(), 1.0 + 0.95 * 2.0, 1e-12);
}

// A far, nearly weightless point barely moves the mean but shows in the tail.
TEST(InteractionError, P95IgnoresWeights) {
  InteractionErrorAccumulator acc;
  std::vector<WeightedError> frame(19, WeightedError{1.0, 0.0});
  frame.push_back({1e-6, 0.5});
  acc.AddFrame(frame);
  EXPECT_LT(acc.WeightedMeanCm(), 1e-3);
  EXPECT_NEAR(acc.P95Cm(), 0.05 * 50.0, 1e-9);  // rank 18.05: 5 % of the way to 50 cm
}

TEST(InteractionError, EmptyIsZero) {
  InteractionErrorAccumulator acc;
  EXPECT_EQ(acc.WeightedMeanCm(), 0.0);
  EXPECT_EQ(acc.P95Cm(), 0.0);
}

}  // namespace
}  // namespace aura::metrics
