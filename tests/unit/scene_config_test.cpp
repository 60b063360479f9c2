// Scene configs: strict validation with one clear line, and an exact round trip.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/config.hpp"

using namespace mg;

namespace {
std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    parse_config(text, "scene.toml", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

// Each class of bad config names the file, the line, the key and what is allowed.
TEST(Config, EveryClassOfBadInputNamesFileLineKeyAndWhatIsAllowed) {
  EXPECT_EQ(error_of("[scene]\nmixtur = \"DD\"\n"),
            "scene.toml:2: scene.mixtur: unknown key (allowed in [scene]: mixture, n_grains, mix_ratio, "
            "dipole_ratio, dipole_type2, packing_fraction, seed, arena_sides, arena_diameter_d, placement, settle_steps)");
  EXPECT_EQ(error_of("[scene]\nn_grains = \"many\"\n"), "scene.toml:2: scene.n_grains: must be an integer (got \"many\")");
  EXPECT_EQ(error_of("[physics]\n\ndt_s = -1.0\n"), "scene.toml:3: physics.dt_s: must be >= 1e-06 and <= 0.01 (got -1)");
  EXPECT_EQ(error_of("[scene]\nmixture = \"DX\"\n"),
            "scene.toml:2: scene.mixture: must be one of \"DD\", \"TT\", \"DT\", \"TD\" (got \"DX\")");
  EXPECT_EQ(error_of("[physics]\nbase_friction = \"viscous\"\n"),
            "scene.toml:2: physics.base_friction: must be one of \"coulomb\", \"seed\", \"none\" (got \"viscous\")");
  EXPECT_EQ(error_of("[sceen]\nseed = 1\n").rfind("scene.toml:1: sceen: unknown section", 0), 0u);
  EXPECT_EQ(error_of("[scene\n").rfind("scene.toml:1: ", 0), 0u);  // TOML syntax
  EXPECT_EQ(error_of("[[grains]]\ntype = 3\n"), "scene.toml:2: grains[0].type: must be 1 or 2 (got 3)");
  EXPECT_EQ(error_of("[[grains]]\nx_d = 1.0\n"), "scene.toml:1: grains[0].type: missing (1 or 2)");
  EXPECT_EQ(error_of("[stop]\nt_max_s = 10.0\nmin_time_s = 20.0\n"),
            "scene.toml: stop.min_time_s: must not exceed stop.t_max_s (20.0 > 10.0)");
  EXPECT_EQ(error_of("", {"physics.dt_s=0"}), "--set physics.dt_s: physics.dt_s: must be >= 1e-06 and <= 0.01 (got 0)");
  EXPECT_EQ(error_of("", {"dt_s=0.1"}), "--set dt_s=0.1: key must be section.name, e.g. physics.dt_s");
  EXPECT_EQ(error_of("", {"physics.dt"}), "--set physics.dt: expected key=value, e.g. --set physics.dt_s=0.002");
}

// --set overrides a key; a bare word is taken as a string.
TEST(Config, SetOverridesKeysAndBareWordsAreStrings) {
  const SceneConfig c = parse_config("[scene]\nmixture = \"DD\"\n", "x", {"scene.mixture=TT", "physics.dt_s=0.002"});
  EXPECT_EQ(c.mixture, "TT");
  EXPECT_EQ(c.dt_s, 0.002);
}

// The resolved config written by to_toml reads back to an identical config (bit for bit),
// including explicit grains.
TEST(Config, ResolvedTomlRoundTripsExactly) {
  SceneConfig c = default_config({"scene.dipole_ratio=3.3", "physics.base_friction=seed"});
  c.grains.push_back({2, 0.1, -0.3, 1.0 / 3.0, 0.5, 0, 0.25});
  const std::string text = to_toml(c);
  const SceneConfig back = parse_config(text, "resolved");
  EXPECT_EQ(to_toml(back), text);
  EXPECT_EQ(back.dipole_ratio, 3.3);
  EXPECT_EQ(back.grains[0].angle_rad, 1.0 / 3.0);
  EXPECT_EQ(back.base_friction, BaseFriction::Seed);
}

// N_1 = round(N r / (1 + r)): 0.053 -> 15 of 300, 0.333 -> 75, 1 -> 150.
TEST(Config, TypeCountsFromMixRatio) {
  SceneConfig c;
  c.mix_ratio = 0.053;
  EXPECT_EQ(c.n_type1(), 15);
  c.mix_ratio = 0.333;
  EXPECT_EQ(c.n_type1(), 75);
  c.mix_ratio = 1.0;
  EXPECT_EQ(c.n_type1(), 150);
}
