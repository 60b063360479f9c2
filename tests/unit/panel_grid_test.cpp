// Panel grids (src/panel/): axis labels as a reader writes them in the shortest exact number
// form; a grid file expands into pages of cells whose configs carry the axis values; bad grid
// files are refused in one line naming the file, line and key before anything runs; a cell
// that is a sweep's point runs as that point; finished run folders are found by content
// anywhere under the roots; the representative seed is the one nearest the median <k_1>.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "analysis/analysis.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/number_text.hpp"
#include "panel/axis_label.hpp"
#include "panel/grid_cells.hpp"
#include "panel/grid_spec.hpp"
#include "panel/run_index.hpp"
#include "run/config_hash.hpp"
#include "run/run_folder.hpp"

namespace mg::panel {
namespace {
namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mg_panel_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

fs::path grid_file(const fs::path& dir, const std::string& text) {
  write_file_atomically(dir / "grid.toml", text);
  return dir / "grid.toml";
}

// The message of the InputError `f` throws, or "" when it throws none.
template <class F>
std::string refusal(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PanelAxisLabel, ReadsLikeThePaperWithShortestExactNumbers) {
  EXPECT_EQ(axis_label("scene.dipole_ratio", "5"), "μ₁/μ₂ = 5");
  EXPECT_EQ(axis_label("scene.mix_ratio", toml_float_text(0.053)), "φ₁/φ₂ = 0.053");
  EXPECT_EQ(axis_label("scene.mix_ratio", "1.0"), "φ₁/φ₂ = 1");
  EXPECT_EQ(axis_label("propulsion.period_steps", "10"), "P = 10 steps");
  EXPECT_EQ(axis_label("physics.base_friction_coefficient", "0.5"), "ν = 0.5");
  EXPECT_EQ(axis_label("physics.dt_s", "0.002"), "Δt = 0.002 s");
  EXPECT_EQ(axis_label("scene.mixture", "\"TD\""), "TD");
  EXPECT_EQ(axis_label("physics.base_friction", "\"seed\""), "base friction = seed");
  EXPECT_EQ(axis_label("propulsion.lab_direction_rad", "1.5"), "lab direction = 1.5 rad");
  // Exact, never rounded as %g would (0.30000000000000004 is not 0.3).
  EXPECT_EQ(shortest_number_text(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(shortest_number_text(1e-300), "1e-300");
}

TEST(PanelGrid, ExpandsRowsColumnsAndPagesIntoValidatedCells) {
  const fs::path dir = fresh("expand");
  const fs::path g = grid_file(dir, "rows = { key = \"propulsion.period_steps\", values = [1, 20] }\n"
                                    "columns = { key = \"scene.dipole_ratio\", values = [1, 3, 5] }\n"
                                    "pages = { key = \"scene.mix_ratio\", values = [0.053, 1.0] }\n"
                                    "fix = { \"propulsion.t_off_s\" = 10, \"scene.mixture\" = \"TD\" }\n"
                                    "out = \"" + (dir / "p.svg").string() + "\"\n");
  const GridSpec spec = parse_grid_file(g);
  const std::vector<GridPage> pages = expand_grid(spec);
  ASSERT_EQ(pages.size(), 2u);
  EXPECT_EQ(pages[1].out, dir / "p-phi1.svg");
  EXPECT_EQ(pages[0].title, "TD   t_off = 10 s   φ₁/φ₂ = 0.053") << "the mixture first, the page's value last";
  EXPECT_EQ(pages[0].row_labels, (std::vector<std::string>{"P = 1 step", "P = 20 steps"}));
  ASSERT_EQ(pages[1].cells.size(), 6u);
  const SceneConfig& c = pages[1].cells[5].runs.at(0).job.config;  // row 2, column 3
  EXPECT_EQ(c.period_steps, 20);
  EXPECT_EQ(c.dipole_ratio, 5);
  EXPECT_EQ(c.mix_ratio, 1.0);
  EXPECT_EQ(c.mixture, "TD");
  EXPECT_EQ(c.seed, 1u);
}

TEST(PanelGrid, BadGridFilesAreRefusedNamingFileLineAndKey) {
  const fs::path dir = fresh("bad");
  const std::string rows = "rows = { key = \"scene.mixture\", values = [\"DD\"] }\n";
  const std::string cols = "columns = { key = \"scene.dipole_ratio\", values = [1, 5] }\n";
  const std::string f = (dir / "grid.toml").string();
  auto parse = [&](const std::string& text) {
    const fs::path g = grid_file(dir, text);
    return refusal([&] { expand_grid(parse_grid_file(g)); });
  };
  EXPECT_EQ(parse(rows + "columns = { key = \"propulsion.perod_steps\", values = [1] }\n").rfind(
                f + ":2: columns: propulsion.perod_steps: unknown key", 0), 0u);
  EXPECT_EQ(parse(rows + "columns = { key = \"scene.dipole_ratio\", values = [] }\n"),
            f + ":2: columns: scene.dipole_ratio: empty axis (give at least one value)");
  EXPECT_EQ(parse(rows + "columns = { key = \"propulsion.period_steps\", values = [5, 2.5] }\n"),
            f + ":2: columns: propulsion.period_steps: must be an integer (got 2.5)");
  EXPECT_EQ(parse(rows + cols + "fix = { \"scene.dipole_ratio\" = 3 }\n"),
            f + ":3: fix: scene.dipole_ratio: already on the columns (" + f + ":2); a key goes on one axis");
  EXPECT_EQ(parse(rows + "columns = { key = \"scene.mixture\", values = [\"TT\"] }\n"),
            f + ":2: columns: scene.mixture: already on the rows (" + f + ":1); a key goes on one axis");
  EXPECT_EQ(parse("mixtures = [\"DD\"]\n").rfind(f + ":1: mixtures: the grid format changed", 0), 0u);
  EXPECT_EQ(parse(rows + cols + "colour = \"type\"\n").rfind(f + ":3: colour: unknown key (allowed: title, ", 0), 0u);
}

// A grid over a sweep: an axis of several values must be placed or fixed; a cell that is a
// point of the sweep runs as that point (its folder and point.json), the others into runs.
TEST(PanelGrid, FromSweepUsesTheSweepsAxesAndPoints) {
  const fs::path dir = fresh("sweep");
  write_file_atomically(dir / "s.toml", "[sweep]\nmixture = [\"DD\"]\ndipole_ratio = [1, 3]\nmix_ratio = [0.053, 1.0]\n"
                                        "seeds = 2\n");
  FromSweep f;
  f.sweep_file = (dir / "s.toml").string();
  f.rows = "dipole_ratio";
  f.columns = "scene.mixture";
  f.seed = 2;
  f.sweep_out = dir / "out";
  EXPECT_EQ(refusal([&] { grid_from_sweep(f); }).rfind(f.sweep_file + ":4: scene.mix_ratio: the sweep has 2 values", 0), 0u);
  f.fixes = {"mix_ratio=1"};
  const GridSpec spec = grid_from_sweep(f);
  EXPECT_EQ(default_title(spec), "φ₁/φ₂ = 1");
  const auto pages = expand_grid(spec);
  ASSERT_EQ(pages.at(0).cells.size(), 2u);
  const run::BatchJob& job = pages[0].cells[1].runs.at(0).job;
  EXPECT_EQ(job.dir, dir / "out" / "DD_mu3_phi1_seed02");
  ASSERT_EQ(job.extra_files.size(), 2u) << "point.json and config.hash";
  f.fixes = {"mix_ratio=0.5"};  // not a point of the sweep: a plain run into the panel's runs
  const auto other = expand_grid(grid_from_sweep(f));
  EXPECT_TRUE(other[0].cells[0].runs[0].job.extra_files.empty());
  EXPECT_EQ(other[0].cells[0].runs[0].job.dir.parent_path(), fs::path("out/panels/s"));
}

TEST(PanelRunIndex, FindsFinishedFoldersByContentAndSkipsUnfinishedOnes) {
  const fs::path dir = fresh("index");
  const SceneConfig c = default_config({"scene.seed=7", "stop.t_max_s=2"});
  run::RunResult r;
  r.config = c;
  Grain a, b;
  b.x_d = 1.0;  // touching: <k_1> = 1
  r.final_state.grains = {a, b};
  r.analysis = analysis::analyse(r.final_state);
  r.outcome.cpu_s = 12.5;
  run::write_run_folder(dir / "deep" / "er" / "any_name", r);
  const RunIndex index({dir / "missing", dir});
  EXPECT_EQ(index.find(run::config_hash(c)), dir / "deep" / "er" / "any_name");
  EXPECT_FALSE(index.find(run::config_hash(default_config({"scene.seed=8"}))));
  const RunFigures f = read_run_figures(dir / "deep" / "er" / "any_name");
  EXPECT_DOUBLE_EQ(f.k1, r.analysis.mean_degree_type1);
  EXPECT_DOUBLE_EQ(f.cpu_s, 12.5);
  fs::remove(dir / "deep" / "er" / "any_name" / "summary.json");
  EXPECT_FALSE(RunIndex({dir}).find(run::config_hash(c))) << "an unfinished folder is never drawn";
}

TEST(PanelRunIndex, RepresentativeSeedIsNearestTheMedian) {
  EXPECT_EQ(representative_index({3.0, 1.0, 2.1}), 2u);       // median 2.1
  EXPECT_EQ(representative_index({1.0, 4.0, 2.0, 3.0}), 2u);  // median 2.5: 2.0 and 3.0 as near; the first
  EXPECT_EQ(representative_index({5.0}), 0u);
}

// The shipped grids (the paper's Figs. 1 and 2, the 10 x 10 size test) are grids of this
// format whose every cell resolves.
TEST(PanelGrid, ShippedGridsExpand) {
  int grids = 0;
  for (const auto& e : fs::directory_iterator(fs::path(MAGRAINS_SOURCE_DIR) / "configs" / "panels")) {
    const auto pages = expand_grid(parse_grid_file(e.path()));
    ASSERT_FALSE(pages.empty()) << e.path();
    EXPECT_GE(pages[0].cells.size(), 12u) << e.path();
    ++grids;
  }
  EXPECT_GE(grids, 3);
  const auto fig2 = expand_grid(parse_grid_file(fs::path(MAGRAINS_SOURCE_DIR) / "configs/panels/fig2.toml"));
  EXPECT_EQ(fig2[0].title, "μ₁/μ₂ = 5");
  EXPECT_EQ(fig2[0].column_labels, (std::vector<std::string>{"φ₁/φ₂ = 0.053", "φ₁/φ₂ = 0.333", "φ₁/φ₂ = 1"}));
  EXPECT_EQ(fig2[0].cells[11].runs[0].job.config.mixture, "TD");
  EXPECT_EQ(fig2[0].cells[11].runs[0].job.config.dipole_ratio, 5);
}

}  // namespace
}  // namespace mg::panel
