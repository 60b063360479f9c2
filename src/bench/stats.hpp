#pragma once
// Small statistics for comparing runs: mean, standard deviation, standard error, the median
// (those of sweep/statistics.hpp, with 0 for what an empty sample lacks), and Welch's
// two-sample t-test. scripts/two_sample.py computes Welch's t and p again in Python, for the
// offline scripts; tests/unit/bench_stats_test.cpp holds the two to the same values.

#include <vector>

namespace mg::stats {

struct Summary {
  int n = 0;
  double mean = 0, sd = 0, se = 0;  // sd with n - 1; se = sd / sqrt(n)
};
Summary summarize(const std::vector<double>& x);
double median(std::vector<double> x);

struct WelchTest {
  double difference = 0;     // mean(a) - mean(b)
  double se = 0;             // standard error of the difference
  double t = 0, dof = 0;
  double p_two_sided = 1;    // from Student's t with Welch-Satterthwaite degrees of freedom
};
WelchTest welch(const std::vector<double>& a, const std::vector<double>& b);

// Regularized incomplete beta I_x(a, b) (continued fraction), for the t distribution.
double incomplete_beta(double a, double b, double x);

}  // namespace mg::stats
