#include "sweep/plot_style.hpp"

#include <array>

#include "core/error.hpp"
#include "scene/config.hpp"

namespace mg::sweep {

std::string palette_color(int k) {
  // Tol, "Colour schemes" (SRON/EPS/TN/09-002), high-contrast scheme, with black first.
  static const std::array<const char*, kPaletteColors> colors = {"#000000", "#004488", "#BB5566", "#DDAA33"};
  return colors[static_cast<std::size_t>(k % kPaletteColors)];
}

SeriesStyle series_style(int color_index, int variant) {
  // Filled circle, square, triangle, diamond, inverted triangle, pentagon; open circle, square.
  static const std::array<int, kDistinctSeries> points = {7, 5, 9, 13, 11, 15, 6, 4};
  static const std::array<const char*, kDistinctSeries> dashes = {
      "1", "(10,5)", "(2,4)", "(10,4,2,4)", "(18,6)", "(6,3,2,3,2,3)", "(3,8)", "(14,4,4,4)"};
  const auto v = static_cast<std::size_t>(variant % kDistinctSeries);
  return {palette_color(color_index), points[v], dashes[v]};
}

std::string gnuplot_style(const SeriesStyle& s) {
  return "lc rgb '" + s.color + "' pt " + std::to_string(s.point_type) + " dt " + s.dash;
}

std::string mixture_label(const std::string& m) {
  if (m.size() != 2) return m;
  auto shape = [](char c) -> const char* { return c == 'D' ? "disk" : c == 'T' ? "triangle" : nullptr; };
  const char *a = shape(m[0]), *b = shape(m[1]);
  if (!a || !b) return m;
  return m + " (" + a + " + " + b + ")";
}

int mixture_rank(const std::string& m) {
  for (std::size_t i = 0; i < kMixtures.size(); ++i)
    if (m == kMixtures[i]) return static_cast<int>(i);
  return 4;
}

std::string gnuplot_string(const std::string& s) {
  if (has_control_character(s))
    throw InputError("a string for the gnuplot script holds a control character: \"" + excerpt(one_line(s)) + "\"");
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace mg::sweep
