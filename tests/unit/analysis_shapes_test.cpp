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
  EXPECT_EQ(classify_shape({8, 9, 0, 5, 0.1}), ShapeClass::Globular);   // 2 cycles / 8 grains: not thin
  EXPECT_EQ(classify_shape({8, 9, 0, 6, 0.1}), ShapeClass::Linear);     // thick, 6 >= max(2/3 of 8, 2 sqrt 8)
  EXPECT_EQ(classify_shape({9, 12, 0, 6, 0.1}), ShapeClass::Linear);    // thick, 6 = 2/3 of 9 = 2 sqrt 9
  EXPECT_EQ(classify_shape({9, 12, 0, 5, 0.1}), ShapeClass::Globular);  // thick, 5 < 6
  EXPECT_EQ(classify_shape({17, 21, 0, 12, 0.6}), ShapeClass::Linear);  // thick, 12 >= 2/3 of 17
  EXPECT_EQ(classify_shape({17, 21, 0, 11, 0.6}), ShapeClass::Globular);  // thick, 11 < 11.33
  EXPECT_EQ(classify_shape({4, 5, 0, 3, 0.1}), ShapeClass::Globular);   // a rhombus: 3 < 2 sqrt 4
  EXPECT_EQ(classify_shape({3, 2, 2, 3, 0.5}), ShapeClass::Linear);     // a bent chain of 3
  EXPECT_EQ(classify_shape({3, 3, 0, 2, 0.0}), ShapeClass::Globular);   // three grains in a triangle
  EXPECT_EQ(classify_shape({4, 4, 0, 3, 0.0}), ShapeClass::Globular);   // 2 x 2 square
  EXPECT_EQ(classify_shape({19, 18, 0, 11, 0.3, 1}), ShapeClass::Branched);  // one side branch
  EXPECT_EQ(classify_shape({19, 18, 0, 11, 0.3, 0}), ShapeClass::Linear);    // the same without it
  EXPECT_EQ(classify_shape({6, 7, 0, 4, kElongatedAsphericity}), ShapeClass::Linear);
  EXPECT_EQ(classify_shape({6, 7, 0, 4, kElongatedAsphericity - 1e-6}), ShapeClass::Globular);
  // Compact: R_g at most 0.6 d sqrt(N) (a 19-grain patch whose backbone is short).
  const double rg_19 = kCompactMaxGyrationPerSqrtN * std::sqrt(19.0);
  EXPECT_EQ(classify_shape({19, 42, 0, 5, 0.0, 0, rg_19}), ShapeClass::Globular);
  EXPECT_EQ(classify_shape({19, 42, 0, 5, 0.0, 0, rg_19 + 1e-6}), ShapeClass::Linear);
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

// Law: a chain with a small compact lobe at each end is a chain (a thick cluster whose
// backbone holds at least 2/3 of its grains and more than 2 sqrt(N) is linear; so is a
// cluster with R_g above 0.6 d sqrt(N), no compact patch). The cluster a mu_1/mu_2 = 5
// default run ended with (analysis_states.hpp), which the rules before these called
// globular: 17 disks, 21 contacts (5 cycles: thick), backbone 12 >= max(2/3 x 17, 2 sqrt 17)
// = 11.3, asphericity 0.631 (under the elongation threshold), R_g 2.83 d > 0.6 d sqrt 17 =
// 2.47 d. Either rule alone makes it linear; without both it would still be globular.
TEST(AnalysisShapeLaws, LobedChainOfAMu5RunIsLinear) {
  const Cluster c = only_cluster(lobed_chain_of_a_mu5_run());
  EXPECT_EQ(c.members.size(), 17u);
  EXPECT_EQ(c.n_contacts, 21);
  EXPECT_EQ(c.backbone_grains, 12);
  EXPECT_EQ(c.n_side_branches, 0);
  EXPECT_LT(c.n_long_arms, kBranchedMinArms);
  EXPECT_NEAR(c.asphericity, 0.631, 5e-4);
  EXPECT_NEAR(c.radius_of_gyration_d, 2.83, 5e-3);
  EXPECT_EQ(c.shape, ShapeClass::Linear);
  ShapeFeatures f{17, 21, c.n_long_arms, 12, c.asphericity, 0, 0.0};
  EXPECT_EQ(classify_shape(f), ShapeClass::Linear);  // by its backbone alone
  f.backbone_grains = 11;
  f.radius_of_gyration_d = c.radius_of_gyration_d;
  EXPECT_EQ(classify_shape(f), ShapeClass::Linear);  // by its R_g alone
  f.radius_of_gyration_d = 0;
  EXPECT_EQ(classify_shape(f), ShapeClass::Globular);  // by neither: the old class
}

