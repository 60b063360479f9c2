// RGBA -> YUV420P (BT.601 limited range) against the textbook formulas.
#include <gtest/gtest.h>

#include <cmath>

#include "video/color_convert.hpp"

using namespace mg::video;

// A uniform colour converts to Y = 16 + 219 (0.299 R + 0.587 G + 0.114 B)/255 and
// Cb/Cr = 128 + 224 (B-Y' or R-Y')/(1.772 or 1.402)/255, each within 1 code value.
TEST(VideoColorConvert, UniformColourMatchesBt601LimitedRangeWithinOneCode) {
  const int w = 8, h = 6;
  for (auto [r, g, b] : {std::array<int, 3>{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {30, 144, 200}, {255, 255, 255}, {0, 0, 0}}) {
    std::vector<std::uint8_t> px(w * h * 4);
    for (int i = 0; i < w * h; ++i) {
      px[4 * i] = r, px[4 * i + 1] = g, px[4 * i + 2] = b, px[4 * i + 3] = 255;
    }
    RgbaToYuv420 conv(w, h);
    Yuv420Image yuv;
    conv.convert(px.data(), yuv);
    const double yl = 0.299 * r + 0.587 * g + 0.114 * b;
    const double y = 16 + 219 * yl / 255, cb = 128 + 224 * (b - yl) / 1.772 / 255,
                 cr = 128 + 224 * (r - yl) / 1.402 / 255;
    EXPECT_NEAR(yuv.y[w + 3], y, 1.0) << r << "," << g << "," << b;
    EXPECT_NEAR(yuv.u[5], cb, 1.0) << r << "," << g << "," << b;
    EXPECT_NEAR(yuv.v[5], cr, 1.0) << r << "," << g << "," << b;
  }
}

// Odd size 5x3 -> 6x4 planes; the padded luma column and row repeat the last real ones.
TEST(VideoColorConvert, OddSizePaddedByRepeatingLastColumnAndRow) {
  const int w = 5, h = 3;
  std::vector<std::uint8_t> px(w * h * 4, 255);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) px[(y * w + x) * 4 + 1] = static_cast<std::uint8_t>(40 * x + 50 * y);
  RgbaToYuv420 conv(w, h);
  Yuv420Image yuv;
  conv.convert(px.data(), yuv);
  ASSERT_EQ(yuv.width, 6);
  ASSERT_EQ(yuv.height, 4);
  ASSERT_EQ(yuv.u.size(), 6u);
  for (int y = 0; y < h; ++y) EXPECT_EQ(yuv.y[y * 6 + 5], yuv.y[y * 6 + 4]);
  for (int x = 0; x < 6; ++x) EXPECT_EQ(yuv.y[3 * 6 + x], yuv.y[2 * 6 + x]);
  EXPECT_NE(yuv.y[0], yuv.y[4]);  // the gradient is there: the test can see a wrong copy
}
