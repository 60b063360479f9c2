// magrains panel reuses a finished run folder (run/run_folder.hpp) of exactly the cell's
// scene (the hash of its resolved config), and simulates (here: would simulate) when any key
// differs; as SVG its cells carry their figures; a font_scale out of 0.5..4 is refused naming
// the key's line.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/atomic_file.hpp"
#include "analysis/analysis.hpp"
#include "io/xyz.hpp"
#include "run/run_folder.hpp"
#include "render/image.hpp"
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
  write_file_atomically(grid, "mixtures = [\"DT\"]\nmix_ratios = [0.333]\ndipole_ratio = 5\nseed = 3\n"
                              "set = [\"stop.t_max_s=2\"]\nruns = \"" + (dir / "new").string() + "\"\n"
                              "reuse = [\"" + (dir / "runs").string() + "\"]\ncell_px = 200\n" + extra_keys);
  return grid;
}

int run_panel(const fs::path& grid, const fs::path& out, const fs::path& err) {
  const std::string cmd = std::string(MAGRAINS_BINARY) + " panel " + grid.string() + " --out " + out.string() +
                          " 2> " + err.string();
  const int raw = std::system(cmd.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

TEST(RenderPanelCli, SvgCellsCarryTheirFiguresAndABadFontScaleIsRefused) {
  const fs::path dir = testing::output_dir() / "panel_figures";
  const fs::path grid = reusable_grid(dir, "font_scale = 1.5\n");
  ASSERT_EQ(run_panel(grid, dir / "panel.svg", dir / "err.txt"), 0) << slurp(dir / "err.txt");
  // Two grains not touching: <k_1> = 0, no cluster of two or more; seed 3.
  EXPECT_NE(slurp(dir / "panel.svg").find(">⟨k₁⟩ = 0.00 · 0 clusters · seed 3</text>"), std::string::npos);
  const fs::path bad = reusable_grid(dir, "font_scale = 9\n");
  EXPECT_EQ(run_panel(bad, dir / "bad.png", dir / "err.txt"), 2);
  EXPECT_NE(slurp(dir / "err.txt").find("grid.toml:9: font_scale: expected a number 0.5..4"), std::string::npos)
      << slurp(dir / "err.txt");
  EXPECT_FALSE(fs::exists(dir / "bad.png"));
}

TEST(RenderPanelCli, ReusesARunFolderWhoseSceneMatchesExactly) {
  const fs::path dir = testing::output_dir() / "panel_reuse";
  const fs::path grid = reusable_grid(dir);
  const fs::path out = dir / "panel.png", err = dir / "stderr.txt";
  ASSERT_EQ(run_panel(grid, out, err), 0) << slurp(err);
  EXPECT_NE(slurp(err).find("1 of 1 cells reuse"), std::string::npos) << slurp(err);
  EXPECT_FALSE(fs::exists(dir / "new")) << "nothing simulated";
  const Image img = read_png(out);
  EXPECT_GT(img.width, 200);
  EXPECT_GT(img.height, 200);
}

}  // namespace
}  // namespace mg::render
