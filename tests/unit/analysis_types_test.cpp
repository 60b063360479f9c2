// Per-type figures of the analysis (docs/analysis.md "Degrees and contacts"): <k_t> for every
// type and the type-by-type contact matrix, on a hand-made state whose contacts are known.
#include <gtest/gtest.h>

#include "analysis/analysis.hpp"
#include "analysis/analysis_json.hpp"

using namespace mg;

namespace {
Grain at(int type, const Shape& shape, double x, double y) {
  Grain g;
  g.type = type, g.shape = shape, g.x_d = x, g.y_d = y;
  return g;
}
}  // namespace

// A row of five touching grains, types 1 3 3 2 1 (a square among them), and an isolated
// type-2 disk: degrees 1 2 2 2 1 0; <k_1> = 1, <k_2> = 1, <k_3> = 2; contacts 1-3, 3-3, 3-2,
// 2-1: matrix [[0,1,1],[1,0,1],[1,1,1]].
TEST(AnalysisTypes, MeanDegreePerTypeAndContactMatrix) {
  State s;
  s.arena = Arena{40, 30};
  const Shape sq = Shape::regular_circumradius(4, std::sqrt(0.5));  // side 1, turned so a face looks along x
  s.grains = {at(1, Shape::disk(), 0, 0), at(3, Shape::disk(), 1, 0), at(3, sq, 2, 0),
              at(2, Shape::disk(), 3, 0), at(1, Shape::disk(), 4, 0), at(2, Shape::disk(), 10, 10)};
  s.grains[2].angle_rad = units::kPi / 4;
  const analysis::Analysis a = analysis::analyse(s);
  ASSERT_EQ(a.graph.edges.size(), 4u);
  ASSERT_EQ(a.mean_degree_by_type.size(), 3u);
  EXPECT_EQ(a.n_by_type, (std::vector<int>{2, 2, 2}));
  EXPECT_DOUBLE_EQ(a.mean_degree_by_type[0], 1.0);
  EXPECT_DOUBLE_EQ(a.mean_degree_by_type[1], 1.0);
  EXPECT_DOUBLE_EQ(a.mean_degree_by_type[2], 2.0);
  EXPECT_EQ(a.mean_degree_by_type[0], a.mean_degree_type1);
  EXPECT_EQ(a.contact_matrix, (std::vector<std::vector<int>>{{0, 1, 1}, {1, 0, 1}, {1, 1, 1}}));
  EXPECT_EQ(a.same_type_contacts, 1);
  EXPECT_EQ(a.mixed_contacts, 3);
  EXPECT_EQ(a.clusters[0].n_by_type, (std::vector<int>{2, 1, 2}));
  const auto j = analysis::to_json(a);
  EXPECT_EQ(j.at("contact_matrix")[2][2], 1);
  EXPECT_EQ(j.at("mean_degree_by_type").size(), 3u);
}

// The paper's scenes always give two entries, even when one type is absent.
TEST(AnalysisTypes, PaperStatesHaveTwoTypes) {
  State s;
  s.arena = Arena{40, 30};
  s.grains = {at(1, Shape::disk(), 0, 0), at(1, Shape::disk(), 1, 0)};
  const analysis::Analysis a = analysis::analyse(s);
  EXPECT_EQ(a.n_by_type, (std::vector<int>{2, 0}));
  EXPECT_EQ(a.contact_matrix, (std::vector<std::vector<int>>{{1, 0}, {0, 0}}));
}