// A 7-disk hexagonal lobe whose nearest grain touches the chain end p, lying along u (a
// unit vector pointing away from the chain); a 3-grain triangular lobe: p, one grain
// beyond it along u and one touching both.
std::vector<Grain> hex_lobe(double px, double py, double ux, double uy) {
  const double cx = px + 2 * ux, cy = py + 2 * uy, a = std::atan2(uy, ux) + kPi;
  std::vector<Grain> g{disk(cx, cy, 2)};
  for (int k = 0; k < 6; ++k) g.push_back(along(cx, cy, a + k * kPi / 3, 1));
  return g;
}
std::vector<Grain> triangle_lobe(double px, double py, double ux, double uy) {
  const double a = std::atan2(uy, ux);
  return {along(px, py, a, 1), along(px, py, a + kPi / 3, 1)};
}
// A chain on a square lattice: `along_x` grains from the origin along +x, then `up` along
// +y, then `back` along -x.
std::vector<Grain> bent_chain(int along_x, int up, int back) {
  std::vector<Grain> g;
  for (int i = 0; i < along_x; ++i) g.push_back(disk(i, 0));
  for (int j = 1; j <= up; ++j) g.push_back(disk(along_x - 1, j));
  for (int i = 1; i <= back; ++i) g.push_back(disk(along_x - 1 - i, up));
  return g;
}
State joined(std::vector<Grain> a, const std::vector<Grain>& b, const std::vector<Grain>& c) {
  a.insert(a.end(), b.begin(), b.end());
  a.insert(a.end(), c.begin(), c.end());
  return state_of(a);
}

