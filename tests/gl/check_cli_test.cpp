// `magrains check` as a user meets it: exit status 0 only when all pass, 1 when some fail or
// miss a golden, 2 for bad input; every problem one clear line; goldens only with --update.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../unit/check_support.hpp"
#include "../unit/cli_support.hpp"

namespace mg::check {
namespace {

using CliRun = ChildResult;  // status, stdout in out, stderr in err

CliRun magrains_check(std::vector<std::string> args) {
  args.insert(args.begin(), "check");
  args.push_back("--quiet");
  ChildCommand c = cli_test::magrains_command(args);
  c.out = ChildStream::capture();
  return run_child(c);
}

// A folder holding one short scene (a copy of a golden scene's config, without goldens).
std::filesystem::path scene_folder(const testing::TempDir& tmp) {
  const std::filesystem::path dir = tmp.path() / "scenes";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(std::filesystem::path(MAGRAINS_SOURCE_DIR) / "tests/golden/scenes/dd_seed.toml",
                             dir / "dd_seed.toml");
  return dir;
}

TEST(CheckCli, MissingGoldenExitsOneAndCreatesNothingUpdateThenPasses) {
  testing::TempDir tmp;
  const auto dir = scene_folder(tmp);
  CliRun r = magrains_check({dir.string()});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("MISSING   dd_seed: missing golden"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "dd_seed.golden.png"));

  r = magrains_check({dir.string(), "--update"});
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("NEW       dd_seed"), std::string::npos) << r.out;
  r = magrains_check({dir.string(), "--update"});
  EXPECT_NE(r.out.find("UNCHANGED dd_seed"), std::string::npos) << r.out;

  r = magrains_check({dir.string(), "--jobs", "2", "--report", (tmp.path() / "r.md").string()});
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("PASS      dd_seed"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(tmp.path() / "r.md"));
}

TEST(CheckCli, UnreadableGoldenPngExitsTwoWithOneLineNamingIt) {
  testing::TempDir tmp;
  const auto dir = scene_folder(tmp);
  ASSERT_EQ(magrains_check({dir.string(), "--update"}).status, 0);
  testing::write_text(dir / "dd_seed.golden.png", "\x89PNG broken");
  const CliRun r = magrains_check({dir.string()});
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.out.find("ERROR     dd_seed: " + (dir / "dd_seed.golden.png").string() + ": "), std::string::npos)
      << r.out;
}

// Bad input is reported before anything is simulated: one line on stderr, exit status 2.
TEST(CheckCli, BadInputIsOneLineAndExitStatusTwo) {
  testing::TempDir tmp;
  const auto dir = scene_folder(tmp);
  auto expect_one_line = [&](const std::vector<std::string>& args, const std::string& text) {
    const CliRun r = magrains_check(args);
    EXPECT_EQ(r.status, 2) << cli_test::shown(args) << ": " << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << cli_test::shown(args) << ": " << r.err;  // exactly one line
    EXPECT_NE(r.err.find(text), std::string::npos) << cli_test::shown(args) << ": " << r.err;
  };
  expect_one_line({(tmp.path() / "nowhere").string()}, "nowhere: not a folder of scene configs");
  expect_one_line({dir.string(), "--report", "r.pdf"}, "--report r.pdf: the report must end in .html");
  testing::write_text(dir / "check.toml", "yiq_threshold = 2\n");
  expect_one_line({dir.string()}, "check.toml:1: yiq_threshold: must be >= 0 and <= 1 (got 2)");
  std::filesystem::remove(dir / "check.toml");
  testing::write_text(dir / "bad.toml", "[scene]\nmixture = \"XX\"\n");
  expect_one_line({dir.string()}, "bad.toml:2");
}

}  // namespace
}  // namespace mg::check
