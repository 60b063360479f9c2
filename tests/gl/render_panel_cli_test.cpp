// magrains panel reuses a finished run folder (run/run_folder.hpp) of exactly the cell's
// scene (the hash of its resolved config), and simulates (here: would simulate) when any key
// differs; as SVG its cells carry their figures; a font_scale out of 0.5..4 is refused naming
// the key's line; --from-sweep draws the representative seed of a sweep's run folders and,
// with --no-simulate, lists and marks the cells not run, and draws a cell whose seeds are
// only partly there from those it has, saying which.
#include <gtest/gtest.h>

#include <filesystem>
#include <cmath>
#include <fstream>

#include "../unit/cli_support.hpp"
#include "core/atomic_file.hpp"
#include "analysis/analysis.hpp"
#include "io/xyz.hpp"
#include "run/run_folder.hpp"
#include "render/image/image.hpp"
#include "render_fixture.hpp"
#include "scene/config.hpp"

namespace mg::render {
namespace {
namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A grid of one cell whose scene is saved as a finished run folder under dir/runs.
fs::path reusable_grid(const fs::path& dir, const std::string& extra_keys = "") {
  fs::remove_all(dir);
  fs::create_directories(dir / "runs" / "some_run");
  const SceneConfig c = default_config({"scene.mixture=\"DT\"", "scene.mix_ratio=0.333",
                                        "scene.dipole_ratio=5", "scene.seed=3", "stop.t_max_s=2"});
  run::RunResult r;
  r.config = c;
  r.final_state.grains = {testing::disk(0, 0, 1), testing::triangle(1.2, 0, 0.0, 2)};
  r.final_state.time_s = 42;
  r.analysis = analysis::analyse(r.final_state);
  run::write_run_folder(dir / "runs" / "some_run", r);
  const fs::path grid = dir / "grid.toml";
  write_file_atomically(grid, "rows = { key = \"scene.mixture\", values = [\"DT\"] }\n"
                              "columns = { key = \"scene.mix_ratio\", values = [0.333] }\n"
                              "fix = { \"scene.dipole_ratio\" = 5, \"stop.t_max_s\" = 2 }\nseed = 3\n"
                              "runs = \"" + (dir / "new").string() + "\"\n"
                              "reuse = [\"" + (dir / "runs").string() + "\"]\ncell_px = 200\n" + extra_keys);
  return grid;
}

// `magrains panel args... --out OUT` with its stderr in the file `err`; the exit status.
int run_panel(std::vector<std::string> args, const fs::path& out, const fs::path& err) {
  args.insert(args.begin(), "panel");
  args.insert(args.end(), {"--out", out.string()});
  ChildCommand c = cli_test::magrains_command(args);
  c.out = ChildStream::inherit();
  c.err = ChildStream::into(err);
  return run_child(c).status;
}

TEST(RenderPanelCli, SvgCellsCarryTheirFiguresAndABadFontScaleIsRefused) {
  const fs::path dir = testing::output_dir() / "panel_figures";
  const fs::path grid = reusable_grid(dir, "font_scale = 1.5\n");
  ASSERT_EQ(run_panel({grid.string()}, dir / "panel.svg", dir / "err.txt"), 0) << slurp(dir / "err.txt");
  // Two grains not touching: <k_1> = 0, no cluster of two or more, two monomers; seed 3 (the
  // caption may be broken at its " · " to fit the 200 px cell).
  const std::string svg = slurp(dir / "panel.svg");
  EXPECT_NE(svg.find("⟨k₁⟩ = 0.00"), std::string::npos) << svg;
  EXPECT_NE(svg.find("0 clusters, 2 monomers"), std::string::npos);
  EXPECT_NE(svg.find("seed 3</text>"), std::string::npos);
  const fs::path bad = reusable_grid(dir, "font_scale = 9\n");
  EXPECT_EQ(run_panel({bad.string()}, dir / "bad.png", dir / "err.txt"), 2);
  EXPECT_NE(slurp(dir / "err.txt").find("grid.toml:8: font_scale: must be >= 0.5 and <= 4 (got 9)"), std::string::npos)
      << slurp(dir / "err.txt");
  EXPECT_FALSE(fs::exists(dir / "bad.png"));
}

TEST(RenderPanelCli, ReusesARunFolderWhoseSceneMatchesExactly) {
  const fs::path dir = testing::output_dir() / "panel_reuse";
  const fs::path grid = reusable_grid(dir);
  const fs::path out = dir / "panel.png", err = dir / "stderr.txt";
  ASSERT_EQ(run_panel({grid.string()}, out, err), 0) << slurp(err);
  EXPECT_NE(slurp(err).find("1 of 1 runs found in run folders, 0 missing"), std::string::npos) << slurp(err);
  EXPECT_FALSE(fs::exists(dir / "new")) << "nothing simulated";
  const Image img = read_png(out);
  EXPECT_GT(img.width, 200);
  EXPECT_GT(img.height, 200);
}

// --from-sweep draws a sweep's points from its run folders: with --seed representative a cell
// shows the seed whose <k_1> is nearest the median of the sweep's seeds and says so; with
// --no-simulate a point without runs is listed, marked "not run", nothing is simulated, and
// the exit status is 3.
// A sweep of DD at mu_1/mu_2 = 1 and 3, phi_1/phi_2 = 1, 3 seeds, with run folders under
// dir/sweep for the mu_1/mu_2 = 1 seeds in `seeds` only: <k_1> = 0 (seed 1), 2 (seed 2) and
// 1 (seed 3). Returns the panel's arguments (representative seed, --no-simulate).
std::vector<std::string> partial_sweep(const fs::path& dir, const std::vector<std::uint64_t>& seeds) {
  fs::remove_all(dir);
  fs::create_directories(dir / "sweep");
  write_file_atomically(dir / "s.toml", "[sweep]\nmixture = [\"DD\"]\ndipole_ratio = [1, 3]\nmix_ratio = [1.0]\n"
                                        "seeds = 3\n[stop]\nt_max_s = 2\n");
  const std::vector<std::vector<Grain>> states = {
      {testing::disk(0, 0, 1), testing::disk(3, 0, 1)},
      {testing::disk(0, 0, 1), testing::disk(1, 0, 1), testing::disk(0.5, std::sqrt(0.75), 1)},
      {testing::disk(0, 0, 1), testing::disk(1, 0, 1)}};
  for (std::uint64_t seed : seeds) {
    run::RunResult r;
    r.config = default_config({"scene.dipole_ratio=1", "scene.mix_ratio=1.0", "stop.t_max_s=2",
                               "scene.seed=" + std::to_string(seed)});
    r.final_state.grains = states[seed - 1];
    r.analysis = analysis::analyse(r.final_state);
    run::write_run_folder(dir / "sweep" / ("any_name_" + std::to_string(seed)), r);
  }
  return {"--from-sweep", (dir / "s.toml").string(), "--rows", "scene.dipole_ratio", "--cols", "mix_ratio",
          "--seed", "representative", "--no-simulate", "--sweep-out", (dir / "sweep").string(),
          "--runs", (dir / "new").string()};
}

TEST(RenderPanelCli, FromSweepDrawsTheRepresentativeSeedAndListsWhatIsMissing) {
  const fs::path dir = testing::output_dir() / "panel_from_sweep";
  // mu_1/mu_2 = 1 ran with <k_1> = 0 (seed 1), 2 (seed 2) and 1 (seed 3): seed 3 is the median.
  const std::vector<std::string> args = partial_sweep(dir, {1, 2, 3});
  const fs::path out = dir / "panel.svg", err = dir / "err.txt";
  EXPECT_EQ(run_panel(args, out, err), 3) << slurp(err);
  const std::string said = slurp(err), svg = slurp(out);
  EXPECT_NE(said.find("not run: μ₁/μ₂ = 3 · φ₁/φ₂ = 1, seed 2"), std::string::npos) << said;
  // Seed 3: two touching disks, one cluster of two and no monomer.
  EXPECT_NE(svg.find(">⟨k₁⟩ = 1.00 · 1 cluster, 0 monomers · seed 3</text>"), std::string::npos) << said;
  EXPECT_NE(svg.find("cells: the seed of the median ⟨k₁⟩ of 3</text>"), std::string::npos) << "the title says which seed";
  EXPECT_NE(svg.find(">not run</text>"), std::string::npos);
  EXPECT_NE(svg.find(">μ₁/μ₂ = 3</text>"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "new")) << "nothing simulated";
  EXPECT_FALSE(fs::exists(dir / "sweep" / "DD_mu3_phi1_seed01")) << "nothing simulated";
}

// A representative cell with 2 of its 3 seeds found (seed 2 missing: <k_1> 0 and 1, median
// 0.5, a tie taken by the earlier, seed 1) is drawn from those two, not marked "not run": its
// caption says "median of 2/3 seeds", stderr names the seeds used and the one missing, and the
// exit status is still 3 (incomplete).
TEST(RenderPanelCli, ARepresentativeCellWithSomeSeedsIsDrawnFromThoseAndSaysWhich) {
  const fs::path dir = testing::output_dir() / "panel_partial_seeds";
  const std::vector<std::string> args = partial_sweep(dir, {1, 3});
  const fs::path out = dir / "panel.svg", err = dir / "err.txt";
  EXPECT_EQ(run_panel(args, out, err), 3) << slurp(err);
  const std::string said = slurp(err), svg = slurp(out);
  EXPECT_NE(said.find("μ₁/μ₂ = 1 · φ₁/φ₂ = 1: the representative of seeds 1, 3 only (2 of 3; not run: 2)"),
            std::string::npos) << said;
  EXPECT_NE(svg.find("seed 1  (median of 2/3 seeds)</text>"), std::string::npos) << svg.substr(0, 3000);
  EXPECT_NE(said.find("1 cell(s) drawn from some of their seeds"), std::string::npos) << said;
}

// A cell simulated by the panel keeps the files `magrains run` writes, series.csv among them
// (the quantities over time, for `magrains plot`), listed in its folder's manifest.
TEST(RenderPanelCli, ACellSimulatedByThePanelKeepsItsSeries) {
  const fs::path dir = testing::output_dir() / "panel_series";
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_file_atomically(dir / "grid.toml", "rows = { key = \"scene.mixture\", values = [\"DD\"] }\n"
                                           "columns = { key = \"scene.dipole_ratio\", values = [2] }\n"
                                           "fix = { \"scene.n_grains\" = 20, \"stop.t_max_s\" = 0.3, "
                                           "\"propulsion.t_off_s\" = 0.2 }\nseed = 1\n"
                                           "runs = \"" + (dir / "runs").string() + "\"\ncell_px = 100\n");
  ASSERT_EQ(run_panel({(dir / "grid.toml").string()}, dir / "panel.png", dir / "err.txt"), 0) << slurp(dir / "err.txt");
  int folders = 0;
  for (const auto& e : fs::directory_iterator(dir / "runs")) {
    ++folders;
    EXPECT_TRUE(fs::is_regular_file(e.path() / "series.csv")) << e.path();
    EXPECT_NE(slurp(e.path() / "summary.json").find("\"series.csv\""), std::string::npos) << "in the manifest";
  }
  EXPECT_EQ(folders, 1);
}

}  // namespace
}  // namespace mg::render
