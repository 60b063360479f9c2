#pragma once
// The project's random numbers: a named engine (xoshiro256**, seeded by SplitMix64) and its
// own distributions, so that a seed gives the same numbers on every standard library.

#include <cstdint>

namespace mg {

class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  std::uint64_t next_u64();
  // Uniform in [0, 1) with 53 random bits.
  double uniform01();
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  // Uniform integer in [0, n), n > 0, without modulo bias.
  std::uint64_t below(std::uint64_t n);

 private:
  std::uint64_t s_[4];
};

}  // namespace mg
