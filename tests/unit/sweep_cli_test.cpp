#include <gtest/gtest.h>

#include <set>

#include "sweep/csv_table.hpp"
#include "sweep_support.hpp"

namespace {
using namespace mg::sweep;
namespace fs = std::filesystem;

struct BadCase {
  const char* name;
  const char* text;
  std::vector<std::string> args;
  const char* message;  // the one stderr line, after "magrains: "
};

// Bad sweep files and flags: exit status 2 and exactly one stderr line naming the file,
// line and key (or the flag), with no run started.
TEST(SweepCli, BadSweepFilesGiveOneClearLineAndExit2) {
  const fs::path dir = test::fresh_dir("sweep-cli-bad");
  const BadCase cases[] = {
      {"empty", "[sweep]\nmixture = [\"DD\"]\ndipole_ratio = []\n", {}, ":3: sweep.dipole_ratio: empty axis (give at least one value)"},
      {"mixture", "[sweep]\nmixture = [\"DD\", \"DX\"]\n", {}, ":2: sweep.mixture: must be one of \"DD\", \"TT\", \"DT\", \"TD\" (got \"DX\")"},
      {"key", "[sweep]\nseeds = 2\n\"physics.frobnicate\" = [1, 2]\n", {}, ":3: physics.frobnicate: unknown key (allowed in [physics]: "},
      {"shard", test::kTinySweep, {"--shard", "3/2"}, "--shard 3/2: I must be between 1 and N = 2 (got 3)"},
      {"jobs", test::kTinySweep, {"--jobs", "0"}, "--jobs: Value 0 not in range 1 to 1024"},
  };
  for (const BadCase& c : cases) {
    const fs::path file = dir / (std::string(c.name) + ".toml");
    test::write_text(file, c.text);
    std::vector<std::string> args = {"sweep", file.string(), "--out", (dir / "out").string()};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto e = test::run_binary(args);
    EXPECT_EQ(e.status, 2) << c.name << ": " << e.err;
    EXPECT_EQ(test::count_lines(e.err), 1) << c.name << ": " << e.err;
    EXPECT_NE(e.err.find(c.message), std::string::npos) << c.name << ": " << e.err;
    if (c.args.empty()) {
      EXPECT_EQ(e.err.rfind("magrains: " + file.string() + ":", 0), 0u) << e.err;
    }
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

// Two shards into two folders, merged by `collect`, give every run once: the same runs
// as the unsharded sweep, with identical <k_1> per run (runs are deterministic).
TEST(SweepCli, ShardsMergedByCollectEqualTheWholeSweep) {
  const fs::path dir = test::fresh_dir("sweep-cli-shards");
  const fs::path file = dir / "tiny.toml";
  test::write_text(file, test::kTinySweep);
  for (const char* s : {"1/2", "2/2"}) {
    const std::string out = (dir / (std::string("shard") + s[0])).string();
    const auto e = test::run_binary({"sweep", file.string(), "-j", "2", "--shard", s, "--out", out});
    ASSERT_EQ(e.status, 0) << e.err;
  }
  auto e = test::run_binary(
      {"collect", (dir / "shard1").string(), (dir / "shard2").string(), "--out", (dir / "merged").string()});
  ASSERT_EQ(e.status, 0) << e.err;
  e = test::run_binary({"sweep", file.string(), "-j", "2", "--out", (dir / "whole").string()});
  ASSERT_EQ(e.status, 0) << e.err;
  const CsvTable merged = load_csv((dir / "merged" / "results.csv").string());
  const CsvTable whole = load_csv((dir / "whole" / "results.csv").string());
  ASSERT_EQ(merged.rows.size(), 12u);
  ASSERT_EQ(whole.rows.size(), 12u);
  std::set<std::string> names;
  for (std::size_t r = 0; r < 12; ++r) {
    EXPECT_EQ(merged.rows[r][merged.column("run")], whole.rows[r][whole.column("run")]);
    EXPECT_EQ(merged.rows[r][merged.column("k1_mean")], whole.rows[r][whole.column("k1_mean")]);
    names.insert(merged.rows[r][merged.column("run")]);
  }
  EXPECT_EQ(names.size(), 12u);
  const CsvTable agg = load_csv((dir / "merged" / "aggregate.csv").string());
  ASSERT_EQ(agg.rows.size(), 4u);  // 2 mixtures x 2 dipole ratios
  for (std::size_t r = 0; r < 4; ++r) EXPECT_EQ(agg.number(r, agg.column("n")), 3);
  // The series over seeds: every run kept its series.csv (named with its hash in the
  // manifest, summary.json), and the merged shards give the whole sweep's table byte for byte.
  for (std::size_t r = 0; r < 12; ++r) {
    const fs::path run = dir / "whole" / whole.rows[r][whole.column("run")];
    EXPECT_NE(test::read_text(run / "summary.json").find("\"series.csv\""), std::string::npos) << run;
  }
  const std::string series = test::read_text(dir / "whole" / "series_aggregate.csv");
  EXPECT_EQ(test::read_text(dir / "merged" / "series_aggregate.csv"), series);
  const CsvTable st = parse_csv(series, "series_aggregate.csv");
  ASSERT_FALSE(st.rows.empty());
  std::set<std::string> points;
  for (std::size_t r = 0; r < st.rows.size(); ++r) {
    points.insert(st.rows[r][st.column("point")]);
    EXPECT_EQ(st.number(r, st.column("n")), 3) << r;
  }
  EXPECT_EQ(points.size(), 4u);
  fs::remove_all(dir);
}

}  // namespace
