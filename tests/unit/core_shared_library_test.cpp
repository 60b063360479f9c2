// The GL stack and FFmpeg are opened at their first use (core/shared_library.hpp): a command
// that neither draws nor films starts without them, and one that needs a missing library
// says which, and which Debian package installs it, in one line (exit status 1).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "core/shared_library.hpp"
#include "sweep_support.hpp"

namespace mg {
namespace {
namespace fs = std::filesystem;

TEST(SharedLibrary, AMissingLibraryIsNamedWithItsPackage) {
  try {
    open_shared_library("libmagrains-absent.so.7", "libmagrains-absent7");
    FAIL() << "opened a library that does not exist";
  } catch (const RuntimeFailure& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cannot load libmagrains-absent.so.7"), std::string::npos) << m;
    EXPECT_NE(m.find("): install the Debian package libmagrains-absent7"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

TEST(SharedLibrary, AMissingFunctionIsNamed) {
  void* libc = open_shared_library("libc.so.6", "libc6");
  EXPECT_NE(shared_library_symbol(libc, "strlen", "libc.so.6", "libc6"), nullptr);
  try {
    shared_library_symbol(libc, "magrains_no_such_function", "libc.so.6", "libc6");
    FAIL() << "found a function that does not exist";
  } catch (const RuntimeFailure& e) {
    EXPECT_EQ(std::string(e.what()), "libc.so.6 has no function magrains_no_such_function: install "
                                     "the Debian package libc6 (a version that provides it)");
  }
}

using sweep::test::Exec;

// The binary run with LD_LIBRARY_PATH=`libs`, where `libs` holds one-byte files named as the
// libraries to break: the dynamic loader takes them and refuses them ("file too short").
Exec run_with_broken(const fs::path& libs, const std::vector<std::string>& args) {
  return sweep::test::run_binary(args, {{"LD_LIBRARY_PATH", libs.string()}});
}

class BrokenLibraries : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("magrains-shared-library-test." + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "libs");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void make_broken(const std::string& soname) { std::ofstream(dir_ / "libs" / soname).put('\0'); }
  fs::path dir_;
};

// Debian 12's sonames (src/video/av_api.cpp takes FFmpeg's from its headers).
TEST_F(BrokenLibraries, CommandsThatNeitherDrawNorFilmDoNotLoadThem) {
  for (const char* soname : {"libOSMesa.so.8", "libavcodec.so.59", "libavformat.so.59",
                             "libavutil.so.57", "libswscale.so.6"})
    make_broken(soname);
  const Exec version = run_with_broken(dir_ / "libs", {"--version"});
  EXPECT_EQ(version.status, 0) << version.err;
  const fs::path run = dir_ / "run";
  const Exec r = run_with_broken(dir_ / "libs",
                                 {"run", "--set", "scene.n_grains=20", "--set", "stop.t_max_s=0.2", "--out", run.string()});
  EXPECT_EQ(r.status, 0) << r.err;
  const Exec refused = run_with_broken(dir_ / "libs", {"run", "--set", "scene.bogus=1"});
  EXPECT_EQ(refused.status, kExitInputError) << refused.err;

  // Drawing needs libOSMesa: one line, naming it and its package.
  const Exec render = run_with_broken(dir_ / "libs", {"render", run.string(), "--out", (dir_ / "a.png").string()});
  EXPECT_EQ(render.status, kExitRuntimeFailure);
  EXPECT_EQ(std::count(render.err.begin(), render.err.end(), '\n'), 1) << render.err;
  EXPECT_NE(render.err.find("cannot load libOSMesa.so.8"), std::string::npos) << render.err;
  EXPECT_NE(render.err.find(": reinstall the Debian package libosmesa6"), std::string::npos) << render.err;
  EXPECT_FALSE(fs::exists(dir_ / "a.png"));
}

TEST_F(BrokenLibraries, FilmingNamesTheMissingFfmpegLibrary) {
  make_broken("libavutil.so.57");
  const fs::path out = dir_ / "m.mp4";
  const Exec movie = run_with_broken(dir_ / "libs", {"movie", "--set", "scene.n_grains=20", "--set", "stop.t_max_s=0.2",
                                                    "--size", "64x64", "--out", out.string()});
  EXPECT_EQ(movie.status, kExitRuntimeFailure);
  EXPECT_EQ(std::count(movie.err.begin(), movie.err.end(), '\n'), 1) << movie.err;
  EXPECT_NE(movie.err.find("cannot load libavutil.so.57"), std::string::npos) << movie.err;
  EXPECT_NE(movie.err.find(": reinstall the Debian package libavutil57"), std::string::npos) << movie.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace mg
