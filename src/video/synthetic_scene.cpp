#include "video/synthetic_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace mg::video {

SyntheticScene::SyntheticScene(int width, int height, int grains, std::uint64_t seed)
    : width_(width), height_(height) {
  arena_px_ = 0.48 * std::min(width, height);
  radius_px_ = std::max(2.0, arena_px_ / 45.0);
  Rng rng(seed);
  const std::uint8_t palette[2][3] = {{220, 70, 60}, {60, 140, 230}};  // two dipole types
  for (int i = 0; i < grains; ++i) {
    const double a = rng.uniform(0, 6.283185307179586);
    const double r = (arena_px_ - radius_px_) * std::sqrt(rng.uniform01());
    const double speed = rng.uniform(0.5, 3.0), heading = rng.uniform(0, 6.283185307179586);
    const auto* c = palette[i % 2];
    disks_.push_back({0.5 * width + r * std::cos(a), 0.5 * height + r * std::sin(a),
                      speed * std::cos(heading), speed * std::sin(heading), c[0], c[1], c[2]});
  }
  background_.resize(static_cast<std::size_t>(width) * height * 4);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double d = std::hypot(x + 0.5 - 0.5 * width, y + 0.5 - 0.5 * height);
      const double inside = std::clamp(arena_px_ - d + 0.5, 0.0, 1.0);
      std::uint8_t* p = &background_[(static_cast<std::size_t>(y) * width + x) * 4];
      const double shade = 1.0 - 0.25 * d / arena_px_;
      p[0] = static_cast<std::uint8_t>(18 + inside * 40 * shade);
      p[1] = static_cast<std::uint8_t>(18 + inside * 44 * shade);
      p[2] = static_cast<std::uint8_t>(22 + inside * 52 * shade);
      p[3] = 255;
    }
}

void SyntheticScene::next(std::vector<std::uint8_t>& rgba) {
  rgba.resize(background_.size());
  std::memcpy(rgba.data(), background_.data(), background_.size());
  const double cx = 0.5 * width_, cy = 0.5 * height_, rmax = arena_px_ - radius_px_;
  for (Disk& k : disks_) {
    k.x += k.vx;
    k.y += k.vy;
    const double dx = k.x - cx, dy = k.y - cy, d = std::hypot(dx, dy);
    if (d > rmax) {  // reflect the velocity on the wall's normal
      const double nx = dx / d, ny = dy / d, vn = k.vx * nx + k.vy * ny;
      k.vx -= 2 * vn * nx;
      k.vy -= 2 * vn * ny;
      k.x = cx + nx * rmax;
      k.y = cy + ny * rmax;
    }
    const int x0 = std::max(0, static_cast<int>(k.x - radius_px_ - 1));
    const int x1 = std::min(width_ - 1, static_cast<int>(k.x + radius_px_ + 1));
    const int y0 = std::max(0, static_cast<int>(k.y - radius_px_ - 1));
    const int y1 = std::min(height_ - 1, static_cast<int>(k.y + radius_px_ + 1));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double cover = std::clamp(radius_px_ - std::hypot(x + 0.5 - k.x, y + 0.5 - k.y) + 0.5, 0.0, 1.0);
        if (cover <= 0) continue;
        std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * width_ + x) * 4];
        p[0] = static_cast<std::uint8_t>(p[0] + cover * (k.r - p[0]));
        p[1] = static_cast<std::uint8_t>(p[1] + cover * (k.g - p[1]));
        p[2] = static_cast<std::uint8_t>(p[2] + cover * (k.b - p[2]));
      }
  }
}

}  // namespace mg::video
