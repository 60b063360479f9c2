// Initial placement: random, non-overlapping, inside the arena, exact type counts.
#include <gtest/gtest.h>

#include "analysis/contact_graph.hpp"
#include "core/error.hpp"
#include "scene/placement.hpp"

using namespace mg;

// For every mixture and mix ratio: no two grains overlap (surface gap > 0), every grain lies
// wholly inside the arena, N_1/N_2 = 15/285, 75/225, 150/150, and N a / A = 0.1488 (to 1e-4).
TEST(Placement, NoOverlapsInsideArenaExactCountsAndPackingFraction) {
  for (const char* mixture : {"DD", "TT", "DT", "TD"}) {
    for (auto [ratio, n1] : {std::pair{0.053, 15}, {0.333, 75}, {1.0, 150}}) {
      SceneConfig c;
      c.mixture = mixture;
      c.mix_ratio = ratio;
      c.seed = 11;
      const State s = initial_state(c);
      ASSERT_EQ(s.grains.size(), 300u);
      int count1 = 0;
      for (const Grain& g : s.grains) {
        count1 += g.type == 1;
        EXPECT_GT(s.arena.distance_inside_d(g.x_d, g.y_d), g.shape.circumradius_d());
        EXPECT_GE(g.angle_rad, -units::kPi);
        EXPECT_LT(g.angle_rad, units::kPi);
        EXPECT_EQ(g.shape, c.shape_of_type(g.type));
      }
      EXPECT_EQ(count1, n1) << mixture << " " << ratio;
      for (std::size_t i = 0; i < s.grains.size(); ++i)
        for (std::size_t j = i + 1; j < s.grains.size(); ++j)
          ASSERT_GT(analysis::surface_gap_d(s.grains[i], s.grains[j]), 0.0) << i << " " << j;
      EXPECT_NEAR(c.packing_fraction(), 0.1488, 1e-4);
    }
  }
}

// A clean start has no contact by the analysis' own rule (surface gap <= 0.03 d): every pair
// of grains starts more than that apart, for every mixture, in the default scene and the
// densest of the shipped ones (quick.toml: 100 grains in a 26 d arena).
TEST(Placement, ACleanStartHasNoContact) {
  static_assert(kPlacementGap_d > analysis::kDefaultGapTolerance_d);
  for (const char* mixture : {"DD", "TT", "DT", "TD"})
    for (auto [n, diameter] : {std::pair{300, 45.0}, {100, 26.0}}) {
      SceneConfig c;
      c.mixture = mixture;
      c.n_grains = n;
      c.arena_diameter_d = diameter;
      c.seed = 5;
      const State s = initial_state(c);
      const analysis::ContactGraph g = analysis::geometric_contacts(s);
      EXPECT_TRUE(g.edges.empty()) << mixture << " " << n << ": " << g.edges.size() << " contacts at t = 0";
    }
}

// The same seed places the same grains bit for bit; another seed does not.
TEST(Placement, DeterministicForASeed) {
  SceneConfig c;
  const State a = initial_state(c), b = initial_state(c);
  c.seed = 2;
  const State other = initial_state(c);
  for (std::size_t i = 0; i < a.grains.size(); ++i) {
    EXPECT_EQ(a.grains[i].x_d, b.grains[i].x_d);
    EXPECT_EQ(a.grains[i].angle_rad, b.grains[i].angle_rad);
  }
  EXPECT_NE(a.grains[0].x_d, other.grains[0].x_d);
}

// A scene too dense to place fails with a clear message after a bounded number of tries.
TEST(Placement, TooDenseSceneFailsClearlyInsteadOfHanging) {
  SceneConfig c;
  c.n_grains = 2000;
  try {
    initial_state(c);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot place 2000 grains"), std::string::npos) << e.what();
  }
}
