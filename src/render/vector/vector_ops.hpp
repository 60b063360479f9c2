#pragma once
// A draw list as vector shapes (circles, polygons, round-capped lines, text, clips), in
// canvas pixels and drawing order: what the PDF (Cairo) and SVG backends write. The grain
// shapes follow shaders/grain.frag (outline ring, dipole sign, heading mark) so a vector
// picture has the layout of the PNG. GL-free.

#include <vector>

#include "render/draw_list.hpp"

namespace mg::render {

struct VectorPoint {
  float x = 0, y = 0;
};

struct VectorOp {
  enum class Kind { Circle, Polygon, Line, Text, Clip };
  Kind kind = Kind::Polygon;
  Rgba color;
  // Circle: centre points[0], radius. Line: ends points[0..1], round caps, half width radius.
  float radius = 0;
  // Polygon: rings (ring_sizes[k] points each) filled together, non-zero winding (their union).
  std::vector<VectorPoint> points;
  std::vector<int> ring_sizes;
  // Polygon shaded along x: colour `color` at x = gradient_x0, `color_right` at gradient_x1.
  bool gradient = false;
  float gradient_x0 = 0, gradient_x1 = 0;
  Rgba color_right;
  const TextRun* text = nullptr;  // Text
  Rect clip;                      // Clip: w < 0 removes the clip
};

// The shapes of `list`; ops point into list.texts(), so `list` must outlive them. Fully
// transparent shapes are left out.
std::vector<VectorOp> vector_ops(const DrawList& list);

}  // namespace mg::render
