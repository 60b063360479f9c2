// `magrains collect --reanalyse` (docs/sweeps.md): each run's analysis recomputed from its
// final.xyz with this build. With the analysis unchanged the four tables equal those of a
// plain collect byte for byte (final.xyz holds every number to 17 digits, so the state read
// back is the state analysed); with a summary.json whose figures were altered, a plain
// collect copies the altered figures and --reanalyse gives the true ones; a run whose
// final.xyz is gone is refused in one line, not left out.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "sweep/csv_table.hpp"
#include "sweep_support.hpp"

namespace {
using namespace mg::sweep;
namespace fs = std::filesystem;

const char* const kTables[] = {"results.csv", "aggregate.csv", "cluster_sizes.csv", "series_aggregate.csv"};

void collect(const fs::path& runs, const fs::path& out, bool reanalyse) {
  std::vector<std::string> args = {"collect", runs.string(), "--out", out.string()};
  if (reanalyse) args.push_back("--reanalyse");
  const auto e = test::run_binary(args);
  ASSERT_EQ(e.status, 0) << e.err;
}

TEST(SweepReanalyse, UnchangedAnalysisGivesThePlainTablesAlteredSummaryGivesTheTrueFigures) {
  const fs::path dir = test::fresh_dir("sweep-reanalyse");
  const fs::path file = dir / "tiny.toml";
  test::write_text(file, test::kTinySweep);
  auto e = test::run_binary({"sweep", file.string(), "-j", "2", "--out", (dir / "runs").string()});
  ASSERT_EQ(e.status, 0) << e.err;
  collect(dir / "runs", dir / "plain", false);
  collect(dir / "runs", dir / "again", true);
  for (const char* t : kTables) {
    const std::string plain = test::read_text(dir / "plain" / t);
    ASSERT_FALSE(plain.empty()) << t;
    EXPECT_EQ(test::read_text(dir / "again" / t), plain) << t;
  }

  // One run's summary.json with other analysis figures (summary.json is the manifest, not
  // in it: the folder stays a finished run).
  const CsvTable results = load_csv((dir / "plain" / "results.csv").string());
  const std::string run = results.rows[0][results.column("run")];
  const fs::path summary = dir / "runs" / run / "summary.json";
  auto j = nlohmann::json::parse(test::read_text(summary));
  auto& a = j["analysis"];
  a["mean_degree_type1"] = 9.5;
  a["edge_count"] = 77;
  a["shape_counts"]["globular"] = 3;
  a["size_histogram"] = std::vector<int>{0, 1, 0, 0, 0, 0, 1};
  test::write_text(summary, j.dump(2) + "\n");
  collect(dir / "runs", dir / "altered", false);
  collect(dir / "runs", dir / "true", true);
  const CsvTable altered = load_csv((dir / "altered" / "results.csv").string());
  EXPECT_EQ(altered.rows[0][altered.column("run")], run);
  EXPECT_EQ(altered.number(0, altered.column("k1_mean")), 9.5);
  EXPECT_EQ(altered.number(0, altered.column("contacts")), 77);
  EXPECT_EQ(altered.number(0, altered.column("n_globular")), 3);
  EXPECT_NE(test::read_text(dir / "altered" / "cluster_sizes.csv"), test::read_text(dir / "plain" / "cluster_sizes.csv"));
  for (const char* t : kTables) EXPECT_EQ(test::read_text(dir / "true" / t), test::read_text(dir / "plain" / t)) << t;

  // A finished run without its final.xyz: a plain collect leaves it out as unfinished,
  // --reanalyse refuses it naming the file, and writes nothing.
  fs::remove(dir / "runs" / run / "final.xyz");
  e = test::run_binary({"collect", (dir / "runs").string(), "--out", (dir / "missing").string(), "--reanalyse"});
  EXPECT_EQ(e.status, 2) << e.err;
  EXPECT_EQ(test::count_lines(e.err), 1) << e.err;
  EXPECT_NE(e.err.find((dir / "runs" / run / "final.xyz").string() + ": --reanalyse: not the run's final state (got "),
            std::string::npos)
      << e.err;
  EXPECT_FALSE(fs::exists(dir / "missing"));
  fs::remove_all(dir);
}

}  // namespace