// Law: lobes of other sizes and longer chains are chains too, each new rule on its own
// (a thick cluster with backbone >= max(2/3 N, 2 sqrt N), or R_g > 0.6 d sqrt N, is linear).
// (a) A U of 9 (3 along, 4 up, 2 back) with a hexagonal lobe of 7 at one end and a
// triangle at the other: 18 grains, thick, backbone 13 >= 12, but bent (A 0.18) and
// compact enough (R_g 2.46 d <= 2.55 d): linear by its backbone alone. (b) An L of 8 (4
// along, 4 up) with a hexagonal lobe at each end: 22 grains, backbone 14 < 14.7, A 0.49,
// R_g 3.59 d > 2.81 d: linear by its R_g alone. (c) A longer U of 18 (7, 5, 6) with two
// hexagonal lobes: 32 grains, backbone 24 >= 21.3, R_g 4.07 d > 3.39 d: linear by both.
TEST(AnalysisShapeLaws, ChainsWithLobesOfOtherSizesAreLinear) {
  const auto bound = [](const Cluster& c) { return kCompactMaxGyrationPerSqrtN * std::sqrt(double(c.members.size())); };
  const auto thick = [](const Cluster& c) {
    return (c.n_contacts - double(c.members.size()) + 1) / double(c.members.size()) >= kThinMaxCyclesPerGrain;
  };
  // (a) the U's ends both point along -x, at (0, 0) and (0, 4).
  const Cluster a = only_cluster(joined(bent_chain(3, 4, 2), hex_lobe(0, 0, -1, 0), triangle_lobe(0, 4, -1, 0)));
  EXPECT_EQ(a.members.size(), 18u);
  EXPECT_TRUE(thick(a));
  EXPECT_EQ(a.backbone_grains, 13);
  EXPECT_LT(a.asphericity, kElongatedAsphericity);
  EXPECT_LE(a.radius_of_gyration_d, bound(a));
  EXPECT_EQ(a.shape, ShapeClass::Linear);
  // (b) the L's ends: (0, 0) pointing along -x, (3, 4) along +y.
  const Cluster b = only_cluster(joined(bent_chain(4, 4, 0), hex_lobe(0, 0, -1, 0), hex_lobe(3, 4, 0, 1)));
  EXPECT_EQ(b.members.size(), 22u);
  EXPECT_TRUE(thick(b));
  EXPECT_EQ(b.backbone_grains, 14);
  EXPECT_LT(b.backbone_grains, kChainBackboneFraction * 22);
  EXPECT_LT(b.asphericity, kElongatedAsphericity);
  EXPECT_GT(b.radius_of_gyration_d, bound(b));
  EXPECT_EQ(b.shape, ShapeClass::Linear);
  // (c) the U's ends at (0, 0) and (0, 5), both pointing along -x.
  const Cluster c = only_cluster(joined(bent_chain(7, 5, 6), hex_lobe(0, 0, -1, 0), hex_lobe(0, 5, -1, 0)));
  EXPECT_EQ(c.members.size(), 32u);
  EXPECT_TRUE(thick(c));
  EXPECT_EQ(c.backbone_grains, 24);
  EXPECT_GT(c.radius_of_gyration_d, bound(c));
  EXPECT_EQ(c.shape, ShapeClass::Linear);
  for (const Cluster* x : {&a, &b, &c}) EXPECT_EQ(x->n_side_branches, 0) << x->members.size();
}

// Law: compact patches stay globular under the lobed-chain rules: their backbone is short
// (at most 2 sqrt(N) - 1 grains, so never both 2/3 of N and more than 2 sqrt(N)) and their
// R_g at most about 0.41 d sqrt(N), under the 0.6 d sqrt(N) of a compact cluster. Hexagonal
// patches of 7, 19 and 37 disks; square patches 2 x 2 to 6 x 6 and 5 x 8 (40); three disks
// in a triangle and four in a rhombus, whose few grains nearly all lie on their backbone;
// rings of 8 and 11 (thin, as the known limits say).
TEST(AnalysisShapeLaws, CompactPatchesStayGlobular) {
  std::vector<std::pair<std::string, State>> patches;
  for (int r : {1, 2, 3}) patches.emplace_back("hex " + std::to_string(r), hex_patch(r));
  for (int n : {2, 3, 4, 5, 6}) patches.emplace_back("square " + std::to_string(n), square_patch(n, n));
  patches.emplace_back("5 x 8", square_patch(5, 8));
  const double h = std::sqrt(0.75);
  patches.emplace_back("triangle", state_of({disk(0, 0), disk(1, 0), disk(0.5, h)}));
  patches.emplace_back("rhombus", state_of({disk(0, 0), disk(1, 0), disk(0.5, h), disk(1.5, h)}));
  for (int n : {8, 11}) {
    const double R = 0.5 / std::sin(kPi / n);
    std::vector<Grain> g;
    for (int i = 0; i < n; ++i) g.push_back(disk(R * std::cos(2 * kPi * i / n), R * std::sin(2 * kPi * i / n)));
    patches.emplace_back("ring " + std::to_string(n), state_of(g));
  }
  for (const auto& [name, s] : patches) {
    const Cluster c = only_cluster(s);
    const double n = static_cast<double>(c.members.size());
    EXPECT_LE(c.radius_of_gyration_d, kCompactMaxGyrationPerSqrtN * std::sqrt(n)) << name;
    EXPECT_EQ(c.shape, ShapeClass::Globular) << name << ": " << c.members.size() << " grains, backbone "
                                             << c.backbone_grains << ", A " << c.asphericity;
  }
}

}  // namespace
