// A check folder's scenes: every *.toml but check.toml and hidden files, sorted; goldens
// beside each config as NAME.golden.png and NAME.golden.json.
#include <gtest/gtest.h>

#include "check/check_cases.hpp"
#include "check_support.hpp"
#include "core/error.hpp"

namespace mg::check {
namespace {

TEST(CheckCases, FindsSceneConfigsSortedSkippingTheToleranceFileAndOthers) {
  testing::TempDir dir;
  for (const char* f : {"b.toml", "a.toml", "check.toml", ".a.toml.tmp.1.toml", "notes.txt", "a.golden.json"})
    testing::write_text(dir.path() / f, "");
  std::filesystem::create_directory(dir.path() / "sub.toml");  // a folder, not a config
  const auto cases = find_cases(dir.path());
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(cases[0].name, "a");
  EXPECT_EQ(cases[1].name, "b");
  EXPECT_EQ(cases[0].config, dir.path() / "a.toml");
  EXPECT_EQ(cases[0].golden_png, dir.path() / "a.golden.png");
  EXPECT_EQ(cases[0].golden_json, dir.path() / "a.golden.json");
}

TEST(CheckCases, NotAFolderAndEmptyFolderAreOneLineInputErrors) {
  testing::TempDir dir;
  try {
    find_cases(dir.path() / "nope");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_TRUE(testing::one_line(e.what()));
    EXPECT_NE(std::string(e.what()).find("nope: not a folder"), std::string::npos) << e.what();
  }
  testing::write_text(dir.path() / "check.toml", "");
  try {
    find_cases(dir.path());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no scene config"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mg::check
