// Gallery picks look like their labels (render/gallery_pick.hpp, docs/rendering.md): every
// pick satisfies the criteria docs/analysis.md states for its class, and a clear example
// wins over a larger cluster that only passes the classifier's 2 sqrt(N) allowance (a comb)
// or over a thin zig-zag for "square arrangement". Exact picks, no tolerance.
#include <gtest/gtest.h>

#include "analysis/analysis.hpp"
#include "analysis_states.hpp"
#include "analysis/shape_class.hpp"
#include "render/gallery_pick.hpp"

namespace mg::render {
namespace {

using analysis::test::disk;

// Far apart in one state: a straight chain of 12, a comb (a chain of 8 with a tooth on
// each grain: 16 grains, backbone 10), a 3 x 3 square patch, a zig-zag of 10 with two
// side grains.
State scene() {
  State s;
  for (int k = 0; k < 12; ++k) s.grains.push_back(disk(-20 + k, -20));
  for (int k = 0; k < 8; ++k) {
    s.grains.push_back(disk(-20 + k, 0));
    s.grains.push_back(disk(-20 + k, 1));
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s.grains.push_back(disk(10 + i, 10 + j));
  for (int k = 0; k < 10; ++k) s.grains.push_back(disk(10 + (k + 1) / 2, -20 + k / 2));
  s.grains.push_back(disk(9, -20));
  s.grains.push_back(disk(16, -16));
  return s;
}

TEST(RenderGalleryPick, EveryPickMeetsTheCriteriaOfItsLabel) {
  const State s = scene();
  const analysis::Analysis a = analysis::analyse(s);
  const auto picks = pick_gallery_clusters({{&s, &a, "test"}});
  ASSERT_FALSE(picks.empty());
  for (const GalleryPick& p : picks) {
    const analysis::Cluster& c = a.clusters[static_cast<std::size_t>(p.cluster)];
    const double n = static_cast<double>(c.members.size());
    if (p.category == "linear") {
      EXPECT_EQ(c.shape, analysis::ShapeClass::Linear);
      EXPECT_GE(c.backbone_grains, analysis::kChainBackboneFraction * n - 1e-9) << p.detail;
      EXPECT_EQ(c.members.size(), 12u) << "the straight chain, not the larger comb: " << p.detail;
    } else if (p.category == "globular") {
      EXPECT_EQ(c.shape, analysis::ShapeClass::Globular);
      EXPECT_TRUE(thick(c)) << p.detail;
    } else if (p.category == "square arrangement") {
      EXPECT_TRUE(thick(c)) << p.detail;
      EXPECT_GE(c.psi4, 0.6);
      EXPECT_EQ(c.members.size(), 9u) << "the 3 x 3 patch: " << p.detail;
    }
  }
}

// The comb is linear to the classifier (thin, backbone 10 >= 2 sqrt(16)) but not a clear
// example; the chain is both.
TEST(RenderGalleryPick, TheCombIsClassifiedLinearButIsNoClearExample) {
  const State s = scene();
  const analysis::Analysis a = analysis::analyse(s);
  const analysis::Cluster& chain = a.clusters[static_cast<std::size_t>(a.cluster[0])];
  const analysis::Cluster& comb = a.clusters[static_cast<std::size_t>(a.cluster[12])];
  ASSERT_EQ(comb.members.size(), 16u);
  EXPECT_EQ(comb.shape, analysis::ShapeClass::Linear);
  EXPECT_FALSE(clear_example(comb));
  EXPECT_TRUE(clear_example(chain));
}

}  // namespace
}  // namespace mg::render
