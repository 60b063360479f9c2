#pragma once
// Sample statistics of a metric over the seeds of one sweep point (pure functions), the one
// implementation of each in C++ (bench/stats.hpp and panel/run_index.cpp use them).

#include <algorithm>
#include <cmath>
#include <vector>

namespace mg::sweep {

struct SampleStats {
  int n = 0;
  double mean = 0;
  double sd = NAN;  // sample standard deviation, divisor n - 1 (NaN for n < 2)
  double se = NAN;  // standard error of the mean, sd / sqrt(n) (NaN for n < 2)
};

inline SampleStats sample_stats(const std::vector<double>& x) {
  SampleStats s;
  s.n = static_cast<int>(x.size());
  if (s.n == 0) {
    s.mean = NAN;
    return s;
  }
  double sum = 0;
  for (double v : x) sum += v;
  s.mean = sum / s.n;
  if (s.n < 2) return s;
  double ss = 0;
  for (double v : x) ss += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(ss / (s.n - 1));
  s.se = s.sd / std::sqrt(static_cast<double>(s.n));
  return s;
}

// The median: the middle value, or the mean of the middle two for an even count (NaN when
// `x` is empty).
inline double median(std::vector<double> x) {
  if (x.empty()) return NAN;
  std::sort(x.begin(), x.end());
  const std::size_t m = x.size() / 2;
  return x.size() % 2 ? x[m] : 0.5 * (x[m - 1] + x[m]);
}

}  // namespace mg::sweep
