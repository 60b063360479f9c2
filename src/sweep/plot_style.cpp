#include "sweep/plot_style.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "scene/config.hpp"

namespace mg::sweep {

SeriesStyle mixture_style(const std::string& mixture) {
  // Tol's high-contrast black and yellow, his wine and green (CIE L* 0, 32, 49, 72), filled
  // circle, square, triangle and diamond.
  static const std::array<SeriesStyle, kMixtureStyles> styles = {{{"#000000", 7, "1"},
                                                                  {"#882255", 5, "(10,5)"},
                                                                  {"#228833", 9, "(2,4)"},
                                                                  {"#DDAA33", 13, "(10,4,2,4)"}}};
  const int rank = mixture_rank(mixture);
  return styles[static_cast<std::size_t>(rank < kMixtureStyles ? rank : 0)];
}

namespace {
// Open circle, square, triangle, diamond, inverted triangle, pentagon.
constexpr std::array<int, kDistinctLevels> kLevelPoints = {6, 4, 8, 12, 10, 14};
constexpr std::array<const char*, kDistinctLevels> kLevelDashes = {"1", "(10,5)", "(2,4)", "(10,4,2,4)", "(18,6)",
                                                                  "(6,3,2,3,2,3)"};

// The sRGB grey of CIE lightness L* (0..100), "#RRGGBB".
std::string grey_of_lightness(double l_star) {
  const double f = (l_star + 16) / 116;
  const double y = l_star > 8 ? f * f * f : l_star / 903.3;
  const double c = y <= 0.0031308 ? 12.92 * y : 1.055 * std::pow(y, 1 / 2.4) - 0.055;
  const int v = static_cast<int>(std::lround(std::clamp(c, 0.0, 1.0) * 255));
  char hex[8];
  std::snprintf(hex, sizeof hex, "#%02X%02X%02X", v, v, v);
  return hex;
}
}  // namespace

SeriesStyle level_style(int k, int count) {
  const double t = count > 1 ? static_cast<double>(k) / (count - 1) : 0.0;
  const auto v = static_cast<std::size_t>(k % kDistinctLevels);
  return {grey_of_lightness(15 + 55 * std::clamp(t, 0.0, 1.0)), kLevelPoints[v], kLevelDashes[v]};
}

SeriesStyle mixture_level_style(const std::string& mixture, int k) {
  const auto v = static_cast<std::size_t>(k % kDistinctLevels);
  return {mixture_style(mixture).color, kLevelPoints[v], kLevelDashes[v]};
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
