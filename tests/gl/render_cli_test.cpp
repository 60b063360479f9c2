// The render command's error behaviour: an unwritable output path, an unknown
// colour mode and a state file with a bad line each give one clear line on stderr, exit
// status 2, and no PNG (partial or temporary) left behind.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../unit/cli_support.hpp"
#include "io/xyz.hpp"
#include "render/image/image.hpp"
#include "render_fixture.hpp"

namespace mg::render {
namespace {
namespace fs = std::filesystem;

using Result = ChildResult;  // status, and stderr in err

Result run(const std::vector<std::string>& args) { return cli_test::run_magrains(args); }

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// A refused command: exit 2 and one line on stderr that names `needle`.
void expect_refused(const Result& r, const std::string& needle) {
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "names " << needle << ": " << r.err;
}

// No file in `dir` whose name contains ".png" (the target or a temporary of it).
bool no_png_in(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".png") != std::string::npos) return false;
  return true;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = testing::output_dir() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path small_state(const fs::path& dir) {
  State s;
  s.grains = {testing::disk(0, 0, 1), testing::disk(1, 0, 2), testing::triangle(3, 3, 0.3, 1)};
  const fs::path p = dir / "state.xyz";
  io::write_xyz_file(p, s);
  return p;
}

TEST(RenderCli, DrawsASavedStateToTheRequestedSize) {
  const fs::path dir = fresh_dir("cli_ok");
  const fs::path state = small_state(dir);
  const Result r = run({"render", state.string(), "--size", "200x150", "--color", "degree", "--contacts", "--out",
                        (dir / "out.png").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const Image img = read_png(dir / "out.png");
  EXPECT_EQ(img.width, 200);
  EXPECT_EQ(img.height, 150);
}

TEST(RenderCli, UnknownColourModeIsOneLineExit2NoPng) {
  const fs::path dir = fresh_dir("cli_colour");
  const fs::path state = small_state(dir);
  const Result r = run({"render", state.string(), "--color", "rainbow", "--out", (dir / "out.png").string()});
  expect_refused(r, "rainbow");
  EXPECT_TRUE(no_png_in(dir));
}

TEST(RenderCli, UnwritableOutputPathIsOneLineExit2NoPng) {
  const fs::path dir = fresh_dir("cli_out");
  const fs::path state = small_state(dir);
  const fs::path out = dir / "missing_folder" / "out.png";
  const Result r = run({"render", state.string(), "--out", out.string()});
  expect_refused(r, "missing_folder");
  EXPECT_TRUE(no_png_in(dir));
  // A folder given as the output file is refused the same way.
  const Result r2 = run({"render", state.string(), "--out", dir.string()});
  EXPECT_EQ(r2.status, 2);
  EXPECT_EQ(lines(r2.err), 1) << r2.err;
}

// Only what is written can be asked for: PNG, SVG or PDF (the file name says so) and a
// sample count the renderer has (1, 2, 4, 8, 16). Anything else is refused before drawing.
TEST(RenderCli, UnknownOutputFormatOrOddSampleCountIsOneLineExit2NoFile) {
  const fs::path dir = fresh_dir("cli_format");
  const fs::path state = small_state(dir);
  const Result jpg = run({"render", state.string(), "--out", (dir / "out.jpg").string()});
  expect_refused(jpg, "must end in .png, .svg or .pdf");
  EXPECT_FALSE(fs::exists(dir / "out.jpg"));
  const Result msaa = run({"render", state.string(), "--msaa", "3", "--out", (dir / "out.png").string()});
  expect_refused(msaa, "--msaa 3");
  EXPECT_TRUE(no_png_in(dir));
  // Upper-case extensions are PNG names too.
  EXPECT_EQ(run({"render", state.string(), "--size", "64x48", "--out", (dir / "OUT.PNG").string()}).status, 0);
}

// --out FILE.svg and FILE.pdf write vector files of the canvas size: an SVG document whose
// text is <text>, a PDF whose first page is the size in points (1 px = 1 pt).
TEST(RenderCli, SvgAndPdfOutputsAreWrittenAtTheCanvasSize) {
  const fs::path dir = fresh_dir("cli_vector");
  const fs::path state = small_state(dir);
  ASSERT_EQ(run({"render", state.string(), "--size", "200x150", "--title", "probe", "--out", (dir / "out.svg").string()}).status, 0);
  std::ifstream svg(dir / "out.svg");
  const std::string doc((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(doc.find("width=\"200\" height=\"150\""), std::string::npos);
  EXPECT_NE(doc.find(">probe</text>"), std::string::npos);
  ASSERT_EQ(run({"render", state.string(), "--size", "200x150", "--out", (dir / "out.pdf").string()}).status, 0);
  std::ifstream pdf(dir / "out.pdf", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(pdf)), std::istreambuf_iterator<char>());
  EXPECT_EQ(bytes.rfind("%PDF-", 0), 0u);
  EXPECT_NE(bytes.find("/MediaBox [ 0 0 200 150 ]"), std::string::npos);
}

// Any moment of a trajectory: --time picks the nearest saved frame and the caption says
// which; --frame beyond the last, a negative time, or both flags are refused in one line.
TEST(RenderCli, TimeAndFrameDrawTheNearestTrajectoryFrame) {
  const fs::path dir = fresh_dir("cli_moment");
  fs::create_directories(dir / "run");
  std::ofstream traj(dir / "run" / "trajectory.xyz");
  for (int k = 0; k < 3; ++k) {
    State s;
    s.grains = {testing::disk(k, 0, 1), testing::triangle(0, k, 0.3 * k, 2)};
    s.time_s = k;
    s.step = 1000 * k;
    io::write_xyz_frame(traj, s);
  }
  traj.close();
  // A folder with a trajectory but no summary.json is no finished run folder: refused.
  expect_refused(run({"render", (dir / "run").string(), "--time", "1.2", "--out", (dir / "x.png").string()}),
                 "not a finished run folder (no summary.json)");
  const std::string run_dir = (dir / "run" / "trajectory.xyz").string();
  const Result ok = run({"render", run_dir, "--time", "1.2", "--size", "120x90"});
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(fs::exists(dir / "run" / "trajectory.png"));
  const Result svg = run({"render", run_dir, "--time", "1.2", "--size", "120x90", "--out", (dir / "m.svg").string()});
  ASSERT_EQ(svg.status, 0) << svg.err;
  std::ifstream in(dir / "m.svg");
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(doc.find(">t = 1.00 s   frame 1 of 0..2 (nearest to 1.2 s)</text>"), std::string::npos);
  expect_refused(run({"render", run_dir, "--frame", "3", "--out", (dir / "x.png").string()}), "--frame 3");
  expect_refused(run({"render", run_dir, "--time", "-1", "--out", (dir / "x.png").string()}), "--time");
  expect_refused(run({"render", run_dir, "--time", "1", "--frame", "1", "--out", (dir / "x.png").string()}), "not both");
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(RenderCli, StateFileWithABadLineNamesTheLineExit2NoPng) {
  const fs::path dir = fresh_dir("cli_bad_state");
  const fs::path state = small_state(dir);
  // Damage the second grain's line (line 4 of the file: count, header, grain 1, grain 2).
  std::ifstream in(state);
  std::vector<std::string> text;
  for (std::string l; std::getline(in, l);) text.push_back(l);
  in.close();
  ASSERT_GE(text.size(), 4u);
  text[3] = "2 X 1.0 zero_point_five 0 0 0 0 1";
  std::ofstream(state) << [&] {
    std::string s;
    for (const auto& l : text) s += l + "\n";
    return s;
  }();
  const Result r = run({"render", state.string(), "--out", (dir / "out.png").string()});
  expect_refused(r, ":4");
  EXPECT_TRUE(no_png_in(dir));
}

}  // namespace
}  // namespace mg::render
