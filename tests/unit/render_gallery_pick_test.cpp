// Gallery picks look like their labels (render/page/gallery_pick.hpp, docs/rendering.md): every
// pick satisfies the criteria docs/analysis.md states for its class, a clear example wins
// over a larger cluster that is linear only by elongation (a two-grain ribbon), a Y whose
// arms carry side grains near their tips is the "branched" pick (the old rules called it
// linear), and a thin staircase is no "square arrangement". Exact picks, no tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "analysis/analysis.hpp"
#include "analysis_states.hpp"
#include "analysis/shape_class.hpp"
#include "core/units.hpp"
#include "render/page/gallery_pick.hpp"

namespace mg::render {
namespace {

using analysis::test::disk;

// Far apart in one state: a straight chain of 12, a ribbon two grains wide and 8 long (16
// grains, linear by its elongation), a 3 x 3 square patch, a staircase of 10 with two side
// grains (psi_4 = 1 but one grain thick), and a Y of arms of 5 with a side grain beside
// the 4th grain of each arm (19 grains; docs/analysis.md's side branch).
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
  s.grains.push_back(disk(20, 20));
  for (double a : {1.0, 1.0 + 2 * units::kPi / 3, 1.0 + 4 * units::kPi / 3}) {
    const double c = std::cos(a), n = std::sin(a);
    for (int k = 1; k <= 5; ++k) s.grains.push_back(disk(20 + k * c, 20 + k * n));
    s.grains.push_back(disk(20 + 4 * c - n, 20 + 4 * n + c));
  }
  return s;
}

TEST(RenderGalleryPick, EveryPickMeetsTheCriteriaOfItsLabel) {
  const State s = scene();
  const analysis::Analysis a = analysis::analyse(s);
  const auto picks = pick_gallery_clusters({{&s, &a, "test"}});
  std::set<std::string> categories;
  for (const GalleryPick& p : picks) {
    if (p.cluster < 0) {  // a category with no candidate says so
      EXPECT_EQ(p.detail, "none found in these states") << p.category;
      continue;
    }
    const analysis::Cluster& c = a.clusters[static_cast<std::size_t>(p.cluster)];
    const double n = static_cast<double>(c.members.size());
    categories.insert(p.category);
    if (p.category == "linear") {  // a chain: no branch, and most grains on its backbone
      EXPECT_EQ(c.shape, analysis::ShapeClass::Linear);
      EXPECT_LT(c.n_long_arms, analysis::kBranchedMinArms) << p.detail;
      EXPECT_EQ(c.n_side_branches, 0) << p.detail;
      EXPECT_GE(c.backbone_grains, analysis::kChainBackboneFraction * n - 1e-9) << p.detail;
      EXPECT_EQ(c.members.size(), 12u) << "the straight chain, not the larger ribbon: " << p.detail;
    } else if (p.category == "branched") {  // a third arm of two grains or more
      EXPECT_EQ(c.shape, analysis::ShapeClass::Branched);
      EXPECT_TRUE(c.n_long_arms >= analysis::kBranchedMinArms ||
                  c.n_side_branches >= analysis::kBranchedMinSideBranches)
          << p.detail;
      EXPECT_EQ(c.members.size(), 19u) << "the Y: " << p.detail;
    } else if (p.category == "globular") {  // compact: thick and not elongated
      EXPECT_EQ(c.shape, analysis::ShapeClass::Globular);
      EXPECT_TRUE(thick(c)) << p.detail;
      EXPECT_LT(c.asphericity, analysis::kElongatedAsphericity) << p.detail;
    } else if (p.category == "square arrangement" || p.category == "triangular arrangement") {
      const bool square = p.category == "square arrangement";
      EXPECT_EQ(c.shape, analysis::ShapeClass::Globular) << "a patch: " << p.detail;
      EXPECT_GE(c.members.size(), 6u);
      EXPECT_GE(c.n_branch_points, 2);
      EXPECT_TRUE(thick(c)) << p.detail;
      EXPECT_GE(square ? c.psi4 : c.psi6, 0.6);
      if (square) {
        EXPECT_EQ(c.members.size(), 9u) << "the 3 x 3 patch, not the staircase: " << p.detail;
      }
    }
  }
  EXPECT_EQ(categories, (std::set<std::string>{"linear", "branched", "globular", "square arrangement"}));
  // Every category has its entry, in the gallery's order, found or not.
  std::vector<std::string> order;
  for (const GalleryPick& p : picks) order.push_back(p.category);
  EXPECT_EQ(order, (std::vector<std::string>{"globular", "linear", "branched", "square arrangement",
                                             "triangular arrangement", "TD triangle"}));
}

// A globular pick is compact, now by the class itself (docs/analysis.md: a thick cluster
// with backbone >= max(2/3 N, 2 sqrt N), or R_g > 0.6 d sqrt N, is linear). The cluster of a
// mu_1/mu_2 = 5 default run that was shown as the gallery's "globular" example, a chain of
// 12 with a small lobe at each end (17 disks, R_g 2.83 d; analysis_states.hpp), beside a
// hexagonal patch of 19: the patch is the globular pick, and the lobed chain, classified
// linear with 12 of 17 grains on its backbone, is the linear one.
TEST(RenderGalleryPick, AChainWithALobeAtEachEndIsNoGlobularExample) {
  State s = analysis::test::lobed_chain_of_a_mu5_run();
  for (Grain g : analysis::test::hex_patch(2).grains) {
    g.x_d -= 15, g.y_d -= 15;
    s.grains.push_back(g);
  }
  const analysis::Analysis a = analysis::analyse(s);
  ASSERT_EQ(a.clusters.size(), 2u);
  const analysis::Cluster& chain = a.clusters[static_cast<std::size_t>(a.cluster[0])];
  const analysis::Cluster& patch = a.clusters[static_cast<std::size_t>(a.cluster[17])];
  ASSERT_EQ(chain.members.size(), 17u);
  ASSERT_EQ(patch.members.size(), 19u);
  EXPECT_EQ(chain.shape, analysis::ShapeClass::Linear);
  EXPECT_TRUE(thick(chain)) << "a lobe at each end";
  EXPECT_TRUE(clear_example(chain));
  EXPECT_TRUE(clear_example(patch));
  const auto picks = pick_gallery_clusters({{&s, &a, "test"}});
  ASSERT_EQ(picks[0].category, "globular");
  EXPECT_EQ(picks[0].cluster, patch.id) << picks[0].detail;
  ASSERT_EQ(picks[1].category, "linear");
  EXPECT_EQ(picks[1].cluster, chain.id) << picks[1].detail;
}

// The paper's TD structure: disks around a triangle, each touching it, none touching
// another disk. Three disks on three sides of a triangle are picked; with a fourth disk
// touching one of them the cluster is not, and the category says none was found.
TEST(RenderGalleryPick, TheTdTriangleHasNoTwoDisksTouching) {
  auto flower = [](bool extra) {
    State s;
    Grain t;
    t.shape = Shape::triangle(), t.type = 1, t.x_d = 0, t.y_d = 0, t.angle_rad = 0;
    s.grains.push_back(t);
    // The inradius of the unit-area triangle is 0.389 d: disks centred 0.389 + 0.5 d out
    // along the three side normals (at 60, 180 and 300 degrees for vertex 0 along +x).
    for (double deg : {60.0, 180.0, 300.0}) {
      const double a = deg * units::kPi / 180, r = 0.3888 + 0.5;
      Grain d = disk(r * std::cos(a), r * std::sin(a));
      d.type = 2;
      s.grains.push_back(d);
    }
    if (extra) {
      Grain d = disk(-0.8888 - 1.0, 0);  // touching the disk at 180 degrees
      d.type = 2;
      s.grains.push_back(d);
    }
    return s;
  };
  const State ok = flower(false), crowded = flower(true);
  const analysis::Analysis a = analysis::analyse(ok), b = analysis::analyse(crowded);
  ASSERT_EQ(a.clusters.size(), 1u) << "the three disks touch the triangle";
  auto td = [](const std::vector<GalleryPick>& picks) { return picks.back(); };
  const GalleryPick p = td(pick_gallery_clusters({{&ok, &a, "ok"}}));
  EXPECT_EQ(p.category, "TD triangle");
  EXPECT_EQ(p.cluster, 0);
  EXPECT_NE(p.detail.find("3 disks, none touching"), std::string::npos) << p.detail;
  ASSERT_EQ(b.clusters.size(), 1u);
  EXPECT_EQ(td(pick_gallery_clusters({{&crowded, &b, "crowded"}})).cluster, -1);
}

// The ribbon is linear to the classifier (aspect ratio above 3) but not a clear example
// (backbone 9 < 2/3 of 16); the chain is both.
TEST(RenderGalleryPick, TheRibbonIsClassifiedLinearButIsNoClearExample) {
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
