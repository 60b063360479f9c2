// The statistics behind the benchmark's accuracy columns, against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "bench/pareto_plot.hpp"
#include "bench/stats.hpp"

using namespace mg::stats;

// mean, sd (n - 1) and se of {2, 4, 4, 4, 5, 5, 7, 9}: 5, sqrt(32/7), sqrt(32/7)/sqrt(8), to 1e-12.
TEST(Stats, SummaryMatchesHandComputedValues) {
  const Summary s = summarize({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_NEAR(s.mean, 5.0, 1e-12);
  EXPECT_NEAR(s.sd, std::sqrt(32.0 / 7.0), 1e-12);
  EXPECT_NEAR(s.se, std::sqrt(32.0 / 7.0) / std::sqrt(8.0), 1e-12);
  EXPECT_EQ(median({3, 1, 2}), 2);
  EXPECT_EQ(median({4, 1, 2, 3}), 2.5);
}

// Student's t: for dof = 10, |t| = 2.228 is the two-sided 5% point (tables: 2.2281), p within 1e-3;
// I_x(1, 1) = x exactly.
TEST(Stats, WelchPValueMatchesTTables) {
  EXPECT_NEAR(incomplete_beta(1, 1, 0.3), 0.3, 1e-12);
  const double dof = 10, t = 2.2281;
  EXPECT_NEAR(incomplete_beta(dof / 2, 0.5, dof / (dof + t * t)), 0.05, 1e-3);
  // Two samples of variance 0.8 (n = 6 each), means 0 and 1.5: t = 1.5/sqrt(2 * 0.8/6) = 2.905,
  // dof 10, so p = 0.016 (tables: between the 1% and 5% points).
  const WelchTest w = welch({-1, 1, -1, 1, 0, 0}, {0.5, 2.5, 0.5, 2.5, 1.5, 1.5});
  EXPECT_NEAR(w.difference, -1.5, 1e-12);
  EXPECT_NEAR(w.dof, 10.0, 1e-9);
  EXPECT_NEAR(std::abs(w.t), 1.5 / std::sqrt(0.8 / 6 * 2), 1e-9);
  EXPECT_GT(w.p_two_sided, 0.01);
  EXPECT_LT(w.p_two_sided, 0.05);
}

// The Pareto front of (time, error): a point is dropped only when another is at least as fast
// and as accurate and better in one; ties in both stay on the front.
TEST(Pareto, FrontKeepsExactlyTheUndominatedPoints) {
  using mg::bench::ParetoPoint;
  const std::vector<ParetoPoint> p = {{"a", 1.0, 0.1}, {"b", 2.0, 0.05}, {"c", 3.0, 0.2}, {"d", 0.5, 0.5},
                                      {"e", 2.0, 0.05}, {"f", 1.0, 0.3}};
  const std::vector<bool> front = mg::bench::pareto_front(p);
  EXPECT_EQ(front, (std::vector<bool>{true, true, false, true, true, false}));
}
