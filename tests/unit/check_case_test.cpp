// Judging one scene against its goldens, on software-drawn pictures (no GL): the verdicts,
// one clear line per problem, the evidence files and --update. The scale mirrors the default
// arena drawn at 512 px: about 10.6 px per d, so a grain is a disk of radius 5.3 px.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "check/check_case.hpp"
#include "check/check_image.hpp"
#include "check_support.hpp"
#include "render/image/image.hpp"

namespace mg::check {
namespace {

using render::Image;
using testing::one_line;

constexpr int kSize = 512;
constexpr double kPxPerD = 10.6;
constexpr double kRadiusPx = 0.5 * kPxPerD;
constexpr double kGrainAreaPx = 3.14159265358979 * kRadiusPx * kRadiusPx;  // 88 px

struct Disk {
  double x_px, y_px;
};

// Disks with a dark outline on a light floor, 4x4 supersampled: edges anti-aliased like MSAA.
// The disks must not overlap.
Image draw(const std::vector<Disk>& disks, int size = kSize) {
  Image img(size, size);
  const unsigned char floor[3] = {245, 243, 240}, fill[3] = {0, 114, 178}, line[3] = {0, 70, 110};
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      unsigned char* p = img.pixel(x, y);
      p[0] = floor[0], p[1] = floor[1], p[2] = floor[2], p[3] = 255;
    }
  for (const Disk& d : disks) {
    const int x0 = std::max(0, static_cast<int>(d.x_px - kRadiusPx) - 1);
    const int x1 = std::min(size - 1, static_cast<int>(d.x_px + kRadiusPx) + 1);
    const int y0 = std::max(0, static_cast<int>(d.y_px - kRadiusPx) - 1);
    const int y1 = std::min(size - 1, static_cast<int>(d.y_px + kRadiusPx) + 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        double acc[3] = {0, 0, 0};
        for (int sy = 0; sy < 4; ++sy)
          for (int sx = 0; sx < 4; ++sx) {
            const double r = std::hypot(x + (sx + 0.5) / 4 - d.x_px, y + (sy + 0.5) / 4 - d.y_px);
            const unsigned char* c = r > kRadiusPx ? floor : r > kRadiusPx - 0.6 ? line : fill;
            for (int k = 0; k < 3; ++k) acc[k] += c[k] / 16.0;
          }
        unsigned char* p = img.pixel(x, y);
        for (int k = 0; k < 3; ++k) p[k] = static_cast<unsigned char>(std::lround(acc[k]));
      }
  }
  return img;
}

std::vector<Disk> scene() {
  std::vector<Disk> d;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) d.push_back({100.3 + 60 * i, 90.7 + 55 * j + 7 * (i % 2)});
  return d;
}

Figures figures() {
  Figures f;
  f.k1 = 1.5;
  f.cluster_count = 36;
  f.largest_cluster = 1;
  f.shape_counts[0] = 36;
  return f;
}

struct Folder {
  testing::TempDir tmp;
  CheckCase c = case_for(tmp.path(), "scene");
  JudgeOptions options{tmp.path() / "out", false, "magrains check DIR --update"};
  void write_goldens(const Image& img, const Figures& f) {
    render::write_png(c.golden_png, img);
    testing::write_text(c.golden_json, golden_json_text(f));
  }
};

TEST(CheckCase, UnchangedPicturePassesAndLeavesNoEvidence) {
  Folder f;
  f.write_goldens(draw(scene()), figures());
  const CaseReport r = judge_case(f.c, figures(), draw(scene()), kGrainAreaPx, Tolerances{}, f.options);
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_TRUE(r.messages.empty());
  EXPECT_FALSE(std::filesystem::exists(actual_png_path(f.options.out_dir, "scene")));
  EXPECT_EQ(r.image_summary.rfind("0 of 262144 pixels differ", 0), 0u) << r.image_summary;
}

