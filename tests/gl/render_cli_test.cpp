// The render command's error behaviour (issue 3): an unwritable output path, an unknown
// colour mode and a state file with a bad line each give one clear line on stderr, exit
// status 2, and no PNG (partial or temporary) left behind.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <unistd.h>
#include <fstream>
#include <string>

#include "io/xyz.hpp"
#include "render/image.hpp"
#include "render_fixture.hpp"

namespace mg::render {
namespace {
namespace fs = std::filesystem;

struct Result {
  int status;
  std::string err;
};

Result run(const std::string& args) {
  // One file per process: CTest runs these tests in parallel processes.
  const fs::path err_file = testing::output_dir() / ("cli_stderr." + std::to_string(::getpid()) + ".txt");
  fs::create_directories(err_file.parent_path());
  const std::string cmd = std::string(MAGRAINS_BINARY) + " " + args + " 2> " + err_file.string() + " > /dev/null";
  const int raw = std::system(cmd.c_str());
  std::ifstream in(err_file);
  std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, err};
}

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
  const Result r = run("render " + state.string() + " --size 200x150 --color degree --contacts --out " +
                       (dir / "out.png").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const Image img = read_png(dir / "out.png");
  EXPECT_EQ(img.width, 200);
  EXPECT_EQ(img.height, 150);
}

TEST(RenderCli, UnknownColourModeIsOneLineExit2NoPng) {
  const fs::path dir = fresh_dir("cli_colour");
  const fs::path state = small_state(dir);
  const Result r = run("render " + state.string() + " --color rainbow --out " + (dir / "out.png").string());
  expect_refused(r, "rainbow");
  EXPECT_TRUE(no_png_in(dir));
}

TEST(RenderCli, UnwritableOutputPathIsOneLineExit2NoPng) {
  const fs::path dir = fresh_dir("cli_out");
  const fs::path state = small_state(dir);
  const fs::path out = dir / "missing_folder" / "out.png";
  const Result r = run("render " + state.string() + " --out " + out.string());
  expect_refused(r, "missing_folder");
  EXPECT_TRUE(no_png_in(dir));
  // A folder given as the output file is refused the same way.
  const Result r2 = run("render " + state.string() + " --out " + dir.string());
  EXPECT_EQ(r2.status, 2);
  EXPECT_EQ(lines(r2.err), 1) << r2.err;
}

// Only what is written can be asked for: PNG (the file name says so) and a sample count
// the renderer has (1, 2, 4, 8, 16). Anything else is refused before drawing.
TEST(RenderCli, NonPngOutputOrOddSampleCountIsOneLineExit2NoFile) {
  const fs::path dir = fresh_dir("cli_format");
  const fs::path state = small_state(dir);
  const Result jpg = run("render " + state.string() + " --out " + (dir / "out.jpg").string());
  expect_refused(jpg, "must end in .png");
  EXPECT_FALSE(fs::exists(dir / "out.jpg"));
  const Result msaa = run("render " + state.string() + " --msaa 3 --out " + (dir / "out.png").string());
  expect_refused(msaa, "--msaa 3");
  EXPECT_TRUE(no_png_in(dir));
  // Upper-case extensions are PNG names too.
  EXPECT_EQ(run("render " + state.string() + " --size 64x48 --out " + (dir / "OUT.PNG").string()).status, 0);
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
  const Result r = run("render " + state.string() + " --out " + (dir / "out.png").string());
  expect_refused(r, ":4");
  EXPECT_TRUE(no_png_in(dir));
}

}  // namespace
}  // namespace mg::render
