#pragma once
// The map from world coordinates (d, y up) to canvas pixels (y down): a uniform scale
// about a centre. GL-free.

#include "render/draw_list.hpp"

namespace mg::render {

struct WorldView {
  double center_x_d = 0, center_y_d = 0;  // world point at the pixel centre below
  double center_x_px = 0, center_y_px = 0;
  double px_per_d = 1;

  double to_x_px(double x_d) const { return center_x_px + (x_d - center_x_d) * px_per_d; }
  double to_y_px(double y_d) const { return center_y_px - (y_d - center_y_d) * px_per_d; }
  // A world angle (counter-clockwise, y up) as a screen angle (y down).
  static double to_screen_angle(double angle_rad) { return -angle_rad; }
};

// Fits the square of half side `half_extent_d` about (cx, cy) into `box`, centred.
inline WorldView fit_view(const Rect& box, double cx_d, double cy_d, double half_extent_d) {
  WorldView v;
  v.center_x_d = cx_d;
  v.center_y_d = cy_d;
  v.center_x_px = box.x + 0.5 * box.w;
  v.center_y_px = box.y + 0.5 * box.h;
  const double side = box.w < box.h ? box.w : box.h;
  v.px_per_d = side / (2.0 * half_extent_d);
  return v;
}

}  // namespace mg::render
