#include <gtest/gtest.h>

#include <cmath>

#include "analysis/analysis.hpp"
#include "analysis/shape_class.hpp"
#include "analysis_states.hpp"

namespace {
using namespace mg;
using namespace mg::analysis;
using namespace mg::analysis::test;
const double kPi = units::kPi;

// The one cluster of a state that must hold exactly one cluster.
Cluster only_cluster(const State& s) {
  const Analysis a = analyse(s);
  EXPECT_EQ(a.cluster_count, 1);
  return a.clusters.at(0);
}

// Criterion (docs/analysis.md): size 1 is a monomer, size 2 a dimer; fractions are of clusters.
TEST(AnalysisShapes, MonomersAndDimersAreCountedAsFractionsOfClusters) {
  const Analysis a = analyse(state_of({disk(0, 0), disk(5, 0), disk(10, 0), disk(11, 0)}));
  ASSERT_EQ(a.cluster_count, 3);
  EXPECT_EQ(a.clusters[0].shape, ShapeClass::Dimer);
  EXPECT_EQ(a.clusters[1].shape, ShapeClass::Monomer);
  EXPECT_EQ(a.clusters[2].shape, ShapeClass::Monomer);
  EXPECT_NEAR(a.monomer_fraction, 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(a.dimer_fraction, 1.0 / 3.0, 1e-15);
  EXPECT_EQ(a.shape_counts[static_cast<int>(ShapeClass::Monomer)], 2);
  EXPECT_NEAR(a.clusters[0].radius_of_gyration_d, 0.5, 1e-15);  // two points 1 d apart
  EXPECT_NEAR(a.clusters[0].asphericity, 1.0, 1e-15);    // a segment
  EXPECT_EQ(a.clusters[1].radius_of_gyration_d, 0.0);
}

// A straight chain of 10: inner grains degree 2, ends 1, linear; a segment of 10 points has
// R_g = sqrt((N^2 - 1) / 12) d and asphericity 1 (1e-12).
TEST(AnalysisShapes, StraightChainHasInnerDegreeTwoAndIsLinear) {
  const State s = state_of(chain(10));
  const Analysis a = analyse(s);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.degree[i], (i == 0 || i == 9) ? 1 : 2);
  const Cluster& c = a.clusters.at(0);
  EXPECT_EQ(c.shape, ShapeClass::Linear);
  EXPECT_NEAR(c.radius_of_gyration_d, std::sqrt(99.0 / 12.0), 1e-12);
  EXPECT_NEAR(c.asphericity, 1.0, 1e-12);
  EXPECT_EQ(c.n_long_arms, 2);
  EXPECT_EQ(c.backbone_grains, 10);
  // psi_n of a straight chain: every bond at 0 or pi, so both orders are 1 (no 2D arrangement).
  EXPECT_NEAR(c.psi4, 1.0, 1e-12);
  EXPECT_NEAR(c.psi6, 1.0, 1e-12);
}

// A chain bent along 250 degrees of a circle (14 disks, radius 3 d, touching neighbours) is
// linear although its asphericity is far below the elongation threshold: the criterion for
// one-grain-thick chains is topological (no cycles, backbone of all 14 grains).
TEST(AnalysisShapes, CurvedChainIsLinearByTopologyNotByAsphericity) {
  const double R = 3.0, step = 2 * std::asin(1.0 / (2 * R));
  std::vector<Grain> g;
  for (int i = 0; i < 14; ++i) g.push_back(disk(R * std::cos(i * step), R * std::sin(i * step)));
  const Cluster c = only_cluster(state_of(g));
  EXPECT_EQ(c.n_contacts, 13);
  EXPECT_LT(c.asphericity, kElongatedAsphericity);
  EXPECT_EQ(c.shape, ShapeClass::Linear);
}

// A chain with one single side grain is still linear: arms shorter than 2 grains do not count.
TEST(AnalysisShapes, ChainWithOneSideGrainIsLinear) {
  std::vector<Grain> g = chain(8);
  g.push_back(disk(3, 1));
  const Cluster c = only_cluster(state_of(g));
  EXPECT_EQ(c.n_branch_points, 1);
  EXPECT_EQ(c.n_long_arms, 2);
  EXPECT_EQ(c.shape, ShapeClass::Linear);
}

// A chain of 9 with a kink where grain 4 touches both neighbours and 3 touches 5 (a small
// loop, so not a tree) is still linear: 1 cycle per 9 grains is thin (< 1/4), and its
// backbone of 8 grains exceeds the 2 sqrt(9) = 6 on the longest path of a compact patch.
TEST(AnalysisShapes, ChainWithSmallLoopIsLinearByBackbone) {
  std::vector<Grain> g;
  for (int i = 0; i < 4; ++i) g.push_back(disk(i, 0));
  g.push_back(disk(3.5, std::sqrt(0.75)));
  for (int i = 4; i < 8; ++i) g.push_back(disk(i, 0));
  const Cluster c = only_cluster(state_of(g));
  EXPECT_EQ(c.n_contacts, 9);  // 7 along the row, 2 to the raised grain
  EXPECT_EQ(c.backbone_grains, 8);
  EXPECT_EQ(c.shape, ShapeClass::Linear);
}

// A closed ring is thin (1 cycle); a ring of 16 disks has a backbone of 9 >= 2 sqrt 16 and is
// a closed chain: linear. A ring of 8 (backbone 5, below both 2/3 of 8 and 2 sqrt 8) is not.
TEST(AnalysisShapes, LargeRingIsLinearRingOfEightIsGlobular) {
  for (int n : {16, 8}) {
    const double R = 0.5 / std::sin(kPi / n);  // neighbours exactly 1 d apart
    std::vector<Grain> g;
    for (int i = 0; i < n; ++i) g.push_back(disk(R * std::cos(2 * kPi * i / n), R * std::sin(2 * kPi * i / n)));
    const Cluster c = only_cluster(state_of(g));
    EXPECT_EQ(c.n_contacts, n);
    EXPECT_EQ(c.shape, n == 16 ? ShapeClass::Linear : ShapeClass::Globular) << n;
  }
}

// Compact patches are globular: a hexagonal patch of 2 rings (19 disks) and a 4 x 4 square
// patch (asphericity 0 to 1e-12 by symmetry, many cycles, no long arms).
TEST(AnalysisShapes, CompactHexAndSquarePatchesAreGlobular) {
  const Cluster hex = only_cluster(hex_patch(2));
  EXPECT_EQ(hex.shape, ShapeClass::Globular);
  EXPECT_NEAR(hex.asphericity, 0.0, 1e-12);
  const Cluster sq = only_cluster(square_patch(4, 4));
  EXPECT_EQ(sq.shape, ShapeClass::Globular);
  EXPECT_NEAR(sq.asphericity, 0.0, 1e-12);
  EXPECT_EQ(only_cluster(hex_patch(1)).shape, ShapeClass::Globular);
  EXPECT_EQ(only_cluster(state_of({disk(0, 0), disk(1, 0), disk(0.5, std::sqrt(0.75))})).shape,
            ShapeClass::Globular);  // three disks in a triangle
}

// A ribbon two grains thick and 10 long (square lattice) has cycles but a gyration aspect
// ratio sqrt(l1/l2) = sqrt(8.25 / 0.25) > 3: linear.
TEST(AnalysisShapes, LongTwoGrainRibbonIsLinearByElongation) {
  const Cluster c = only_cluster(square_patch(10, 2));
  EXPECT_EQ(c.n_contacts, 9 * 2 + 10);  // cyclic: more than size - 1
  EXPECT_NEAR(c.asphericity, std::pow(8.0 / 8.5, 2), 1e-12);
  EXPECT_EQ(c.shape, ShapeClass::Linear);
}

// Branched: three or more arms of >= 2 grains. A plus (4 arms of 3), a 3-armed star at 120
// degrees (arms of 4), and a comb (a chain of 9 with three teeth of 2) are branched.
TEST(AnalysisShapes, PlusStarAndCombAreBranched) {
  std::vector<Grain> plus{disk(0, 0)};
  for (const Grain& g : arms(0, 0, {0, kPi / 2, kPi, 3 * kPi / 2}, 3)) plus.push_back(g);
  const Cluster p = only_cluster(state_of(plus));
  EXPECT_EQ(p.shape, ShapeClass::Branched);
  EXPECT_EQ(p.max_degree, 4);
  EXPECT_EQ(p.n_branch_points, 1);
  EXPECT_EQ(p.n_long_arms, 4);

  std::vector<Grain> star{disk(0, 0)};
  for (const Grain& g : arms(0, 0, {0.3, 0.3 + 2 * kPi / 3, 0.3 + 4 * kPi / 3}, 4)) star.push_back(g);
  EXPECT_EQ(only_cluster(state_of(star)).shape, ShapeClass::Branched);

  std::vector<Grain> comb = chain(9);
  for (int x : {2, 4, 6})
    for (int k = 1; k <= 2; ++k) comb.push_back(disk(x, k));
  const Cluster c = only_cluster(state_of(comb));
  EXPECT_EQ(c.n_long_arms, 5);  // three teeth and both ends of the spine
  EXPECT_EQ(c.shape, ShapeClass::Branched);
}

// A compact core with three long arms is branched too, though it has cycles: a 7-disk
// hexagon with arms of 3 leaving three alternate outer grains radially.
TEST(AnalysisShapes, HexCoreWithThreeLongArmsIsBranched) {
  State s = hex_patch(1);
  for (double a : {0.0, 2 * kPi / 3, 4 * kPi / 3})
    for (const Grain& g : arms(std::cos(a), std::sin(a), {a}, 3)) s.grains.push_back(g);
  const Cluster c = only_cluster(s);
  EXPECT_EQ(c.n_long_arms, 3);
  EXPECT_EQ(c.shape, ShapeClass::Branched);
}

// One grain with four single grains around it (a "flower", the paper's type-1 grain
// surrounded by type-2 grains) has no long arm, a backbone of 3 (< 2/3 of 5 and < 2 sqrt 5)
// and no elongation: globular, neither branched nor linear.
TEST(AnalysisShapes, GrainSurroundedBySingleGrainsIsGlobular) {
  std::vector<Grain> g{disk(0, 0)};
  for (const Grain& a : arms(0, 0, {0, kPi / 2, kPi, 3 * kPi / 2}, 1)) g.push_back(a);
  const Cluster c = only_cluster(state_of(g));
  EXPECT_EQ(c.n_long_arms, 0);
  EXPECT_EQ(c.shape, ShapeClass::Globular);
}

// The classifier on its own: thresholds are applied as documented (>= at the boundary).
TEST(AnalysisShapes, ClassifierAppliesDocumentedThresholdsAtTheirBoundaries) {
  EXPECT_EQ(classify_shape({1, 0, 0, 1, 0.0}), ShapeClass::Monomer);
  EXPECT_EQ(classify_shape({2, 1, 2, 2, 1.0}), ShapeClass::Dimer);
  EXPECT_EQ(classify_shape({10, 9, 3, 6, 0.9}), ShapeClass::Branched);
  EXPECT_EQ(classify_shape({16, 15, 2, 8, 0.1}), ShapeClass::Linear);   // tree, backbone 8 = 2 sqrt 16
  EXPECT_EQ(classify_shape({16, 15, 2, 7, 0.1}), ShapeClass::Globular); // tree, backbone 7 < 8
  EXPECT_EQ(classify_shape({6, 5, 2, 4, 0.1}), ShapeClass::Linear);     // tree, backbone 4 = 2/3 of 6
  EXPECT_EQ(classify_shape({6, 5, 0, 3, 0.1}), ShapeClass::Globular);   // tree, backbone 3 < 4
  EXPECT_EQ(classify_shape({9, 10, 0, 6, 0.1}), ShapeClass::Linear);    // 2 cycles / 9 grains: thin
  EXPECT_EQ(classify_shape({8, 9, 0, 8, 0.1}), ShapeClass::Globular);   // 2 cycles / 8 grains: not thin
  EXPECT_EQ(classify_shape({3, 2, 2, 3, 0.5}), ShapeClass::Linear);     // a bent chain of 3
  EXPECT_EQ(classify_shape({3, 3, 0, 2, 0.0}), ShapeClass::Globular);   // three grains in a triangle
  EXPECT_EQ(classify_shape({4, 4, 0, 3, 0.0}), ShapeClass::Globular);   // 2 x 2 square
  EXPECT_EQ(classify_shape({19, 18, 0, 11, 0.3, 1}), ShapeClass::Branched);  // one side branch
  EXPECT_EQ(classify_shape({19, 18, 0, 11, 0.3, 0}), ShapeClass::Linear);    // the same without it
  EXPECT_EQ(classify_shape({6, 7, 0, 4, kElongatedAsphericity}), ShapeClass::Linear);
  EXPECT_EQ(classify_shape({6, 7, 0, 4, kElongatedAsphericity - 1e-6}), ShapeClass::Globular);
  EXPECT_EQ(shape_class_name(ShapeClass::Branched), "branched");
}

// The shape laws of docs/analysis.md on hand-built clusters, one law each. Disks touch at
// centre distance 1 d exactly; grains meant apart are at least sqrt(2) d apart. Exact
// classes and counts, no tolerance.

// Unit vectors at angle a and the position k steps from (x, y) along it.
Grain along(double x, double y, double a, double k) { return disk(x + k * std::cos(a), y + k * std::sin(a), 2); }

// Law: a chain bent at every grain is still a chain. A zig-zag with 120-degree bends
// (grains i and i + 2 are sqrt(3) d apart, a tree) and a staircase with 90-degree bends (the
// "square arrangement" a gallery once showed) are linear with their whole length as
// backbone and no side branch.
TEST(AnalysisShapeLaws, ZigZagAndStaircaseChainsAreLinear) {
  std::vector<Grain> zig, stairs;
  for (int k = 0; k < 12; ++k) zig.push_back(disk(k * std::cos(kPi / 6), (k % 2) * 0.5));
  for (int k = 0; k < 10; ++k) stairs.push_back(disk((k + 1) / 2, k / 2));
  for (const auto& g : {zig, stairs}) {
    const Cluster c = only_cluster(state_of(g));
    EXPECT_EQ(c.n_contacts, static_cast<int>(g.size()) - 1);
    EXPECT_EQ(c.backbone_grains, static_cast<int>(g.size()));
    EXPECT_EQ(c.n_side_branches, 0);
    EXPECT_EQ(c.shape, ShapeClass::Linear) << g.size();
  }
}

// Law: three arms meeting (each of at least max(2, backbone / 6) grains) make a branched
// cluster, wherever single side grains sit. A Y of arms of 5 at 120 degrees, each with one side grain beside its 4th
// grain: every leaf-to-junction walk is then 1 grain long (no long arm), and the old rules
// called it linear (thin, backbone 11 >= 2 sqrt 19). The third arm leaves the backbone at
// the centre grain, reaching 5 hops from it: one side branch.
TEST(AnalysisShapeLaws, YWithSideGrainsNearItsTipsIsBranched) {
  std::vector<Grain> y{disk(0, 0)};
  for (double a : {kPi / 2, kPi / 2 + 2 * kPi / 3, kPi / 2 + 4 * kPi / 3}) {
    for (int k = 1; k <= 5; ++k) y.push_back(along(0, 0, a, k));
    const Grain p4 = along(0, 0, a, 4);
    y.push_back(along(p4.x_d, p4.y_d, a + kPi / 2, 1));
  }
  const Cluster c = only_cluster(state_of(y));
  EXPECT_EQ(c.members.size(), 19u);
  EXPECT_EQ(c.n_long_arms, 0);
  EXPECT_EQ(c.backbone_grains, 11);
  EXPECT_EQ(c.n_side_branches, 1);
  EXPECT_EQ(c.shape, ShapeClass::Branched);
}

// Law: an arm that ends in a closed triangle (no grain of degree 1 at its tip) is still an
// arm. A Y of arms of 4 whose tips each carry two grains forming a triangle with the tip.
TEST(AnalysisShapeLaws, YWhoseArmsEndInTrianglesIsBranched) {
  std::vector<Grain> y{disk(0, 0)};
  for (double a : {0.2, 0.2 + 2 * kPi / 3, 0.2 + 4 * kPi / 3}) {
    for (int k = 1; k <= 4; ++k) y.push_back(along(0, 0, a, k));
    const Grain tip = along(0, 0, a, 4);
    y.push_back(along(tip.x_d, tip.y_d, a + kPi / 6, 1));
    y.push_back(along(tip.x_d, tip.y_d, a - kPi / 6, 1));
  }
  const Cluster c = only_cluster(state_of(y));
  EXPECT_EQ(c.n_contacts, 12 + 3 * 3);  // the arms, then three triangles of 3 contacts
  EXPECT_EQ(c.n_long_arms, 0);
  EXPECT_EQ(c.n_side_branches, 1);
  EXPECT_EQ(c.shape, ShapeClass::Branched);
}

// Law: a comb is branched, every tooth of an arm's length (max(2, ceil(backbone / 6)))
// off the backbone is a side branch, and single side grains are none. A spine of 13 with
// teeth of 3 at x = 2, 4, .., 10: the backbone runs from the tip of the first tooth to the
// tip of the last (15 grains, arms of 3 or more), so the three middle teeth are the side
// branches (the spine's two ends of 2 grains are too short). The same spine with a single
// grain on each of its 13 grains (a "hairy" chain) is linear.
TEST(AnalysisShapeLaws, CombIsBranchedHairyChainIsLinear) {
  std::vector<Grain> comb = chain(13), hairy = chain(13);
  for (int x = 2; x <= 10; x += 2)
    for (int k = 1; k <= 3; ++k) comb.push_back(disk(x, k));
  for (int x = 0; x < 13; ++x) hairy.push_back(disk(x, x % 2 == 0 ? 1 : -1));
  const Cluster c = only_cluster(state_of(comb));
  EXPECT_EQ(c.backbone_grains, 15);
  EXPECT_EQ(min_arm_grains(c.backbone_grains), 3);
  EXPECT_EQ(c.n_side_branches, 3);
  EXPECT_EQ(c.n_long_arms, 5);  // the five teeth
  EXPECT_EQ(c.shape, ShapeClass::Branched);
  const Cluster h = only_cluster(state_of(hairy));
  EXPECT_EQ(h.n_branch_points, 11);  // the spine but its two ends: as many as the gallery's old "linear" pick
  EXPECT_EQ(h.n_side_branches, 0);
  EXPECT_EQ(h.shape, ShapeClass::Linear);
}

// Law: an arm is long against the chain it leaves (at least 1/6 of the backbone). A chain of
// 24 whose last grain forks into two arms of 2 (at +-60 degrees) is a chain with a forked
// end: backbone 26, arms of 5 or more, so neither fork arm counts, and it is linear. With
// fork arms of 5 (backbone 29, arms of 5) it is a Y: three long arms, branched.
TEST(AnalysisShapeLaws, ShortForkAtTheEndOfALongChainIsNoBranch) {
  for (int fork : {2, 5}) {
    std::vector<Grain> g = chain(24);
    for (double a : {kPi / 3, -kPi / 3})
      for (int k = 1; k <= fork; ++k) g.push_back(along(23, 0, a, k));
    const Cluster c = only_cluster(state_of(g));
    EXPECT_EQ(c.backbone_grains, 24 + fork);
    EXPECT_EQ(min_arm_grains(c.backbone_grains), 5);
    EXPECT_EQ(c.n_long_arms, fork == 2 ? 1 : 3);
    EXPECT_EQ(c.shape, fork == 2 ? ShapeClass::Linear : ShapeClass::Branched) << fork;
  }
  EXPECT_EQ(min_arm_grains(11), 2);  // ceil(11 / 6)
  EXPECT_EQ(min_arm_grains(12), 2);  // exactly 12 / 6
  EXPECT_EQ(min_arm_grains(13), 3);
  EXPECT_EQ(min_arm_grains(3), 2);   // never below 2
}

// Law: a compact patch is globular and has no side branch, however many grains of degree
// 3 or more it holds: every piece beside its backbone touches the backbone along its
// length. A hexagonal patch of 3 rings (37 disks).
TEST(AnalysisShapeLaws, CompactHexagonalPatchIsGlobularWithoutSideBranches) {
  const Cluster c = only_cluster(hex_patch(3));
  EXPECT_EQ(c.members.size(), 37u);
  EXPECT_EQ(c.n_side_branches, 0);
  EXPECT_EQ(c.n_long_arms, 0);
  EXPECT_EQ(c.shape, ShapeClass::Globular);
}

// Law: a ring is a closed chain, never branched: its far half touches the backbone at the
// backbone's two ends (a loop, not a branch). A ring of 20 disks is linear.
TEST(AnalysisShapeLaws, RingIsAClosedChainNotBranched) {
  const int n = 20;
  const double R = 0.5 / std::sin(kPi / n);
  std::vector<Grain> g;
  for (int i = 0; i < n; ++i) g.push_back(disk(R * std::cos(2 * kPi * i / n), R * std::sin(2 * kPi * i / n)));
  const Cluster c = only_cluster(state_of(g));
  EXPECT_EQ(c.backbone_grains, n / 2 + 1);
  EXPECT_EQ(c.n_side_branches, 0);
  EXPECT_EQ(c.shape, ShapeClass::Linear);
}

}  // namespace
