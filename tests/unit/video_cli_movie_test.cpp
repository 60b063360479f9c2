// `magrains movie` refuses bad input (exit 2) and an unwritable output (exit 1) with one
// line naming the problem, before any GL context or simulation, leaving no file.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "video_test_support.hpp"

namespace {
using Outcome = mg::ChildResult;  // status, and stderr in err
Outcome run_movie(std::vector<std::string> args) {
  args.insert(args.begin(), "movie");
  return mg::cli_test::run_magrains(args);
}
}  // namespace

// An --out in a folder that does not exist is refused before the simulation, like render's.
TEST(VideoCliMovie, UnwritableOutputIsRefusedFirstNamingThePathAndLeavesNothing) {
  mg::video::testing::TempDir dir("video_cli_unwritable");
  const auto out = dir.path / "missing" / "m.mp4";
  const Outcome r = run_movie({"--out", out.string()});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err, "magrains: --out " + out.string() + ": folder " + out.parent_path().string() + " does not exist\n");
  EXPECT_TRUE(dir.empty());
}

// An --out or --poster naming another format than the one written there (MP4, PNG) is
// refused before simulating: exit 2, one line, no file.
TEST(VideoCliMovie, NonMp4OutputOrNonPngPosterExits2AndLeavesNothing) {
  mg::video::testing::TempDir dir("video_cli_format");
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--out", (dir.path / "m.avi").string()},
        std::vector<std::string>{"--out", (dir.path / "m.mp4").string(), "--poster", (dir.path / "p.jpg").string()}}) {
    const Outcome e = run_movie(bad);
    EXPECT_EQ(e.status, 2) << mg::cli_test::shown(bad) << ": " << e.err;
    EXPECT_EQ(std::count(e.err.begin(), e.err.end(), '\n'), 1) << mg::cli_test::shown(bad) << ": " << e.err;
    EXPECT_NE(e.err.find("the file name must end in"), std::string::npos) << e.err;
    EXPECT_TRUE(dir.empty()) << mg::cli_test::shown(bad);
  }
}

TEST(VideoCliMovie, BadSizeColourOrCrfExit2WithOneLineAndNoFile) {
  mg::video::testing::TempDir dir("video_cli_bad");
  const std::string out = (dir.path / "m.mp4").string();
  const std::pair<const char*, const char*> flags[] = {{"--size", "12x12"}, {"--size", "1280"}, {"--color", "degree"},
                                                       {"--color", "rainbow"}, {"--crf", "60"}, {"--fps", "0"},
                                                       {"--preset", "warpspeed"}};
  for (const auto& [flag, value] : flags) {
    const std::string bad = std::string(flag) + " " + value;
    const Outcome r = run_movie({flag, value, "--out", out});
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << bad << ": " << r.err;
    EXPECT_TRUE(dir.empty()) << bad;
  }
}
