#include <gtest/gtest.h>

#include <cmath>

#include "analysis/analysis.hpp"
#include "analysis_states.hpp"

namespace {
using namespace mg;
using namespace mg::analysis;
using namespace mg::analysis::test;

// Square lattice of spacing 1 d, 6 x 6 disks: interior degree 4, edge 3, corner 2, so
// 2 * 6 * 5 = 60 contacts and <k> = 120 / 36; all bonds at multiples of 90 degrees give
// psi_4 = 1 (1e-12) and, by the lattice symmetry, psi_6 = 0 (1e-12).
TEST(AnalysisLattice, SquarePatchHasInteriorDegreeFourAndPsi4OneWithin1e12) {
  const State s = square_patch(6, 6);
  const Analysis a = analyse(s);
  EXPECT_EQ(a.graph.edges.size(), 60u);
  EXPECT_NEAR(a.mean_degree, 120.0 / 36.0, 1e-12);
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i) {
      const int expected = 4 - (i == 0 || i == 5) - (j == 0 || j == 5);
      EXPECT_EQ(a.degree[j * 6 + i], expected) << i << "," << j;
    }
  EXPECT_NEAR(a.psi4, 1.0, 1e-12);
  EXPECT_NEAR(a.psi6, 0.0, 1e-12);
  EXPECT_NEAR(a.psi4_local, 1.0, 1e-12);
  ASSERT_EQ(a.cluster_count, 1);
  EXPECT_NEAR(a.clusters[0].psi4, 1.0, 1e-12);
  EXPECT_EQ(a.clusters[0].max_degree, 4);
  EXPECT_EQ(a.clusters[0].n_branch_points, 16 + 16);  // 4 x 4 interior of degree 4, 16 edge grains of 3
}

// psi_n is a modulus: rotating the square patch by 0.4 rad leaves psi_4 = 1 (1e-12).
TEST(AnalysisLattice, RotatedSquarePatchKeepsPsi4OneWithin1e12) {
  const Analysis a = analyse(rotated(square_patch(5, 4), 0.4));
  EXPECT_EQ(a.graph.edges.size(), 5u * 3 + 4u * 4);
  EXPECT_NEAR(a.psi4, 1.0, 1e-12);
}

// Hexagonal patch of spacing 1 d with 3 rings (37 disks): interior degree 6, outer corners 3,
// other rim grains 4; 9 R^2 + 3 R = 90 contacts; psi_6 = 1 (1e-12) while psi_4 = 0 by the
// six-fold symmetry (1e-12): the two orders tell a triangular from a square arrangement.
TEST(AnalysisLattice, HexPatchHasInteriorDegreeSixAndPsi6OneWithin1e12) {
  const State s = hex_patch(3);
  ASSERT_EQ(s.grains.size(), 37u);
  const Analysis a = analyse(s);
  EXPECT_EQ(a.graph.edges.size(), 90u);
  int interior = 0, corners = 0;
  for (std::size_t i = 0; i < s.grains.size(); ++i) {
    const double r = std::hypot(s.grains[i].x_d, s.grains[i].y_d);
    if (r < 2.5) { EXPECT_EQ(a.degree[i], 6) << i; ++interior; }  // rings 0..2 lie within 2 d
    if (std::abs(r - 3.0) < 1e-9) { EXPECT_EQ(a.degree[i], 3) << i; ++corners; }
  }
  EXPECT_EQ(interior, 19);
  EXPECT_EQ(corners, 6);
  EXPECT_NEAR(a.psi6, 1.0, 1e-12);
  EXPECT_NEAR(a.psi6_local, 1.0, 1e-12);
  EXPECT_NEAR(a.psi4, 0.0, 1e-12);
  EXPECT_LT(a.psi4_local, 0.1);  // only rim grains have a four-fold component
  EXPECT_EQ(a.degree_histogram, (std::vector<int>{0, 0, 0, 6, 12, 0, 19}));
}

// Two square patches rotated against each other by 45 degrees: each keeps psi_4 = 1, but the
// coherent global psi_4 averages e^{i 4 theta} over both orientations and cancels (|1 - 1| / 2
// = 0 to 1e-12), while the local (orientation-blind) mean stays 1.
TEST(AnalysisLattice, GlobalPsi4CancelsAcrossMisorientedPatchesLocalDoesNot) {
  State a = square_patch(3, 3);
  State b = rotated(square_patch(3, 3), units::kPi / 4);
  for (Grain g : b.grains) { g.x_d += 20; a.grains.push_back(g); }
  const Analysis r = analyse(a);
  ASSERT_EQ(r.cluster_count, 2);
  EXPECT_NEAR(r.clusters[0].psi4, 1.0, 1e-12);
  EXPECT_NEAR(r.clusters[1].psi4, 1.0, 1e-12);
  EXPECT_NEAR(r.psi4, 0.0, 1e-12);
  EXPECT_NEAR(r.psi4_local, 1.0, 1e-12);
}

}  // namespace
