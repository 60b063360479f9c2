#include <gtest/gtest.h>

#include <set>

#include "core/error.hpp"
#include "run/config_hash.hpp"
#include "sweep/sweep_points.hpp"
#include "sweep/sweep_spec.hpp"
#include "sweep_support.hpp"

namespace {
using namespace mg;
using namespace mg::sweep;

std::vector<SweepPoint> points_of(const std::string& text) {
  return expand_points(parse_sweep(text, "test.toml", "."));
}

// The default axes are the paper's grid: 4 mixtures x 5 dipole ratios x 3 mix ratios x
// 50 seeds = 3000 runs, every folder name distinct, every resolved config distinct.
TEST(SweepPoints, DefaultAxesGiveThePapers3000DistinctRuns) {
  const auto pts = points_of("[sweep]\n");
  ASSERT_EQ(pts.size(), 3000u);
  std::set<std::string> names, hashes, groups;
  for (const auto& p : pts) {
    names.insert(p.name);
    hashes.insert(p.hash);
    groups.insert(p.group_hash);
  }
  EXPECT_EQ(names.size(), 3000u);
  EXPECT_EQ(hashes.size(), 3000u);
  EXPECT_EQ(groups.size(), 60u);  // the point without its seed
  EXPECT_EQ(pts.front().name, "DD_mu1_phi0.053_seed01");
  EXPECT_EQ(pts.front().config.n_type1(), 15);
  EXPECT_EQ(pts[59].name, "TD_mu5_phi1_seed01");  // seeds outermost: the grid once per seed
  EXPECT_EQ(pts[60].name, "DD_mu1_phi0.053_seed02");
}

// Axis values and inline keys reach the resolved config; extra axes name the folder.
TEST(SweepPoints, AxesAndInlineKeysReachTheResolvedConfig) {
  const auto pts = points_of(R"([sweep]
mixture = ["TD"]
dipole_ratio = [3]
mix_ratio = [0.333]
seeds = [7]
"physics.base_friction" = ["coulomb", "seed"]
propulsion.period_steps = [5]
[stop]
min_time_s = 2.5
)");
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[1].name, "TD_mu3_phi0.333_base_friction-seed_period_steps-5_seed07");
  EXPECT_EQ(pts[1].config.mixture, "TD");
  EXPECT_EQ(pts[1].config.dipole_ratio, 3.0);
  EXPECT_EQ(pts[1].config.seed, 7u);
  EXPECT_EQ(pts[1].config.base_friction, BaseFriction::Seed);
  EXPECT_EQ(pts[1].config.period_steps, 5);
  EXPECT_EQ(pts[1].config.min_time_s, 2.5);
  EXPECT_EQ(pts[1].hash, run::config_hash(pts[1].config));
}

// Sharding law: over I = 1..N the shards hold every point exactly once, for N = 1..7
// and a point count (12) that N does not always divide.
TEST(SweepShards, ShardsPartitionThePointsExactlyOnce) {
  const auto pts = points_of(test::kTinySweep);
  ASSERT_EQ(pts.size(), 12u);
  for (int n = 1; n <= 7; ++n) {
    std::vector<int> seen(pts.size(), 0);
    for (int i = 1; i <= n; ++i)
      for (const auto& p : select_shard(pts, parse_shard(std::to_string(i) + "/" + std::to_string(n)))) ++seen[p.index];
    for (std::size_t k = 0; k < pts.size(); ++k) EXPECT_EQ(seen[k], 1) << "point " << k << " with N = " << n;
  }
}

TEST(SweepShards, BadShardSpecsAreInputErrors) {
  for (const char* bad : {"3/2", "0/2", "1/0", "2", "a/b", "1/2x", "-1/3"})
    EXPECT_THROW(parse_shard(bad), InputError) << bad;
  try {
    parse_shard("3/2");
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--shard 3/2: I must be between 1 and N = 2 (got 3)");
  }
}

std::string error_of(const std::string& text) {
  try {
    points_of(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// Each bad sweep file gives one line naming file, line and key.
TEST(SweepSpecErrors, OneLineNamingFileLineAndKey) {
  EXPECT_EQ(error_of("[sweep]\ndipole_ratio = []\n"), "test.toml:2: sweep.dipole_ratio: empty axis (give at least one value)");
  EXPECT_EQ(error_of("[sweep]\nmixture = [\"DD\", \"XY\"]\n"),
            "test.toml:2: sweep.mixture: must be one of \"DD\", \"TT\", \"DT\", \"TD\" (got \"XY\")");
  EXPECT_EQ(error_of("[sweep]\nseeds = []\n"), "test.toml:2: sweep.seeds: empty axis (give a count or at least one seed)");
  EXPECT_EQ(error_of("[sweep]\nsteps = 3\n").substr(0, 31), "test.toml:2: sweep.steps: unkno");
  EXPECT_EQ(error_of("[sweep]\ndipole_ratio = [1, -2]\n"), "test.toml:2: scene.dipole_ratio: must be >= 0 and <= 100 (got -2)");
  EXPECT_EQ(error_of("[sweep]\n\"physics.bogus\" = [1]\n").substr(0, 41), "test.toml:2: physics.bogus: unknown key (");
  EXPECT_EQ(error_of("[sweep]\n[physics]\ndt_s = 1.0\n"), "test.toml:3: physics.dt_s: must be >= 1e-06 and <= 0.01 (got 1)");
  EXPECT_EQ(error_of("[sweep]\n[scene]\nmixture = \"DD\"\n"),
            "test.toml:3: scene.mixture: is an axis of the sweep; give its values in [sweep]");
  EXPECT_EQ(error_of("mixture = 1\n"), "test.toml: sweep: missing [sweep] table (it lists the axes)");
}

}  // namespace
