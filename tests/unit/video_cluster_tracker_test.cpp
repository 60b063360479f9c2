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

// Colours through short openings (kSplitGraceFrames = 3): a cluster of 4 whose contact opens
// for one frame (a 3 + 1 and then a 2 + 2 split) is drawn in one colour in every frame,
// the grain alone included; a fragment apart for 3 frames still borrows it and gets a colour
// of its own in its 4th; a grain alone for 3 frames keeps its colour, grey in the 4th.
TEST(VideoClusterTracker, AContactOpenForFewerThanThreeFramesChangesNoColour) {
  ClusterTracker t;
  t.update({0, 0, 0, 0, 1});  // cluster {0..3}, monomer 4
  const auto s0 = t.color_slots(12);
  ASSERT_GE(s0[0], 0);
  EXPECT_EQ(s0[4], -1);
  for (const std::vector<int>& frame : {std::vector<int>{0, 0, 0, 1, 2}, std::vector<int>{0, 0, 0, 0, 1},
                                        std::vector<int>{0, 0, 1, 1, 2}, std::vector<int>{0, 0, 0, 0, 1}}) {
    t.update(frame);
    const auto s = t.color_slots(12);
    for (int g = 0; g < 4; ++g) EXPECT_EQ(s[g], s0[0]) << "grain " << g;
    EXPECT_EQ(s[4], -1);
  }
  // A lasting split into {0, 1} and {2, 3}: frames 1 to 3 apart still borrow the colour,
  // frame 4 apart gives {2, 3} a slot of its own; {0, 1} keeps the original one.
  std::vector<int> seen;
  for (int k = 1; k <= 4; ++k) {
    t.update({0, 0, 1, 1, 2});
    const auto s = t.color_slots(12);
    EXPECT_EQ(s[0], s0[0]);
    seen.push_back(s[2]);
  }
  for (int k = 0; k < 3; ++k) EXPECT_EQ(seen[k], s0[0]) << "frame " << k + 1 << " apart";
  EXPECT_NE(seen[3], s0[0]);
  EXPECT_GE(seen[3], 0);
  // Grain 3 leaves {2, 3} for good: grain 2 keeps the colour for 3 frames, then grey.
  std::vector<int> alone;
  for (int k = 1; k <= 4; ++k) {
    t.update({0, 0, 1, 2, 3});
    alone.push_back(t.color_slots(12)[2]);
  }
  for (int k = 0; k < 3; ++k) EXPECT_EQ(alone[k], seen[3]) << "frame " << k + 1 << " alone";
  EXPECT_EQ(alone[3], -1);
}
