#include "render/color.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mg::render {

Rgba from_hex(std::string_view hex) {
  auto digit = [&](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    throw std::invalid_argument("bad hex colour '" + std::string(hex) + "'");
  };
  if (hex.empty() || hex[0] != '#' || (hex.size() != 7 && hex.size() != 9))
    throw std::invalid_argument("bad hex colour '" + std::string(hex) + "' (expected #RRGGBB)");
  auto byte = [&](std::size_t i) { return (digit(hex[i]) * 16 + digit(hex[i + 1])) / 255.0f; };
  return Rgba{byte(1), byte(3), byte(5), hex.size() == 9 ? byte(7) : 1.0f};
}

std::array<std::uint8_t, 4> to_rgba8(const Rgba& c) {
  auto q = [](float v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  };
  return {q(c.r), q(c.g), q(c.b), q(c.a)};
}

Rgba with_alpha(Rgba c, float a) {
  c.a = a;
  return c;
}

Rgba mix(const Rgba& a, const Rgba& b, float t) {
  return Rgba{a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t,
              a.a + (b.a - a.a) * t};
}

Rgba darker(const Rgba& c, float factor) {
  return Rgba{c.r * factor, c.g * factor, c.b * factor, c.a};
}

namespace palette {

Rgba type_color(int type) {
  // Okabe and Ito's eight colours, told apart in every common colour-vision deficiency:
  // blue and vermillion first (the paper's two types), then bluish green, reddish purple,
  // orange, sky blue, yellow and black.
  static const std::array<Rgba, kTypeColors> colors = {
      from_hex("#0072B2"), from_hex("#D55E00"), from_hex("#009E73"), from_hex("#CC79A7"),
      from_hex("#E69F00"), from_hex("#56B4E9"), from_hex("#F0E442"), from_hex("#000000")};
  return colors[static_cast<std::size_t>(std::clamp(type, 1, kTypeColors) - 1)];
}

Rgba cluster_color(int slot) {
  // No blue and no orange (the type colours' hues), ordered so that neighbouring slots
  // differ strongly in every simulated vision (tests/unit/render_color_test.cpp).
  static const std::array<Rgba, kClusterColors> colors = {
      from_hex("#CC6677"), from_hex("#4B0092"), from_hex("#F0E442"), from_hex("#EE3377"),
      from_hex("#AAAA00"), from_hex("#009E73"), from_hex("#999933"), from_hex("#AA4499"),
      from_hex("#117733"), from_hex("#CC79A7"), from_hex("#666633"), from_hex("#DDCC77")};
  const int n = kClusterColors;
  return colors[static_cast<std::size_t>(((slot % n) + n) % n)];
}

Rgba monomer_color() { return from_hex("#C4C4C4"); }

Rgba viridis(double t) {
  static const std::array<Rgba, 9> stops = {
      from_hex("#440154"), from_hex("#472C7A"), from_hex("#3B518B"),
      from_hex("#2C718E"), from_hex("#21908D"), from_hex("#27AD81"),
      from_hex("#5CC863"), from_hex("#AADC32"), from_hex("#FDE725")};
  if (!(t > 0)) return stops.front();  // also NaN
  if (t >= 1) return stops.back();
  const double x = t * (stops.size() - 1);
  const auto i = static_cast<std::size_t>(x);
  return mix(stops[i], stops[i + 1], static_cast<float>(x - i));
}

Rgba degree_color(int k) {
  return viridis(static_cast<double>(std::clamp(k, 0, kMaxLegendDegree)) / kMaxLegendDegree);
}

Rgba background() { return from_hex("#FFFFFF"); }
Rgba arena_floor() { return from_hex("#F6F5F1"); }
Rgba arena_wall() { return from_hex("#4A4A4A"); }
Rgba ink() { return from_hex("#1E1E1E"); }
Rgba muted_ink() { return from_hex("#5A5A5A"); }

}  // namespace palette
}  // namespace mg::render