// A grain moved by 0.5 d (5.3 px): about 3.8 r^2 = 107 px of the disk change colour, beyond
// the default limit of half a grain (44 px). The diff's red pixels sit on the grain.
TEST(CheckCase, GrainMovedByHalfADiameterFailsAndTheDiffMarksIt) {
  Folder f;
  f.write_goldens(draw(scene()), figures());
  std::vector<Disk> moved = scene();
  const Disk before = moved[14];
  moved[14].x_px += 0.5 * kPxPerD;
  const CaseReport r = judge_case(f.c, figures(), draw(moved), kGrainAreaPx, Tolerances{}, f.options);
  ASSERT_EQ(r.verdict, Verdict::Fail);
  ASSERT_EQ(r.messages.size(), 1u);
  EXPECT_TRUE(one_line(r.messages[0]));
  EXPECT_EQ(r.messages[0].rfind("picture: ", 0), 0u) << r.messages[0];
  ASSERT_TRUE(std::filesystem::exists(r.diff_png));
  EXPECT_TRUE(std::filesystem::exists(r.actual_png));
  EXPECT_TRUE(std::filesystem::exists(figures_txt_path(f.options.out_dir, "scene")));
  const Image diff = render::read_png(r.diff_png);
  long red = 0, red_near = 0;
  const double cx = before.x_px + 0.25 * kPxPerD, cy = before.y_px;  // midway
  for (int y = 0; y < diff.height; ++y)
    for (int x = 0; x < diff.width; ++x) {
      const unsigned char* p = diff.pixel(x, y);
      if (p[0] > 200 && p[1] < 40 && p[2] < 40) {
        ++red;
        if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) < 1.0 * kPxPerD) ++red_near;
      }
    }
  EXPECT_GT(red, 44);
  EXPECT_EQ(red_near, red);  // every red pixel within 1 d of the moved grain
}

// One grain shifted by a single pixel: only its anti-aliased rim changes; the pixels that
// change beyond the YIQ threshold are recognised as anti-aliasing or stay under the limit.
TEST(CheckCase, OnePixelShiftOfAnEdgePasses) {
  Folder f;
  f.write_goldens(draw(scene()), figures());
  std::vector<Disk> shifted = scene();
  shifted[14].x_px += 1.0;
  const CaseReport r = judge_case(f.c, figures(), draw(shifted), kGrainAreaPx, Tolerances{}, f.options);
  EXPECT_EQ(r.verdict, Verdict::Pass) << (r.messages.empty() ? "" : r.messages[0]);
  // The shift is seen, though: the comparison is not blind.
  const auto cmp = render::compare_images(draw(shifted), draw(scene()), compare_options(Tolerances{}, kSize, kSize, kGrainAreaPx));
  EXPECT_GT(cmp.differing_pixels + cmp.antialiased_pixels, 0);
}

