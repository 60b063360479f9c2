#pragma once
// What a rendered state shows and how (docs/rendering.md, "Options").

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "render/color.hpp"

namespace mg::render {

enum class ColorMode { Type, Cluster, Degree };
// "type" / "cluster" / "degree"; anything else throws InputError naming the value.
ColorMode parse_color_mode(std::string_view name);
std::string_view color_mode_name(ColorMode m);

// A square window on the world: what a zoomed view (gallery cell) shows.
struct ViewWindow {
  double center_x_d = 0, center_y_d = 0;
  double half_extent_d = 5;  // half the side of the square shown, in d
};

struct RenderOptions {
  ColorMode color = ColorMode::Type;
  bool contacts = false;         // contact-network overlay (needs an Analysis)
  bool dipole_markers = true;    // "+" on grains of positive dipole, "-" on negative
  bool headings = true;          // heading marks: a dot toward a triangle's vertex 0, a tick on a disk's axis
  bool scale_bar = true;         // a bar of length d, labelled
  bool legend = true;            // colour key of the colour mode
  bool arena = true;             // the platform's floor and wall
  std::string title;             // top left, bold
  std::string caption;           // bottom right, e.g. "t = 120 s" ('\n' between lines)
  Rgba background = palette::background();  // alpha 0 for a transparent PNG
  double font_scale = 1.0;       // multiplies every text size
  // At print size (render/page/print_fit.hpp): the thinnest line drawn (the wall, contacts)
  // and the smallest text (every text is set at least this large), in canvas pixels; 0: none.
  float min_line_px = 0, min_text_px = 0;

  // Overrides, per grain (empty = unused; else one entry per grain):
  // cluster mode: palette slot of each grain (palette::cluster_color), -1 = monomer grey.
  // Lets a movie keep a cluster's colour from frame to frame.
  std::vector<int> color_slot;
  // Any mode: the fill of each grain (wins over everything else).
  std::vector<Rgba> grain_colors;
  // Only these grains (and their mutual contacts) are drawn; empty = all.
  std::vector<int> subset;
  // The part of the world shown; default: the whole arena.
  std::optional<ViewWindow> window;
};

}  // namespace mg::render
