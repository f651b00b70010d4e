// The plan benchmark's statistics (bench/bench_statistics.h): quantiles and the bootstrap
// interval of a ratio of medians that the benchmark's table reports as x [95%].
#include "bench_statistics.h"

#include <gtest/gtest.h>

#include <vector>

namespace {

using taskgrasp::bench::quantile;
using taskgrasp::bench::ratio_interval;

TEST(BenchStatistics, QuantilesInterpolateBetweenOrderStatistics) {
  EXPECT_EQ(quantile({3.0, 1.0, 2.0}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(quantile({4.0, 1.0, 3.0, 2.0}, 0.25), 1.75);
  EXPECT_EQ(quantile({4.0, 1.0, 3.0, 2.0}, 1.0), 4.0);
  EXPECT_EQ(quantile({}, 0.5), 0.0);
}

TEST(BenchStatistics, RatioOfProportionalSeriesHasNoSpread) {
  std::vector<double> den, num;
  for (int k = 1; k <= 50; ++k) {
    den.push_back(0.001 * k * k);
    num.push_back(3.0 * den.back());
  }
  const auto [lo, hi] = ratio_interval(num, den);
  EXPECT_DOUBLE_EQ(lo, 3.0);
  EXPECT_DOUBLE_EQ(hi, 3.0);
}

TEST(BenchStatistics, RatioIntervalHoldsTheEstimateAndIsRepeatable) {
  // Seed k's runs: the baseline takes 2x to 4x the planner's time, in a spread order.
  std::vector<double> den, num;
  for (int k = 0; k < 100; ++k) {
    den.push_back(0.010 + 0.0001 * ((k * 37) % 100));
    num.push_back(den.back() * (2.0 + 0.02 * ((k * 61) % 101)));
  }
  const double estimate = quantile(num, 0.5) / quantile(den, 0.5);
  const auto [lo, hi] = ratio_interval(num, den);
  EXPECT_LT(lo, estimate);
  EXPECT_GT(hi, estimate);
  EXPECT_GT(lo, 2.0);
  EXPECT_LT(hi, 4.0);
  const auto again = ratio_interval(num, den);
  EXPECT_EQ(again.first, lo);
  EXPECT_EQ(again.second, hi);
}

}  // namespace
