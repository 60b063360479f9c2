#pragma once
// Colours of the pictures: sRGB-encoded components in [0, 1] with straight alpha, and the
// palettes of the colour modes (docs/rendering.md). GL-free.

#include <array>
#include <cstdint>
#include <string_view>

namespace mg::render {

struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
  friend bool operator==(const Rgba&, const Rgba&) = default;
};

// "#RRGGBB" or "#RRGGBBAA"; throws std::invalid_argument on anything else.
Rgba from_hex(std::string_view hex);
// The 8-bit value of each component (rounded): what the PNG stores.
std::array<std::uint8_t, 4> to_rgba8(const Rgba& c);
Rgba with_alpha(Rgba c, float a);
// Linear mix in sRGB space: t = 0 gives a, t = 1 gives b.
Rgba mix(const Rgba& a, const Rgba& b, float t);
// Multiplies r, g, b by `factor` (< 1 darkens): outlines are the fill darkened.
Rgba darker(const Rgba& c, float factor);

namespace palette {
// Okabe & Ito's eight colour-blind-safe colours, one per grain type (1..8; scene/config.hpp's
// kMaxGrainTypes): blue and vermillion for the paper's two types, then bluish green, reddish
// purple, orange, sky blue, yellow, black. Types outside 1..8 take the nearest end.
inline constexpr int kTypeColors = 8;
Rgba type_color(int type);
// Clusters of two or more grains, by slot (clusters sorted by size: slot 0 = largest).
// Twelve colours from Okabe-Ito's and Tol's families with no blue and no orange, so that no
// cluster reads as a dipole type; neighbouring slots at least Delta E 30 apart and every
// slot at least 15 from the monomer grey, in normal vision and under simulated protanopia,
// deuteranopia and tritanopia; repeating after twelve.
Rgba cluster_color(int slot);
inline constexpr int kClusterColors = 12;
// Monomers in cluster mode: a quiet neutral grey.
Rgba monomer_color();
// Perceptual colour map (matplotlib's viridis, 9 stops interpolated in sRGB); t in [0, 1].
Rgba viridis(double t);
// Degree mode: degree k mapped on viridis over [0, kMaxLegendDegree] (higher clamps).
inline constexpr int kMaxLegendDegree = 6;
Rgba degree_color(int k);
// Page colours.
Rgba background();     // white
Rgba arena_floor();    // a faint warm grey inside the platform
Rgba arena_wall();     // dark grey outline
Rgba ink();            // text and contact lines: near-black
Rgba muted_ink();      // secondary text
}  // namespace palette

}  // namespace mg::render
