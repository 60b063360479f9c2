// [[types]] in scene configs (scene/grain_types.hpp, docs/model.md "Grain types"): each key
// read, the counts and N resolved, the paper's keys as two types, the resolved TOML read back
// to an equal config, and the bad inputs named by type and key.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "scene/config.hpp"
#include "scene/placement.hpp"

using namespace mg;

namespace {
const char* kSquaresAndDisks = R"(
[scene]
n_grains = 200
[[types]]
name = "squares"
fraction = 0.25
shape = "square"
moment = 2
propulsion = "backward"
friction = 0.3
[[types]]
name = "disks"
fraction = 0.75
shape = "disk"
diameter_d = 1.2
moment = -1
density_kgpm2 = 2
)";

std::string error_of(const std::string& text) {
  try {
    parse_config(text, "scene.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

// The paper's keys resolve to two types: shapes from the mixture, N_1 = round(N r/(1+r)),
// moments +mu_1/mu_2 and -dipole_type2, grain friction and restitution for both.
TEST(GrainTypes, PapersKeysAreTwoTypes) {
  const SceneConfig c = parse_config("[scene]\nmixture = \"DT\"\nmix_ratio = 0.333\ndipole_ratio = 3\n"
                                     "[propulsion]\nreverse_type2 = true\n",
                                     "x");
  const auto t = c.grain_types();
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].count, 75);
  EXPECT_EQ(t[1].count, 225);
  EXPECT_EQ(t[0].shape, Shape::disk());
  EXPECT_EQ(t[1].shape, Shape::triangle());
  EXPECT_EQ(t[0].moment, 3.0);
  EXPECT_EQ(t[1].moment, -1.0);
  EXPECT_EQ(t[0].propulsion, Propulsion::Forward);
  EXPECT_EQ(t[1].propulsion, Propulsion::Backward);
  EXPECT_EQ(t[0].friction, 0.5);
}

// Each key of a [[types]] table; fractions share N by largest remainders; friction and
// restitution default to physics.grain_friction and grain_restitution.
TEST(GrainTypes, TypesTablesAreRead) {
  const SceneConfig c = parse_config(kSquaresAndDisks, "x");
  const auto t = c.grain_types();
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].name, "squares");
  EXPECT_EQ(t[0].count, 50);
  EXPECT_EQ(t[1].count, 150);
  EXPECT_EQ(t[0].shape.sides(), 4);
  EXPECT_NEAR(t[0].shape.area_d2(), units::kPi / 4, 1e-15);
  EXPECT_EQ(t[1].shape.circumradius_d(), 0.6);
  EXPECT_EQ(t[0].propulsion, Propulsion::Backward);
  EXPECT_EQ(t[0].friction, 0.3);
  EXPECT_EQ(t[1].friction, 0.5);
  EXPECT_EQ(t[1].restitution, 0.1);
  EXPECT_EQ(t[1].density_kgpm2, 2.0);
  EXPECT_EQ(t[1].moment, -1.0);
  EXPECT_EQ(c.total_grains(), 200);
  EXPECT_EQ(c.signed_dipole_of_type(1), 2.0);
  EXPECT_TRUE(c.has_dipoles());
  // phi = sum N_i a_i / A.
  const double a = 50 * units::kPi / 4 + 150 * units::kPi / 4 * 1.44;
  EXPECT_NEAR(c.packing_fraction(), a / c.arena().area_d2(), 1e-12);
}

// The resolved TOML reads back to an equal config, and writes the same text again.
TEST(GrainTypes, ResolvedTomlRoundTrips) {
  for (const std::string& text :
       {std::string(kSquaresAndDisks),
        std::string("[scene]\npacking_fraction = 0.2\n[[types]]\nfraction = 0.5\nsides = 6\ncircumradius_d = 0.7\n"
                    "[[types]]\nfraction = 0.5\nvertices = [[0, 0], [1, 0], [1, 0.5], [0, 0.5]]\n"),
        std::string("[[types]]\ncount = 3\nvertices = [[0, 0], [1, 0], [0, 1]]\ndiameter_d = 1\n[[types]]\ncount = 4\n"
                    "propulsion = \"off\"\n"),
        std::string("[[types]]\nshape = \"hexagon\"\n[[types]]\nshape = \"disk\"\n[[grains]]\ntype = 2\nx_d = 0\ny_d = 0\n"
                    "[[grains]]\ntype = 1\nx_d = 3\ny_d = 0\n"),
        std::string("[scene]\npacking_fraction = 0.3\nmixture = \"TD\"\n")}) {
    const SceneConfig c = parse_config(text, "x");
    const std::string once = to_toml(c);
    const SceneConfig back = parse_config(once, "resolved");
    EXPECT_TRUE(back == c) << once;
    EXPECT_EQ(to_toml(back), once);
  }
}

// A config without [[types]] writes no new key: the same text (and run hash) as before.
TEST(GrainTypes, PaperConfigsWriteNoNewKeys) {
  const std::string text = to_toml(default_config());
  EXPECT_EQ(text.find("types"), std::string::npos);
  EXPECT_EQ(text.find("packing_fraction"), std::string::npos);
  EXPECT_NE(text.find("mixture = \"DD\""), std::string::npos);
}

