// `magrains movie` refuses bad input (exit 2) and an unwritable output (exit 1) with one
// line naming the problem, before any GL context or simulation, leaving no file.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "video_test_support.hpp"

namespace {
struct Outcome {
  int status;
  std::string err;
};
Outcome run_movie(const std::string& args, const std::filesystem::path& dir) {
  const std::string err_file = (dir.parent_path() / (dir.filename().string() + ".err")).string();
  const std::string cmd = std::string(MAGRAINS_BINARY) + " movie " + args + " 2>" + err_file + " >/dev/null";
  const int raw = std::system(cmd.c_str());
  std::ifstream in(err_file);
  std::stringstream ss;
  ss << in.rdbuf();
  std::filesystem::remove(err_file);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, ss.str()};
}
}  // namespace

// An --out in a folder that does not exist is refused before the simulation, like render's.
TEST(VideoCliMovie, UnwritableOutputIsRefusedFirstNamingThePathAndLeavesNothing) {
  mg::video::testing::TempDir dir("video_cli_unwritable");
  const auto out = dir.path / "missing" / "m.mp4";
  const Outcome r = run_movie("--out " + out.string(), dir.path);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err, "magrains: --out " + out.string() + ": folder " + out.parent_path().string() + " does not exist\n");
  EXPECT_TRUE(dir.empty());
}

// An --out or --poster naming another format than the one written there (MP4, PNG) is
// refused before simulating: exit 2, one line, no file.
TEST(VideoCliMovie, NonMp4OutputOrNonPngPosterExits2AndLeavesNothing) {
  mg::video::testing::TempDir dir("video_cli_format");
  for (const std::string& bad : {"--out " + (dir.path / "m.avi").string(),
                                 "--out " + (dir.path / "m.mp4").string() + " --poster " + (dir.path / "p.jpg").string()}) {
    const Outcome e = run_movie(bad, dir.path);
    EXPECT_EQ(e.status, 2) << bad << ": " << e.err;
    EXPECT_EQ(std::count(e.err.begin(), e.err.end(), '\n'), 1) << bad << ": " << e.err;
    EXPECT_NE(e.err.find("the file name must end in"), std::string::npos) << e.err;
    EXPECT_TRUE(dir.empty()) << bad;
  }
}

TEST(VideoCliMovie, BadSizeColourOrCrfExit2WithOneLineAndNoFile) {
  mg::video::testing::TempDir dir("video_cli_bad");
  const std::string out = " --out " + (dir.path / "m.mp4").string();
  for (const char* bad : {"--size 12x12", "--size 1280", "--color degree", "--color rainbow", "--crf 60",
                         "--fps 0", "--preset warpspeed"}) {
    const Outcome r = run_movie(bad + out, dir.path);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << bad << ": " << r.err;
    EXPECT_TRUE(dir.empty()) << bad;
  }
}
