// Statistics of the plan benchmark (bench/plan_bench.cpp), in a header of their own so that
// tests/planner/bench_statistics_test.cpp can pin them: quantiles, means and standard
// deviations of a series of runs, and the bootstrap interval of a ratio of two planners'
// medians over the same seeds.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <utility>
#include <vector>

namespace taskgrasp::bench {

/// The q-quantile of v (linear interpolation between order statistics; 0 for an empty v).
inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

/// The mean of v (0 for an empty v).
inline double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

/// The sample standard deviation of v (n - 1 in the denominator; 0 for fewer than 2 entries).
inline double standard_deviation(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

/// 95% percentile-bootstrap interval of median(num) / median(den), over seeds. The two series
/// are paired (entry k of each is seed k's run), so each resample draws seeds and takes both
/// planners' runs on them. A fixed generator: the same times give the same interval.
inline std::pair<double, double> ratio_interval(const std::vector<double>& num, const std::vector<double>& den) {
  const std::size_t n = std::min(num.size(), den.size());
  if (n == 0) return {0.0, 0.0};
  std::mt19937_64 rng(20121214);
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  std::vector<double> ratios, a(n), b(n);
  constexpr int kResamples = 2000;
  for (int r = 0; r < kResamples; ++r) {
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = pick(rng);
      a[k] = num[i];
      b[k] = den[i];
    }
    const double mb = quantile(b, 0.5);
    if (mb > 0) ratios.push_back(quantile(a, 0.5) / mb);
  }
  return {quantile(ratios, 0.025), quantile(ratios, 0.975)};
}

}  // namespace taskgrasp::bench
