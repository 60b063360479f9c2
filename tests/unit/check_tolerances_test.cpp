// The tolerance file of a check folder: every key optional, strictly validated, one clear line
// naming file, line and key on any problem.
#include <gtest/gtest.h>

#include "check/check_tolerances.hpp"
#include "check_support.hpp"
#include "core/error.hpp"

namespace mg::check {
namespace {

using testing::one_line;

std::string error_of(const std::string& text) {
  try {
    parse_tolerances(text, "dir/check.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CheckTolerances, EmptyFileGivesTheDocumentedDefaults) {
  const Tolerances t = parse_tolerances("", "check.toml");
  EXPECT_EQ(t.image_size_px, 512);
  EXPECT_DOUBLE_EQ(t.yiq_threshold, 0.1);
  EXPECT_DOUBLE_EQ(t.max_diff_fraction, 1e-3);
  EXPECT_DOUBLE_EQ(t.max_diff_grain_fraction, 0.5);
  EXPECT_FALSE(t.include_antialiasing);
  EXPECT_DOUBLE_EQ(t.k1_abs, 1e-6);
  EXPECT_EQ(t.cluster_count_abs, 0);
  EXPECT_EQ(t.largest_cluster_abs, 0);
  EXPECT_EQ(t.shape_count_abs, 0);
}

TEST(CheckTolerances, EveryKeyIsRead) {
  const Tolerances t = parse_tolerances(
      "image_size_px = 256\nyiq_threshold = 0.2\nmax_diff_fraction = 0.01\nmax_diff_grain_fraction = 2\n"
      "include_antialiasing = true\n"
      "k1_abs = 0.05\nk2_abs = 1\ncluster_count_abs = 2\nlargest_cluster_abs = 3\nshape_count_abs = 4\n",
      "check.toml");
  EXPECT_EQ(t.image_size_px, 256);
  EXPECT_DOUBLE_EQ(t.yiq_threshold, 0.2);
  EXPECT_DOUBLE_EQ(t.max_diff_fraction, 0.01);
  EXPECT_DOUBLE_EQ(t.max_diff_grain_fraction, 2.0);
  EXPECT_TRUE(t.include_antialiasing);
  EXPECT_DOUBLE_EQ(t.k1_abs, 0.05);
  EXPECT_DOUBLE_EQ(t.k2_abs, 1.0);  // an integer is accepted for a real tolerance
  EXPECT_EQ(t.cluster_count_abs, 2);
  EXPECT_EQ(t.largest_cluster_abs, 3);
  EXPECT_EQ(t.shape_count_abs, 4);
}

TEST(CheckTolerances, UnknownKeyIsOneLineNamingFileLineAndKey) {
  const std::string e = error_of("yiq_threshold = 0.1\nmax_diff = 0.01\n");
  EXPECT_TRUE(one_line(e)) << e;
  EXPECT_NE(e.find("dir/check.toml:2: max_diff:"), std::string::npos) << e;
  EXPECT_NE(e.find("max_diff_fraction"), std::string::npos) << e;  // lists the known keys
}

TEST(CheckTolerances, WrongTypesAndRangesAreRejected) {
  EXPECT_NE(error_of("yiq_threshold = \"big\"").find("check.toml:1: yiq_threshold: must be a number (got \"big\")"),
            std::string::npos);
  EXPECT_NE(error_of("yiq_threshold = 1.5").find("yiq_threshold: must be >= 0 and <= 1 (got 1.5)"), std::string::npos);
  EXPECT_NE(error_of("max_diff_fraction = -0.1").find("max_diff_fraction: must be >="), std::string::npos);
  EXPECT_NE(error_of("cluster_count_abs = 1.5").find("cluster_count_abs: must be an integer (got 1.5)"),
            std::string::npos);
  EXPECT_NE(error_of("image_size_px = 8").find("image_size_px: must be >= 64 and <= 4096 (got 8)"), std::string::npos);
  EXPECT_NE(error_of("include_antialiasing = 1").find("must be true or false (got 1)"), std::string::npos);
  EXPECT_NE(error_of("[image]\nsize = 3").find("image: unknown key (allowed: "), std::string::npos);
}

TEST(CheckTolerances, SyntaxErrorNamesTheLine) {
  const std::string e = error_of("k1_abs = 0.1\nk2_abs = = 2\n");
  EXPECT_TRUE(one_line(e)) << e;
  EXPECT_EQ(e.rfind("dir/check.toml:2:", 0), 0u) << e;
}

TEST(CheckTolerances, FolderWithoutFileUsesDefaultsAndWithFileReadsIt) {
  testing::TempDir dir;
  EXPECT_EQ(load_tolerances(dir.path()).image_size_px, 512);
  testing::write_text(dir.path() / "check.toml", "image_size_px = 128\n");
  EXPECT_EQ(load_tolerances(dir.path()).image_size_px, 128);
}

}  // namespace
}  // namespace mg::check
