#include <gtest/gtest.h>

#include <cmath>

#include "analysis/contact_graph.hpp"
#include "analysis_states.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"

namespace {
using namespace mg;
using namespace mg::analysis;
using namespace mg::analysis::test;

ContactGraph brute_force(const State& s, double tol) {
  std::vector<std::pair<int, int>> e;
  const int n = static_cast<int>(s.grains.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (surface_gap_d(s.grains[i], s.grains[j]) <= tol) e.emplace_back(i, j);
  return ContactGraph{n, e};
}

State random_state(std::uint64_t seed, int n, double half_side) {
  Rng rng(seed);
  std::vector<Grain> g;
  for (int i = 0; i < n; ++i) {
    const double x = rng.uniform(-half_side, half_side), y = rng.uniform(-half_side, half_side);
    const int type = rng.below(2) == 0 ? 1 : 2;
    g.push_back(rng.below(2) == 0 ? disk(x, y, type) : triangle(x, y, rng.uniform(-3.2, 3.2), type));
  }
  return state_of(g);
}

// The cell grid finds exactly the pairs an O(N^2) scan finds (identical edge lists) on a
// random dense state of 600 mixed disks and triangles (mg::Rng(5), about 1.5 grains per
// d^2, overlaps allowed), at the default tolerance and at 0.3 d.
TEST(AnalysisContacts, CellGridEqualsBruteForceOnRandomDenseStateExactly) {
  const State s = random_state(5, 600, 10.0);
  for (double tol : {kDefaultGapTolerance_d, 0.3}) {
    const ContactGraph grid = geometric_contacts(s, tol);
    const ContactGraph brute = brute_force(s, tol);
    EXPECT_EQ(grid.n, 600);
    EXPECT_EQ(grid.edges, brute.edges) << "tolerance " << tol;
    EXPECT_GT(grid.edges.size(), 300u);  // dense enough for the check to mean something
  }
}

// A state spread far apart (a cluster at the origin, stray grains 1e5 d away) still gives
// the brute-force edges: the grid coarsens instead of allocating 1e10 cells.
TEST(AnalysisContacts, CellGridEqualsBruteForceOnWidelySpreadStateExactly) {
  State s = random_state(9, 200, 4.0);
  s.grains.push_back(disk(1e5, 1e5));
  s.grains.push_back(disk(1e5 + 1.0, 1e5));
  s.grains.push_back(disk(-1e5, 3.0));
  const ContactGraph grid = geometric_contacts(s);
  EXPECT_EQ(grid.edges, brute_force(s, kDefaultGapTolerance_d).edges);
  EXPECT_EQ(grid.edges.back(), (std::pair<int, int>{200, 201}));
}

// Touching means gap <= tolerance: at the default 0.03 d, triangles resting face to face at
// Box2D's two skins (0.02 d) touch, and so do disks 0.025 d apart; disks 0.035 d apart do not;
// no grains, no edges.
TEST(AnalysisContacts, DefaultToleranceIsThreeHundredthsOfD) {
  const double rin = geometry::kTriangleInradius_d, pi = units::kPi;
  EXPECT_EQ(geometric_contacts(state_of({triangle(0, 0, pi), triangle(2 * rin + 0.0201, 0, 0)})).edges.size(), 1u);
  EXPECT_EQ(geometric_contacts(state_of({disk(0, 0), disk(1.025, 0)})).edges.size(), 1u);
  EXPECT_EQ(geometric_contacts(state_of({disk(0, 0), disk(1.035, 0)})).edges.size(), 0u);
  EXPECT_EQ(geometric_contacts(state_of({disk(0, 0), disk(1.035, 0)}), 0.04).edges.size(), 1u);
  EXPECT_EQ(geometric_contacts(State{}).n, 0);
  EXPECT_TRUE(geometric_contacts(State{}).edges.empty());
}

// A non-finite grain position is a bad input and names the grain.
TEST(AnalysisContacts, NonFinitePositionIsAnInputErrorNamingTheGrain) {
  State s = state_of({disk(0, 0), disk(std::nan(""), 0)});
  try {
    geometric_contacts(s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("grain 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(geometric_contacts(state_of({disk(0, 0)}), -0.1), InputError);
}

// grains_touch is exactly surface_gap_d <= tol (its bounding-circle early out never changes
// the answer): 5000 random disk/triangle pairs at centre distances 0 to 2 d, tol 0.02 and 0.3.
TEST(AnalysisContacts, GrainsTouchEqualsGapBelowToleranceOnRandomPairs) {
  Rng rng(3);
  int touching = 0;
  for (int t = 0; t < 5000; ++t) {
    const double r = rng.uniform(0, 2), phi = rng.uniform(-3.2, 3.2);
    const Grain a = rng.below(2) ? disk(0, 0) : triangle(0, 0, rng.uniform(-3.2, 3.2));
    const Grain b = rng.below(2) ? disk(r * std::cos(phi), r * std::sin(phi))
                                 : triangle(r * std::cos(phi), r * std::sin(phi), rng.uniform(-3.2, 3.2));
    for (double tol : {0.02, 0.3}) {
      const bool expected = surface_gap_d(a, b) <= tol;
      EXPECT_EQ(grains_touch(a, b, tol), expected) << t;
      touching += expected;
    }
  }
  EXPECT_GT(touching, 1000);
  EXPECT_LT(touching, 9000);
}

// graph_from_edges orients each pair i < j, sorts and removes duplicates; a self-contact or
// an index out of range is an input error.
TEST(AnalysisContacts, GraphFromEdgesSortsOrientsAndDeduplicates) {
  const ContactGraph g = graph_from_edges(5, {{3, 1}, {0, 4}, {1, 3}, {2, 0}});
  EXPECT_EQ(g.n, 5);
  EXPECT_EQ(g.edges, (std::vector<std::pair<int, int>>{{0, 2}, {0, 4}, {1, 3}}));
  EXPECT_THROW(graph_from_edges(3, {{1, 1}}), InputError);
  EXPECT_THROW(graph_from_edges(3, {{0, 3}}), InputError);
  EXPECT_THROW(graph_from_edges(3, {{-1, 2}}), InputError);
}

}  // namespace
