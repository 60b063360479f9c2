// The statistics behind the benchmark's accuracy columns, against hand-computed values and
// against the Python scripts' own Welch test.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bench/pareto_plot.hpp"
#include "bench/stats.hpp"
#include "core/child_process.hpp"
#include "core/number_text.hpp"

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

// Welch's t is written twice: here in C++ (the bench's <k_1> and cluster comparisons) and in
// scripts/two_sample.py (authors-compare.py, paper-claims.py, which read CSVs offline and
// link nothing). Both on the same samples give the same t and p to 1e-12, relative.
TEST(Stats, WelchEqualsTheScriptsTwoSampleWelch) {
  const std::vector<std::pair<std::vector<double>, std::vector<double>>> samples = {
      {{-1, 1, -1, 1, 0, 0}, {0.5, 2.5, 0.5, 2.5, 1.5, 1.5}},            // the tables' case above
      {{2.1, 2.5, 1.9}, {2.0, 2.4}},                                       // the fewest samples, unequal n
      {{3.02, 2.96, 3.11, 2.89, 3.05, 3.00, 2.97, 3.08}, {3.01, 2.99, 3.04}},  // t near 0, p near 1
      {{1.01, 1.02, 0.99, 1.00, 1.03}, {1.41, 1.38, 1.44, 1.40, 1.39, 1.42}},  // large t, p tiny
      {{0.1, 5.0, 2.2, 9.7, 3.3, 0.4, 7.7}, {1.0, 1.1, 0.9, 1.2}},         // unequal variances
  };
  std::string input;
  for (const auto& [a, b] : samples) {
    for (const auto* x : {&a, &b}) {
      for (double v : *x) input += mg::number_text(v) + " ";
      input += "\n";
    }
  }
  mg::ChildCommand python;
  python.argv = {"/usr/bin/python3", "-c",
                 "import sys\n"
                 "sys.path.insert(0, sys.argv[1])\n"
                 "from two_sample import welch\n"
                 "lines = sys.stdin.read().splitlines()\n"
                 "for i in range(0, len(lines), 2):\n"
                 "    t, p = welch([float(v) for v in lines[i].split()], [float(v) for v in lines[i + 1].split()])\n"
                 "    print(repr(t), repr(p))\n",
                 std::string(MAGRAINS_SOURCE_DIR) + "/scripts"};
  python.input = input;
  const mg::ChildResult r = mg::run_child(python);
  if (r.start_error) GTEST_SKIP() << "no /usr/bin/python3";
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream out(r.out);
  for (const auto& [a, b] : samples) {
    double t_py = 0, p_py = 0;
    ASSERT_TRUE(out >> t_py >> p_py) << r.out;
    const WelchTest w = welch(a, b);
    EXPECT_NEAR(w.t, t_py, 1e-12 * std::abs(t_py)) << "t of sample " << &a - &samples[0].first;
    EXPECT_NEAR(w.p_two_sided, p_py, 1e-12 * std::abs(p_py)) << "p, t = " << t_py;
  }
}
