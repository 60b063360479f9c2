// Cluster identities across frames: growth keeps, merge takes the larger part's identity,
// split leaves it with the largest fragment.
#include <gtest/gtest.h>

#include <set>

#include "video/cluster_tracker.hpp"

using mg::video::ClusterTracker;

// Frame 1: clusters {0,1,2} {3,4} {5}. Every cluster gets its own identity.
// Frame 2: grain 5 joins the first cluster, whose index also changes (0 -> 1): it keeps
// its identity; {3,4} keeps its identity under a new index.
TEST(VideoClusterTracker, GrowingClusterKeepsIdentityWhateverItsIndex) {
  ClusterTracker t;
  const auto a = t.update({0, 0, 0, 1, 1, 2});
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(std::set<int>(a.begin(), a.end()).size(), 3u);
  const auto b = t.update({1, 1, 1, 0, 0, 1});
  EXPECT_EQ(b[1], a[0]);
  EXPECT_EQ(b[0], a[1]);
}

// {0,1,2} (3 grains) merges with {3,4} (2 grains): the merged cluster takes the identity
// of the 3-grain part, not of the 2-grain part, whatever the cluster indices.
TEST(VideoClusterTracker, MergedClusterTakesIdentityOfLargerPart) {
  ClusterTracker t;
  const auto a = t.update({1, 1, 1, 0, 0, 2});  // larger part has index 1 here
  const auto b = t.update({0, 0, 0, 0, 0, 1});
  EXPECT_EQ(b[0], a[1]);
  EXPECT_EQ(b[1], a[2]);
  // and the other way round: larger part listed first
  ClusterTracker u;
  const auto c = u.update({0, 0, 1, 1, 1, 2});
  const auto d = u.update({0, 0, 0, 0, 0, 1});
  EXPECT_EQ(d[0], c[1]);
}

// Equal parts: the older identity (smaller number) wins, deterministically.
TEST(VideoClusterTracker, MergeOfEqualPartsKeepsOlderIdentity) {
  ClusterTracker t;
  const auto a = t.update({0, 0, 1, 1});
  const auto b = t.update({0, 0, 0, 0});
  EXPECT_EQ(b[0], std::min(a[0], a[1]));
}

// A split: the 4-grain fragment keeps the identity, the 2-grain one gets a new one.
TEST(VideoClusterTracker, SplitLeavesIdentityWithLargestFragmentAndNewOneForOthers) {
  ClusterTracker t;
  const auto a = t.update({0, 0, 0, 0, 0, 0, 1});
  const auto b = t.update({1, 1, 0, 0, 0, 0, 2});
  EXPECT_EQ(b[0], a[0]);
  EXPECT_EQ(b[2], a[1]);
  EXPECT_NE(b[1], a[0]);
  EXPECT_NE(b[1], a[1]);
  EXPECT_EQ(t.identities_issued(), 3);
}

// A change in the number of grains starts afresh (no stale identities), and the colour
// of consecutive identities differs visibly (> 0.2 in some channel).
TEST(VideoClusterTracker, NewGrainCountRestartsAndColoursOfNeighbouringIdentitiesDiffer) {
  ClusterTracker t;
  t.update({0, 1});
  const auto b = t.update({0, 0, 1});
  EXPECT_EQ(b.size(), 2u);
  EXPECT_EQ(t.grain_identity().size(), 3u);
  for (int i = 0; i < 50; ++i) {
    const auto c0 = mg::video::identity_colour(i), c1 = mg::video::identity_colour(i + 1);
    float dmax = 0;
    for (int k = 0; k < 3; ++k) {
      dmax = std::max(dmax, std::abs(c0[k] - c1[k]));
      EXPECT_GE(c0[k], 0.0f);
      EXPECT_LE(c0[k], 1.0f);
    }
    EXPECT_GT(dmax, 0.2f) << i;
  }
}

// Palette slots: monomers -1; the first clusters take distinct slots; a cluster keeps its
// slot while it grows and after other clusters appear; a merged cluster keeps the slot of
// its larger part.
TEST(VideoClusterTracker, ColourSlotsStableThroughGrowthAndMergeMonomersGrey) {
  ClusterTracker t;
  // grains 0-2 cluster A, 3-4 cluster B, 5-7 monomers
  t.update({0, 0, 0, 1, 1, 2, 3, 4});
  auto s1 = t.color_slots(12);
  EXPECT_EQ(s1[5], -1);
  EXPECT_EQ(s1[7], -1);
  EXPECT_GE(s1[0], 0);
  EXPECT_NE(s1[0], s1[3]);
  EXPECT_EQ(s1[0], s1[2]);
  // grain 5 joins A; grains 6 and 7 form a dimer C (new slot, distinct from A's and B's)
  t.update({1, 1, 1, 0, 0, 1, 2, 2});
  auto s2 = t.color_slots(12);
  EXPECT_EQ(s2[0], s1[0]);
  EXPECT_EQ(s2[5], s1[0]);
  EXPECT_EQ(s2[3], s1[3]);
  EXPECT_NE(s2[6], s2[0]);
  EXPECT_NE(s2[6], s2[3]);
  // A (4 grains) and B (2 grains) merge: the slot of A
  t.update({0, 0, 0, 0, 0, 0, 1, 1});
  auto s3 = t.color_slots(12);
  for (int g = 0; g < 6; ++g) EXPECT_EQ(s3[g], s1[0]) << g;
  EXPECT_EQ(s3[6], s2[6]);
}
