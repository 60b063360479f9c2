// GL-free tests of the renderer's image layer: PNG files and the perceptual comparison.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "render/image/image.hpp"
#include "render/image/image_compare.hpp"

namespace mg::render {
namespace {

std::filesystem::path scratch_dir() {
  const auto dir = std::filesystem::path(MAGRAINS_BINARY).parent_path() / "test-output" / "render-unit";
  std::filesystem::create_directories(dir);
  return dir;
}

Image gradient(int w, int h, std::uint8_t alpha) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      auto* p = img.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x * 255 / (w - 1));
      p[1] = static_cast<std::uint8_t>(y * 255 / (h - 1));
      p[2] = static_cast<std::uint8_t>((x * 7 + y * 13) % 256);
      p[3] = alpha;
    }
  return img;
}

TEST(RenderPng, RgbRoundTripIsExactAndRowZeroIsTheTop) {
  const Image img = gradient(37, 21, 255);
  const auto path = scratch_dir() / "rgb.png";
  write_png(path, img);
  const Image back = read_png(path);
  ASSERT_EQ(back.width, 37);
  ASSERT_EQ(back.height, 21);
  EXPECT_EQ(back.rgba, img.rgba);
  EXPECT_EQ(back.pixel(0, 0)[1], 0);     // green grows downwards: 0 in row 0
  EXPECT_EQ(back.pixel(0, 20)[1], 255);
}

TEST(RenderPng, RgbaRoundTripKeepsAlpha) {
  Image img = gradient(16, 16, 128);
  img.pixel(3, 4)[3] = 0;
  const auto path = scratch_dir() / "rgba.png";
  write_png(path, img, PngOptions{true, false});
  EXPECT_EQ(read_png(path).rgba, img.rgba);
}

TEST(RenderPng, FileCarriesAnSrgbChunk) {
  const auto path = scratch_dir() / "srgb.png";
  write_png(path, gradient(8, 8, 255));
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(bytes.find("sRGB"), std::string::npos);
}

TEST(RenderPng, UnwritablePathThrowsRuntimeFailureAndLeavesNothing) {
  const auto path = scratch_dir() / "no_such_dir" / "x.png";
  EXPECT_THROW(write_png(path, gradient(8, 8, 255)), RuntimeFailure);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(RenderPng, ReadingANonPngThrowsInputErrorNamingTheFile) {
  const auto path = scratch_dir() / "not_a.png";
  std::ofstream(path) << "this is text, not a PNG\n";
  try {
    read_png(path);
    FAIL() << "read a text file as PNG";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not_a.png"), std::string::npos) << e.what();
  }
}

TEST(RenderCompare, IdenticalImagesHaveNoDifference) {
  const Image img = gradient(40, 30, 255);
  const CompareResult r = compare_images(img, img);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.differing_pixels, 0);
  EXPECT_EQ(r.max_delta, 0.0);
}

// A 10 x 10 block turned from white to black: exactly its 100 pixels differ (its border
// pixels are not mistaken for anti-aliasing: each sits next to flat regions of two values).
TEST(RenderCompare, ABlackBlockOnWhiteCountsItsPixels) {
  Image a(50, 50), b(50, 50);
  std::fill(a.rgba.begin(), a.rgba.end(), 255);
  b = a;
  for (int y = 20; y < 30; ++y)
    for (int x = 20; x < 30; ++x) b.pixel(x, y)[0] = b.pixel(x, y)[1] = b.pixel(x, y)[2] = 0;
  CompareOptions o;
  o.max_differing_fraction = 0.01;
  const CompareResult r = compare_images(b, a, o);
  EXPECT_EQ(r.differing_pixels + r.antialiased_pixels, 100);
  EXPECT_GE(r.differing_pixels, 64);  // the block's interior at least
  EXPECT_FALSE(r.passed);             // 100/2500 = 4 % > 1 %
  // Black vs white differs in Y only: sqrt(0.5053 * 255^2 / 35215) = 0.9659 of the largest
  // YIQ distance (35215, reached between saturated hues).
  EXPECT_NEAR(r.max_delta, std::sqrt(0.5053 * 255.0 * 255.0 / 35215.0), 1e-6);
  EXPECT_EQ(r.diff.pixel(25, 25)[0], 230);  // red in the diff
  EXPECT_EQ(r.diff.pixel(25, 25)[1], 0);
}

TEST(RenderCompare, BelowThresholdChangesPass) {
  Image a = gradient(30, 30, 255), b = a;
  for (std::size_t i = 0; i < b.rgba.size(); i += 4) b.rgba[i] = static_cast<std::uint8_t>(std::min(255, b.rgba[i] + 2));
  EXPECT_EQ(compare_images(b, a).differing_pixels, 0);  // +2 levels of red: delta ~0.01 < 0.1
}

TEST(RenderCompare, DifferentSizesFail) {
  const CompareResult r = compare_images(gradient(10, 10, 255), gradient(10, 11, 255));
  EXPECT_FALSE(r.same_size);
  EXPECT_FALSE(r.passed);
}

TEST(RenderImage, CropClipsToTheSource) {
  const Image img = gradient(20, 10, 255);
  const Image c = crop(img, 15, 5, 10, 10);
  EXPECT_EQ(c.width, 5);
  EXPECT_EQ(c.height, 5);
  EXPECT_EQ(c.pixel(0, 0)[0], img.pixel(15, 5)[0]);
}

}  // namespace
}  // namespace mg::render
