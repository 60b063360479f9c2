#pragma once
// Helpers shared by the video tests: synthetic frames, PSNR, MP4 box walking, temp dirs.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace mg::video::testing {

// Frame i of a test movie, like a rendered scene: a dark arena with a soft radial
// gradient and 14 coloured anti-aliased disks (radius h/14 px) drifting a few px per
// frame, alpha 255.
inline std::vector<std::uint8_t> synthetic_frame(int i, int w, int h) {
  static const std::uint8_t palette[7][3] = {{230, 80, 60},  {70, 160, 230}, {240, 200, 60}, {90, 200, 120},
                                             {200, 90, 200}, {240, 240, 240}, {60, 200, 200}};
  std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * h * 4);
  const double r = std::max(2.0, h / 14.0);
  double cx[14], cy[14];
  for (int k = 0; k < 14; ++k) {
    const double a = 0.45 * k + 0.05 * i * (1 + k % 3);
    cx[k] = w * (0.5 + 0.35 * std::cos(a) * (0.4 + 0.04 * k));
    cy[k] = h * (0.5 + 0.35 * std::sin(1.3 * a) * (0.4 + 0.04 * k));
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double dx = (x - 0.5 * w) / w, dy = (y - 0.5 * h) / h;
      double c[3] = {28 + 30 * (0.5 - dx * dx - dy * dy), 30 + 30 * (0.5 - dx * dx - dy * dy), 40 + 20 * (0.5 - dx * dx)};
      for (int k = 0; k < 14; ++k) {
        const double d = std::hypot(x + 0.5 - cx[k], y + 0.5 - cy[k]);
        const double cover = std::clamp(r - d + 0.5, 0.0, 1.0);  // 1-px anti-aliased edge
        for (int ch = 0; ch < 3; ++ch) c[ch] += cover * (palette[k % 7][ch] - c[ch]);
      }
      std::uint8_t* p = &px[(static_cast<std::size_t>(y) * w + x) * 4];
      for (int ch = 0; ch < 3; ++ch) p[ch] = static_cast<std::uint8_t>(std::lround(std::clamp(c[ch], 0.0, 255.0)));
      p[3] = 255;
    }
  return px;
}

// PSNR in dB over R, G, B of the top-left w x h of `b` (stride bw) against `a` (w x h).
inline double psnr_rgb(const std::vector<std::uint8_t>& a, int w, int h,
                       const std::vector<std::uint8_t>& b, int bw) {
  double se = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        const double d = double(a[(std::size_t(y) * w + x) * 4 + c]) - b[(std::size_t(y) * bw + x) * 4 + c];
        se += d * d;
      }
  const double mse = se / (3.0 * w * h);
  return mse == 0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
}

// The types of the top-level boxes ("atoms") of an MP4 file, in file order.
inline std::vector<std::string> top_level_boxes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> types;
  std::size_t at = 0;
  while (at + 8 <= bytes.size()) {
    std::uint64_t size = (std::uint64_t(bytes[at]) << 24) | (bytes[at + 1] << 16) | (bytes[at + 2] << 8) | bytes[at + 3];
    types.emplace_back(reinterpret_cast<const char*>(&bytes[at + 4]), 4);
    if (size == 1 && at + 16 <= bytes.size()) {  // 64-bit size follows the type
      size = 0;
      for (int k = 0; k < 8; ++k) size = (size << 8) | bytes[at + 8 + k];
    }
    if (size == 0) break;  // box extends to the end of the file
    if (size < 8) return {"<corrupt>"};
    at += size;
  }
  return types;
}

// A fresh, empty folder under the system temp dir, removed with the object.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name)
      : path(std::filesystem::temp_directory_path() / (name + "." + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  bool empty() const { return std::filesystem::is_empty(path); }
};

}  // namespace mg::video::testing