TEST(CheckCase, MissingGoldenIsOneLineNamingBothFilesAndTheUpdateCommand) {
  Folder f;
  const CaseReport r = judge_case(f.c, figures(), draw(scene()), kGrainAreaPx, Tolerances{}, f.options);
  EXPECT_EQ(r.verdict, Verdict::Missing);
  ASSERT_EQ(r.messages.size(), 1u);
  EXPECT_TRUE(one_line(r.messages[0]));
  EXPECT_NE(r.messages[0].find("missing golden " + f.c.golden_png.string() + " and " + f.c.golden_json.string()),
            std::string::npos)
      << r.messages[0];
  EXPECT_NE(r.messages[0].find("magrains check DIR --update"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(f.c.golden_png));  // never created without --update
  EXPECT_TRUE(std::filesystem::exists(r.actual_png));
  EXPECT_EQ(exit_status({r}), 1);
}

TEST(CheckCase, MissingFiguresGoldenAloneIsNamed) {
  Folder f;
  render::write_png(f.c.golden_png, draw(scene()));
  const CaseReport r = judge_case(f.c, figures(), draw(scene()), kGrainAreaPx, Tolerances{}, f.options);
  EXPECT_EQ(r.verdict, Verdict::Missing);
  ASSERT_EQ(r.messages.size(), 1u);
  EXPECT_NE(r.messages[0].find("missing golden " + f.c.golden_json.string() + " (create"), std::string::npos)
      << r.messages[0];
}

TEST(CheckCase, UnreadablePngIsOneLineNamingTheFileAndExitStatusTwo) {
  Folder f;
  testing::write_text(f.c.golden_png, "this is not a PNG file");
  testing::write_text(f.c.golden_json, golden_json_text(figures()));
  const CaseReport r = judge_case(f.c, figures(), draw(scene()), kGrainAreaPx, Tolerances{}, f.options);
  EXPECT_EQ(r.verdict, Verdict::Error);
  ASSERT_EQ(r.messages.size(), 1u);
  EXPECT_TRUE(one_line(r.messages[0]));
  EXPECT_EQ(r.messages[0].rfind(f.c.golden_png.string() + ": not a readable PNG", 0), 0u) << r.messages[0];
  EXPECT_EQ(exit_status({r}), 2);
}

TEST(CheckCase, GoldenOfAnotherSizeIsOneLineGivingBothSizes) {
  Folder f;
  f.write_goldens(draw(scene(), 256), figures());
  const CaseReport r = judge_case(f.c, figures(), draw(scene()), kGrainAreaPx, Tolerances{}, f.options);
  EXPECT_EQ(r.verdict, Verdict::Fail);
  ASSERT_EQ(r.messages.size(), 1u);
  EXPECT_TRUE(one_line(r.messages[0]));
  EXPECT_NE(r.messages[0].find(f.c.golden_png.string() + ": golden is 256x256 pixels, the picture is 512x512"),
            std::string::npos)
      << r.messages[0];
  EXPECT_TRUE(r.diff_png.empty());
}

TEST(CheckCase, DifferentFiguresFailWithTheTableWritten) {
  Folder f;
  f.write_goldens(draw(scene()), figures());
  Figures other = figures();
  other.largest_cluster = 2;
  const CaseReport r = judge_case(f.c, other, draw(scene()), kGrainAreaPx, Tolerances{}, f.options);
  EXPECT_EQ(r.verdict, Verdict::Fail);
  ASSERT_EQ(r.messages.size(), 1u);
  EXPECT_EQ(r.messages[0], "figures: largest cluster 1 -> 2 (+-0)");
  const std::string table = testing::read_text(figures_txt_path(f.options.out_dir, "scene"));
  EXPECT_NE(table.find("largest cluster"), std::string::npos);
  EXPECT_NE(table.find("DIFFERS"), std::string::npos);
}

TEST(CheckCase, UpdateCreatesKeepsAndReplacesGoldensSayingWhich) {
  Folder f;
  f.options.update = true;
  CaseReport r = judge_case(f.c, figures(), draw(scene()), kGrainAreaPx, Tolerances{}, f.options);
  EXPECT_EQ(r.verdict, Verdict::Created);
  ASSERT_TRUE(std::filesystem::exists(f.c.golden_png));
  ASSERT_TRUE(std::filesystem::exists(f.c.golden_json));
  const auto stamp = std::filesystem::last_write_time(f.c.golden_png);

  r = judge_case(f.c, figures(), draw(scene()), kGrainAreaPx, Tolerances{}, f.options);
  EXPECT_EQ(r.verdict, Verdict::Unchanged);
  EXPECT_EQ(std::filesystem::last_write_time(f.c.golden_png), stamp);  // not rewritten

  std::vector<Disk> moved = scene();
  moved[3].y_px += 6;
  r = judge_case(f.c, figures(), draw(moved), kGrainAreaPx, Tolerances{}, f.options);
  EXPECT_EQ(r.verdict, Verdict::Changed);
  ASSERT_FALSE(r.messages.empty());
  EXPECT_EQ(r.messages[0].rfind("picture: ", 0), 0u);  // says what changed

  f.options.update = false;
  EXPECT_EQ(judge_case(f.c, figures(), draw(moved), kGrainAreaPx, Tolerances{}, f.options).verdict, Verdict::Pass);
}

TEST(CheckCase, EvidenceOfAnEarlierFailureIsRemovedOncePassing) {
  Folder f;
  f.write_goldens(draw(scene()), figures());
  std::vector<Disk> moved = scene();
  moved[0].x_px += 8;
  judge_case(f.c, figures(), draw(moved), kGrainAreaPx, Tolerances{}, f.options);
  ASSERT_TRUE(std::filesystem::exists(actual_png_path(f.options.out_dir, "scene")));
  judge_case(f.c, figures(), draw(scene()), kGrainAreaPx, Tolerances{}, f.options);
  EXPECT_FALSE(std::filesystem::exists(actual_png_path(f.options.out_dir, "scene")));
  EXPECT_FALSE(std::filesystem::exists(diff_png_path(f.options.out_dir, "scene")));
}

}  // namespace
}  // namespace mg::check
