#pragma once
// Frames that look like a rendered movie of grains, made cheaply (no GL): a dark disk-shaped
// arena and `n` coloured, anti-aliased disks moving at constant speed and bouncing off its
// wall. For the video benchmark, where the encoder should see realistic content and motion
// without the producer's drawing cost dominating (what a frame costs: docs/video.md, "Speed").

#include <cstdint>
#include <vector>

#include "core/rng.hpp"

namespace mg::video {

class SyntheticScene {
 public:
  // `grains` disks of diameter ~ height/45 px (the 45 d arena filling the frame height).
  SyntheticScene(int width, int height, int grains, std::uint64_t seed = 1);
  // Advances one frame and draws it into `rgba` (width*height*4, top-down; resized).
  void next(std::vector<std::uint8_t>& rgba);

 private:
  struct Disk {
    double x, y, vx, vy;  // px and px/frame
    std::uint8_t r, g, b;
  };
  int width_, height_;
  double radius_px_, arena_px_;
  std::vector<Disk> disks_;
  std::vector<std::uint8_t> background_;
};

}  // namespace mg::video