// N follows from phi: N = round(phi A / sum f_i a_i); with the paper's keys a = pi/4.
TEST(GrainTypes, PackingFractionGivesN) {
  const SceneConfig paper = parse_config("[scene]\npacking_fraction = 0.1488\n", "x");
  EXPECT_EQ(paper.total_grains(), 300);
  const SceneConfig big = parse_config(
      "[scene]\npacking_fraction = 0.2\n[[types]]\nfraction = 0.5\n[[types]]\nfraction = 0.5\ndiameter_d = 2\n", "x");
  const double mean_area = 0.5 * units::kPi / 4 + 0.5 * units::kPi;
  EXPECT_EQ(big.total_grains(), static_cast<int>(std::round(0.2 * big.arena().area_d2() / mean_area)));
  EXPECT_NEAR(big.packing_fraction(), 0.2, 0.002);
}

// Counts of types sharing N by fractions add up to N (largest remainder, ties to the earlier).
TEST(GrainTypes, FractionsShareNExactly) {
  const SceneConfig c = parse_config(
      "[scene]\nn_grains = 100\n[[types]]\nfraction = 0.3333333333333333\n[[types]]\nfraction = 0.3333333333333333\n"
      "[[types]]\nfraction = 0.3333333333333334\n",
      "x");
  const auto t = c.grain_types();
  EXPECT_EQ(t[0].count + t[1].count + t[2].count, 100);
  EXPECT_EQ(t[0].count, 33);
  EXPECT_EQ(t[2].count, 34);  // 33.33...34 has the largest remainder
}

// Placement with mixed sizes: every pair's bounding circles clear by the placement gap, each
// grain with its type's shape, in type order.
TEST(GrainTypes, CleanPlacementWithMixedSizes) {
  const SceneConfig c = parse_config(kSquaresAndDisks, "x");
  const State s = initial_state(c);
  ASSERT_EQ(s.grains.size(), 200u);
  for (std::size_t i = 0; i < s.grains.size(); ++i) {
    EXPECT_EQ(s.grains[i].type, i < 50 ? 1 : 2);
    EXPECT_EQ(s.grains[i].shape.sides(), i < 50 ? 4 : 0);
    EXPECT_EQ(s.grains[i].density_kgpm2, i < 50 ? 1.0 : 2.0);
    for (std::size_t j = 0; j < i; ++j) {
      const double gap = std::hypot(s.grains[i].x_d - s.grains[j].x_d, s.grains[i].y_d - s.grains[j].y_d) -
                         s.grains[i].shape.circumradius_d() - s.grains[j].shape.circumradius_d();
      EXPECT_GE(gap, kPlacementGap_d - 1e-12);
    }
  }
}

// Bad inputs, each one line naming the type and the key.
TEST(GrainTypes, BadInputsNameTheTypeAndKey) {
  const std::string two = "[[types]]\ncount = 5\n[[types]]\ncount = 5\n";
  EXPECT_NE(error_of("[[types]]\ncount = 5\nsides = 9\n").find("types[0].sides: must be >= 3 and <= 8 (got 9)"),
            std::string::npos);
  EXPECT_NE(error_of("[[types]]\ncount = 0\n").find("types[0].count: must be >= 1"), std::string::npos);
  EXPECT_NE(error_of("[[types]]\ncount = 5\ndiameter_d = 0\n").find("types[0].diameter_d: must be > 0"), std::string::npos);
  EXPECT_NE(error_of("[[types]]\ncount = 5\nvertices = [[0, 0], [0, 1], [1, 0]]\n").find("types[0].vertices: are clockwise"),
            std::string::npos);
  EXPECT_NE(error_of("[[types]]\ncount = 5\nvertices = [[0, 0], [2, 0], [0.5, 0.5], [0, 2]]\n")
                .find("types[0].vertices: are not convex"),
            std::string::npos);
  EXPECT_NE(error_of("[[types]]\ncount = 5\nvertices = [[0, 0], [1, 0], [1, 0], [0, 1]]\n").find("same point"),
            std::string::npos);
  EXPECT_NE(error_of("[[types]]\ncount = 5\nvertices = [[0,0],[1,0],[2,0.1],[3,0.3],[4,0.6],[5,1],[5,2],[4,3],[0,3]]\n")
                .find("types[0].vertices: must list 3 to 8 vertices"),
            std::string::npos);
  EXPECT_NE(error_of("[[types]]\ncount = 5000\ndiameter_d = 5\n").find("cover"), std::string::npos);
  EXPECT_NE(error_of("[[types]]\ncount = 5\ndiameter_d = 50\n").find("types[0].diameter_d: a grain of circumradius"),
            std::string::npos);
  std::string nine;
  for (int i = 0; i < 9; ++i) nine += "[[types]]\ncount = 1\n";
  EXPECT_NE(error_of(nine).find("types: lists 9 types; at most 8"), std::string::npos);
  EXPECT_NE(error_of("[scene]\nmixture = \"TT\"\n" + two).find("scene.mixture: has no meaning beside [[types]]"),
            std::string::npos);
  EXPECT_NE(error_of("[[types]]\ncount = 5\nshape = \"disk\"\nsides = 4\n").find("types[0].sides: conflicts with types[0].shape"),
            std::string::npos);
  EXPECT_NE(error_of("[[types]]\nfraction = 0.5\n[[types]]\ncount = 3\n").find("types[0].fraction: mixes"),
            std::string::npos);
  EXPECT_NE(error_of("[[types]]\nfraction = 0.5\n[[types]]\nfraction = 0.4\n").find("add up to 0.9"), std::string::npos);
  EXPECT_NE(error_of("[[types]]\n[[types]]\n[[grains]]\ntype = 3\nx_d = 0\ny_d = 0\n").find("grains[0].type: must be >= 1 and <= 2"),
            std::string::npos);
  // Every message names its line.
  EXPECT_NE(error_of("[[types]]\ncount = 5\nsides = 9\n").find("scene.toml:3:"), std::string::npos);
}
