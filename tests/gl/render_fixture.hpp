#pragma once
// Shared by the GL tests: one Renderer for the whole test program (a context is costly),
// hand-placed states, and pixel helpers.

#include <cmath>
#include <filesystem>
#include <string>

#include "render/gl/renderer.hpp"
#include "render/scene_layout.hpp"
#include "scene/geometry.hpp"

namespace mg::render::testing {

// The process-wide renderer (320 x 320 canvas, 4x MSAA).
Renderer& shared_renderer();

inline Grain disk(double x, double y, int type) {
  Grain g;
  g.type = type;
  g.mu = type == 1 ? 1.0 : -1.0;
  g.x_d = x, g.y_d = y;
  return g;
}
inline Grain triangle(double x, double y, double angle, int type) {
  Grain g = disk(x, y, type);
  g.shape = Shape::triangle();
  g.angle_rad = angle;
  return g;
}

// Options for probes: no legend, bar, signs or heading marks, so only the grains and arena
// are drawn.
inline RenderOptions bare_options() {
  RenderOptions o;
  o.legend = false;
  o.scale_bar = false;
  o.dipole_markers = false;
  o.headings = false;
  return o;
}

// A window of half side `half_d` about the origin.
inline RenderOptions zoomed(RenderOptions o, double half_d) {
  o.window = ViewWindow{0, 0, half_d};
  return o;
}

// The world-to-pixel map the renderer uses for `s` on a w x h canvas.
inline WorldView view_for(const State& s, const RenderOptions& o,
                          const analysis::Analysis* a = nullptr, int w = 320, int h = 320) {
  DrawList scratch;
  return add_scene(scratch, shared_renderer().fonts(), s, a, o,
                   Rect{0, 0, static_cast<float>(w), static_cast<float>(h)});
}
struct Px {
  int x, y;
};
inline Px to_px(const WorldView& v, double x_d, double y_d) {
  return {static_cast<int>(std::floor(v.to_x_px(x_d))), static_cast<int>(std::floor(v.to_y_px(y_d)))};
}

// Largest difference of the 8-bit RGB components of the pixel and `c`.
inline int rgb_distance(const Image& img, int x, int y, const Rgba& c) {
  const auto want = to_rgba8(c);
  const unsigned char* p = img.pixel(x, y);
  int d = 0;
  for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(p[k]) - int(want[k])));
  return d;
}

inline int rgb_distance(const Image& img, Px p, const Rgba& c) { return rgb_distance(img, p.x, p.y, c); }

// Where the test program writes images on failure: beside the magrains binary.
inline std::filesystem::path output_dir() {
  return std::filesystem::path(MAGRAINS_BINARY).parent_path() / "test-output" / "render";
}

}  // namespace mg::render::testing
