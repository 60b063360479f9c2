#include <gtest/gtest.h>

#include <cmath>

#include "analysis/analysis.hpp"
#include "analysis_states.hpp"
#include "core/error.hpp"

namespace {
using namespace mg;
using namespace mg::analysis;
using namespace mg::analysis::test;

// A small mixed state counted by hand (exact integers; means to 1e-15):
//   grain 0 type 1 at (0,0) touching type-2 grains 1 (1,0), 2 (-1,0), 3 (0,1): k = 3, 1, 1, 1
//   grain 4 type 1 alone at (5,5): k = 0
//   grains 5, 6 type 2 touching at (10,0), (11,0): k = 1, 1
// <k_1> = (3 + 0) / 2, <k_2> = 5 / 5, <k> = 8 / 7; 3 mixed and 1 same-type contact;
// clusters of sizes 4, 2, 1.
TEST(AnalysisDegree, SmallMixedStateMatchesHandCount) {
  const State s = state_of({disk(0, 0, 1), disk(1, 0, 2), disk(-1, 0, 2), disk(0, 1, 2), disk(5, 5, 1),
                            disk(10, 0, 2), disk(11, 0, 2)});
  const Analysis a = analyse(s);
  EXPECT_EQ(a.degree, (std::vector<int>{3, 1, 1, 1, 0, 1, 1}));
  EXPECT_NEAR(a.mean_degree_type1, 1.5, 1e-15);
  EXPECT_NEAR(a.mean_degree_type2, 1.0, 1e-15);
  EXPECT_NEAR(a.mean_degree, 8.0 / 7.0, 1e-15);
  EXPECT_EQ(a.mixed_contacts, 3);
  EXPECT_EQ(a.same_type_contacts, 1);
  EXPECT_NEAR(a.mean_strength, 2.0 * (1 - 3) / 7.0, 1e-15);  // per grain: -3 -1 -1 -1 0 +1 +1
  EXPECT_EQ(a.n_type1, 2);
  EXPECT_EQ(a.n_type2, 5);
  EXPECT_EQ(a.cluster_count, 3);
  EXPECT_EQ(a.largest_cluster, 4);
  EXPECT_EQ(a.size_histogram, (std::vector<int>{0, 1, 1, 0, 1}));
  EXPECT_EQ(a.cluster, (std::vector<int>{0, 0, 0, 0, 2, 1, 1}));
  EXPECT_EQ(a.clusters[0].members, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(a.clusters[0].n_type1, 1);
  EXPECT_EQ(a.clusters[0].n_type2, 3);
  EXPECT_EQ(a.clusters[1].n_type2, 2);
  EXPECT_NEAR(a.monomer_fraction, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(a.dimer_fraction, 1.0 / 3.0, 1e-15);
  for (int c = 0; c < a.cluster_count; ++c) EXPECT_EQ(a.clusters[c].id, c);
}

// A type with no grains has mean degree 0 (not NaN); an empty state gives all zeros.
TEST(AnalysisDegree, MissingTypeAndEmptyStateGiveZeros) {
  const Analysis a = analyse(state_of({disk(0, 0, 2), disk(1, 0, 2)}));
  EXPECT_EQ(a.mean_degree_type1, 0.0);
  EXPECT_EQ(a.mean_degree_type2, 1.0);
  const Analysis e = analyse(State{});
  EXPECT_EQ(e.cluster_count, 0);
  EXPECT_EQ(e.largest_cluster, 0);
  EXPECT_EQ(e.mean_degree, 0.0);
  EXPECT_EQ(e.monomer_fraction, 0.0);
  EXPECT_EQ(e.psi4, 0.0);
  EXPECT_TRUE(e.size_histogram.empty());
}

// Clusters of equal size are ordered by their smallest member: the dimer {0, 5} before {3, 4}.
TEST(AnalysisDegree, EqualSizeClustersAreOrderedBySmallestMember) {
  const State s = state_of({disk(0, 0), disk(20, 0), disk(40, 0), disk(10, 0), disk(11, 0), disk(1, 0)});
  const Analysis a = analyse(s);
  ASSERT_EQ(a.cluster_count, 4);
  EXPECT_EQ(a.clusters[0].members, (std::vector<int>{0, 5}));
  EXPECT_EQ(a.clusters[1].members, (std::vector<int>{3, 4}));
  EXPECT_EQ(a.clusters[2].members, (std::vector<int>{1}));
  EXPECT_EQ(a.clusters[3].members, (std::vector<int>{2}));
}

// A given contact graph (e.g. Box2D's) is used as is: grains far apart joined by an edge form
// one cluster; a graph for a different number of grains is an input error.
TEST(AnalysisDegree, GivenContactGraphIsUsedAsIsAndMustMatchGrainCount) {
  const State s = state_of({disk(0, 0, 1), disk(5, 0, 2), disk(10, 0, 1)});
  const Analysis a = analyse(s, graph_from_edges(3, {{0, 2}}));
  EXPECT_EQ(a.cluster_count, 2);
  EXPECT_EQ(a.same_type_contacts, 1);
  EXPECT_EQ(a.degree, (std::vector<int>{1, 0, 1}));
  EXPECT_THROW(analyse(s, graph_from_edges(4, {})), InputError);
}

// Triangles touch face to face at 2 r_in and a disk touches a face at r_in + 0.5 d. A
// triangle at angle pi has face normals at 0, 120 and 240 degrees: a second triangle on the
// +x face and a disk on the 120-degree face give 2 contacts; moved 0.04 d further out
// (beyond the 0.03 d tolerance) they give none.
TEST(AnalysisDegree, TriangleAndDiskContactsUseTheExactGap) {
  const double rin = geometry::kTriangleInradius_d, pi = units::kPi;
  for (double extra : {0.0, 0.04}) {
    const double rd = rin + 0.5 + extra;
    const State s = state_of({triangle(0, 0, pi, 1), triangle(2 * rin + extra, 0, 0, 2),
                              disk(rd * std::cos(2 * pi / 3), rd * std::sin(2 * pi / 3), 2)});
    const Analysis a = analyse(s);
    EXPECT_EQ(a.graph.edges.size(), extra == 0.0 ? 2u : 0u) << extra;
    EXPECT_EQ(a.mixed_contacts, extra == 0.0 ? 2 : 0) << extra;
  }
}

}  // namespace
