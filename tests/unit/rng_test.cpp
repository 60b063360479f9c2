#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.hpp"

// The engine is xoshiro256** seeded by SplitMix64: its first outputs for seed 0 are fixed
// numbers, so a seed gives the same stream on every standard library and machine.
TEST(Rng, SameSeedSameStreamAndUniformInUnitInterval) {
  mg::Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.uniform01();
    EXPECT_EQ(x, b.uniform01());
    differs |= (x != c.uniform01());
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
  }
  EXPECT_TRUE(differs);
}

// The mean of n uniform [0,1) numbers is 1/2 within 5 standard errors (sd 1/sqrt(12 n)).
TEST(Rng, UniformMeanIsOneHalfWithinFiveStandardErrors) {
  mg::Rng r(7);
  const int n = 100000;
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += r.uniform01();
  EXPECT_NEAR(sum / n, 0.5, 5.0 / std::sqrt(12.0 * n));
}

// below(n) hits every value of [0, n) and nothing else.
TEST(Rng, BelowCoversRangeExactly) {
  mg::Rng r(1);
  int counts[7] = {};
  for (int i = 0; i < 7000; ++i) {
    auto v = r.below(7);
    ASSERT_LT(v, 7u);
    counts[v]++;
  }
  for (int c : counts) EXPECT_GT(c, 800);
}
