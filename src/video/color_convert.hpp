#pragma once
// RGBA -> YUV 4:2:0 planar, the colour conversion in front of the H.264 encoder, kept in its
// own unit so its cost can be measured apart from encoding (docs/video.md).
//
// Colours: ITU-R BT.601 matrix, limited ("TV", 16-235) range: libswscale's default and what
// the stream is tagged with (smpte170m), so players and our decoder invert it exactly.
// Sizes: 4:2:0 needs an even width and height. An odd-sized input is PADDED by one column
// and/or row that repeats the last one, so no rendered pixel is lost (321x241 -> 322x242).

#include <cstdint>
#include <memory>
#include <vector>

namespace mg::video {

// The next even number >= n (n >= 1).
constexpr int even_up(int n) { return n + (n & 1); }

// A YUV 4:2:0 planar picture of even size. Strides: y `width`, u and v `width / 2`.
struct Yuv420Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> y, u, v;
};

class RgbaToYuv420 {
 public:
  // `width` x `height` is the RGBA source size (any size >= 1); the output is even_up() of it.
  RgbaToYuv420(int width, int height);
  ~RgbaToYuv420();
  RgbaToYuv420(const RgbaToYuv420&) = delete;
  RgbaToYuv420& operator=(const RgbaToYuv420&) = delete;

  int source_width() const { return width_; }
  int source_height() const { return height_; }
  int out_width() const { return even_up(width_); }
  int out_height() const { return even_up(height_); }

  // Converts `rgba` (width*height*4 bytes, rows top-down, tightly packed) into `out`,
  // resizing its planes when needed (no allocation once sized).
  void convert(const std::uint8_t* rgba, Yuv420Image& out);

 private:
  struct Impl;
  int width_, height_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mg::video
