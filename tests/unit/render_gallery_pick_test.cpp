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

// A globular pick is compact. The failing cluster of a mu_1/mu_2 = 5 default run (seed 1),
// 17 grains: a chain with a small lobe at each end, 21 contacts (thick: 5 cycles), A = 0.631
// (under 0.64), backbone 12 of 17, R_g = 2.83 d: classified globular, and shown as the
// gallery's "globular" example. With 12 of 17 grains on one path and R_g above 0.6 d sqrt(17)
// = 2.47 d it is no clear example; a hexagonal patch of 19 (R_g 1.58 d, backbone 5) is.
TEST(RenderGalleryPick, AChainWithALobeAtEachEndIsNoGlobularExample) {
  analysis::Cluster dumbbell;
  dumbbell.shape = analysis::ShapeClass::Globular;
  dumbbell.members.resize(17);
  dumbbell.n_contacts = 21;
  dumbbell.asphericity = 0.631;
  dumbbell.backbone_grains = 12;
  dumbbell.radius_of_gyration_d = 2.83;
  EXPECT_TRUE(thick(dumbbell));
  EXPECT_FALSE(clear_example(dumbbell));
  analysis::Cluster patch;  // 1 + 6 + 12 disks in hexagonal order
  patch.shape = analysis::ShapeClass::Globular;
  patch.members.resize(19);
  patch.n_contacts = 42;
  patch.asphericity = 0.0;
  patch.backbone_grains = 5;
  patch.radius_of_gyration_d = 1.58;
  EXPECT_TRUE(clear_example(patch));
  dumbbell.backbone_grains = 10;  // off the backbone rule, still not compact
  EXPECT_FALSE(clear_example(dumbbell));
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
