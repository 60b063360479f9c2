// The figures a check compares: golden JSON round trip, strict reading, and comparison under
// the tolerances (default: exact, since every figure is a count or a ratio of counts).
#include <gtest/gtest.h>

#include "check/check_figures.hpp"
#include "check_support.hpp"
#include "core/error.hpp"

namespace mg::check {
namespace {

Figures sample() {
  Figures f;
  f.k1 = 1.0625;
  f.k2 = 2.0 / 3.0;  // not exactly printable: the JSON must round-trip it anyway
  f.cluster_count = 30;
  f.largest_cluster = 10;
  f.shape_counts[0] = 14, f.shape_counts[1] = 8, f.shape_counts[3] = 8;
  f.steps = 2032;
  f.time_s = 2.032;
  return f;
}

std::string error_of(const std::string& text) {
  try {
    parse_golden_json(text, "x.golden.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CheckFigures, GoldenJsonRoundTripsBitForBit) {
  const Figures f = sample();
  const Figures g = parse_golden_json(golden_json_text(f), "x");
  EXPECT_EQ(g.k1, f.k1);
  EXPECT_EQ(g.k2, f.k2);
  EXPECT_EQ(g.cluster_count, f.cluster_count);
  EXPECT_EQ(g.largest_cluster, f.largest_cluster);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(g.shape_counts[i], f.shape_counts[i]);
  EXPECT_EQ(g.steps, f.steps);
  EXPECT_EQ(g.time_s, f.time_s);
}

TEST(CheckFigures, StrictReadingGivesOneLineNamingTheKey) {
  std::string text = golden_json_text(sample());
  EXPECT_NE(error_of("{").find("x.golden.json: not valid JSON"), std::string::npos);
  EXPECT_NE(error_of("[1]").find("expected a JSON object"), std::string::npos);
  std::string missing = text;
  missing.replace(missing.find("\"k1\""), 4, "\"kk\"");
  const std::string e = error_of(missing);
  EXPECT_TRUE(testing::one_line(e)) << e;
  EXPECT_NE(e.find("x.golden.json: kk: unknown key"), std::string::npos) << e;
  std::string wrong = text;
  wrong.replace(wrong.find("\"cluster_count\": 30"), 19, "\"cluster_count\": \"30\"");
  EXPECT_NE(error_of(wrong).find("cluster_count: expected a non-negative integer"), std::string::npos);
  std::string shape = text;
  shape.replace(shape.find("\"linear\""), 8, "\"line\"");
  EXPECT_NE(error_of(shape).find("shape_counts.line: unknown key"), std::string::npos);
  EXPECT_NE(error_of("{\"k1\": 1}").find("k2: missing"), std::string::npos);
}

TEST(CheckFigures, EqualFiguresAgreeAndStepsAreShownNotCompared) {
  Figures a = sample(), g = sample();
  a.steps = 9999;  // a longer run with the same structures still passes
  const auto rows = compare_figures(a, g, Tolerances{});
  EXPECT_TRUE(figures_agree(rows));
  EXPECT_EQ(rows.size(), 11u);
  EXPECT_EQ(failing_figures_line(rows), "");
}

TEST(CheckFigures, OneClusterMoreFailsWithToleranceZeroAndPassesWithOne) {
  Figures a = sample();
  const Figures g = sample();
  a.cluster_count += 1;
  Tolerances t;
  auto rows = compare_figures(a, g, t);
  EXPECT_FALSE(figures_agree(rows));
  EXPECT_EQ(failing_figures_line(rows), "clusters incl. monomers 30 -> 31 (+-0)");
  t.cluster_count_abs = 1;
  EXPECT_TRUE(figures_agree(compare_figures(a, g, t)));
}

// <k_1> = (sum of type-1 degrees) / N_1: one contact more among N_1 = 32 grains moves it by
// 1/32 (or 2/32), far beyond the default 1e-6 that only absorbs printing.
TEST(CheckFigures, OneContactMoreMovesK1BeyondTheDefaultTolerance) {
  Figures a = sample();
  a.k1 += 1.0 / 32.0;
  EXPECT_FALSE(figures_agree(compare_figures(a, sample(), Tolerances{})));
  a = sample();
  a.k1 += 1e-9;
  EXPECT_TRUE(figures_agree(compare_figures(a, sample(), Tolerances{})));
}

TEST(CheckFigures, ShapeCountsComparedEach) {
  Figures a = sample();
  a.shape_counts[4] = 1;  // a branched cluster appeared
  const auto rows = compare_figures(a, sample(), Tolerances{});
  EXPECT_EQ(failing_figures_line(rows), "shape: branched 0 -> 1 (+-0)");
  const std::string table = figures_table(rows);
  EXPECT_NE(table.find("DIFFERS"), std::string::npos);
  EXPECT_NE(table.find("not compared"), std::string::npos);
}

}  // namespace
}  // namespace mg::check
