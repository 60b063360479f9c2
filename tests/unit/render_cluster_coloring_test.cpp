// Cluster colours that tell neighbours apart (render/cluster_coloring.hpp): clusters within
// 3 d of each other are neighbours and get different palette slots, in stills (greedy,
// largest first) and in movies (a new cluster avoids its neighbours' slots). Exact slots.
#include <gtest/gtest.h>

#include "analysis/analysis.hpp"
#include "analysis_states.hpp"
#include "render/cluster_coloring.hpp"
#include "video/cluster_tracker.hpp"

namespace mg::render {
namespace {

using analysis::test::disk;

// A row of `n` touching disks starting at (x, y).
void add_chain(State& s, double x, double y, int n) {
  for (int k = 0; k < n; ++k) s.grains.push_back(disk(x + k, y));
}

// Three dimers in a row 2 d apart (each a neighbour of the next) and one far away.
State dimers() {
  State s;
  add_chain(s, -10, 0, 3);  // largest: a trimer
  add_chain(s, -5, 0, 2);   // 2 d gap to the trimer's end
  add_chain(s, -1, 0, 2);   // 2 d gap again
  add_chain(s, 12, 12, 2);  // far from all
  s.grains.push_back(disk(0, 10));  // a monomer
  return s;
}

TEST(RenderClusterColoring, NeighboursAreClustersWithinThreeDiameters) {
  const State s = dimers();
  const analysis::Analysis a = analysis::analyse(s);
  const auto n = cluster_neighbours(s, a);
  const int trimer = a.cluster[0], middle = a.cluster[3], right = a.cluster[5], far = a.cluster[7];
  EXPECT_EQ(n[static_cast<std::size_t>(middle)], (std::vector<int>{std::min(trimer, right), std::max(trimer, right)}));
  EXPECT_TRUE(n[static_cast<std::size_t>(far)].empty());
  EXPECT_TRUE(n[static_cast<std::size_t>(a.cluster[9])].empty());  // the monomer has none
  // Grains 5 d apart (centres), a 4 d gap, are not neighbours: trimer and right dimer.
  for (int m : n[static_cast<std::size_t>(trimer)]) EXPECT_NE(m, right);
}

TEST(RenderClusterColoring, GreedySlotsDifferBetweenNeighboursMonomersGrey) {
  const State s = dimers();
  const analysis::Analysis a = analysis::analyse(s);
  const auto slot = greedy_cluster_slots(s, a, 12);
  EXPECT_EQ(slot[0], 0);  // largest first, lowest slot
  EXPECT_NE(slot[3], slot[0]);
  EXPECT_NE(slot[5], slot[3]);
  EXPECT_EQ(slot[9], -1);
  EXPECT_EQ(slot[0], slot[2]);  // one colour per cluster
  // With two slots a path of three neighbours still alternates.
  const auto two = greedy_cluster_slots(s, a, 2);
  EXPECT_NE(two[0], two[3]);
  EXPECT_NE(two[3], two[5]);
}

TEST(RenderClusterColoring, FreeSlotAvoidsNeighboursThenPrefersTheLeastUsed) {
  EXPECT_EQ(free_slot({0, 1}, 4), 2);
  EXPECT_EQ(free_slot({}, 4, {3, 0, 1, 0}), 1);
  EXPECT_EQ(free_slot({1}, 4, {3, 0, 1, 0}), 3);
  EXPECT_EQ(free_slot({0, 0, 1}, 2), 1);  // all taken: the one fewest neighbours hold
}

// In a movie a new cluster takes a slot its neighbours do not hold, though the least-used
// rule alone would give it one of theirs.
TEST(RenderClusterColoring, TrackerGivesANewClusterASlotItsNeighboursDoNotHold) {
  video::ClusterTracker t;
  // Frame 1: clusters A (grains 0-1), B (2-3), C (4-5) take slots 0, 1, 2; 6 and 7 alone.
  t.update({0, 0, 1, 1, 2, 2, 3, 4});
  const auto s1 = t.color_slots(3);
  ASSERT_EQ((std::vector<int>{s1[0], s1[2], s1[4]}), (std::vector<int>{0, 1, 2}));
  // Frame 2: grains 6-7 form D next to A and C. Every slot is used once, so least-used
  // alone would give slot 0 (A's); D takes 1, the one its neighbours do not hold.
  t.update({0, 0, 1, 1, 2, 2, 3, 3});
  const auto s2 = t.color_slots(3, {{3}, {}, {3}, {0, 2}});
  EXPECT_EQ(s2[6], 1);
  EXPECT_EQ(s2[0], s1[0]);  // the old clusters keep theirs
  EXPECT_EQ(s2[4], s1[4]);
}

}  // namespace
}  // namespace mg::render
