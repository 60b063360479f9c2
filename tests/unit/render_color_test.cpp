// GL-free tests of the colour modes: palettes, the perceptual map, colour-blind safety.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "cvd_support.hpp"
#include "render/color.hpp"
#include "render/grain_colors.hpp"
#include "render/render_options.hpp"

namespace mg::render {
namespace {

using mg::testing::to_linear;
double luminance(const Rgba& c) {
  return 0.2126 * to_linear(c.r) + 0.7152 * to_linear(c.g) + 0.0722 * to_linear(c.b);
}
mg::testing::Rgb linear(const Rgba& c) { return mg::testing::linear_rgb(c.r, c.g, c.b); }
double distance(const mg::testing::Rgb& a, const mg::testing::Rgb& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

TEST(RenderColor, HexParsesAndRejectsGarbage) {
  EXPECT_EQ(to_rgba8(from_hex("#0072B2")), (std::array<std::uint8_t, 4>{0, 114, 178, 255}));
  EXPECT_THROW(from_hex("0072B2"), std::invalid_argument);
  EXPECT_THROW(from_hex("#00GG00"), std::invalid_argument);
}

// Viridis is perceptually ordered: its luminance rises monotonically from end to end.
TEST(RenderColor, ViridisLuminanceRisesMonotonically) {
  double previous = -1;
  for (int k = 0; k <= 100; ++k) {
    const double y = luminance(palette::viridis(k / 100.0));
    EXPECT_GT(y, previous) << "t = " << k / 100.0;
    previous = y;
  }
  EXPECT_EQ(to_rgba8(palette::viridis(0)), to_rgba8(from_hex("#440154")));
  EXPECT_EQ(to_rgba8(palette::viridis(1)), to_rgba8(from_hex("#FDE725")));
  EXPECT_EQ(palette::degree_color(9), palette::degree_color(palette::kMaxLegendDegree));  // clamps
}

// The two type colours stay apart for deuteranopes and protanopes: simulated distance in
// linear RGB at least 0.2 (white to black is 1.73).
TEST(RenderColor, TypeColoursStayDistinctUnderSimulatedColourBlindness) {
  using mg::testing::simulate;
  const auto a = linear(palette::type_color(1)), b = linear(palette::type_color(2));
  EXPECT_GT(distance(simulate(a, mg::testing::kDeuteranopia), simulate(b, mg::testing::kDeuteranopia)), 0.2);
  EXPECT_GT(distance(simulate(a, mg::testing::kProtanopia), simulate(b, mg::testing::kProtanopia)), 0.2);
}

TEST(RenderColor, ClusterPaletteHasTwelveDistinctColoursAndMonomerGreyIsNotOne) {
  for (int i = 0; i < palette::kClusterColors; ++i) {
    EXPECT_NE(palette::cluster_color(i), palette::monomer_color());
    for (int j = 0; j < i; ++j) EXPECT_NE(palette::cluster_color(i), palette::cluster_color(j)) << i << " " << j;
  }
  EXPECT_EQ(palette::cluster_color(palette::kClusterColors), palette::cluster_color(0));  // repeats
}

// The HSV hue (degrees, 0..360) and saturation of a colour.
double hsv_hue_deg(const Rgba& c) {
  const float mx = std::max({c.r, c.g, c.b}), mn = std::min({c.r, c.g, c.b}), d = mx - mn;
  if (d <= 0) return 0;
  const double h = mx == c.r ? std::fmod((c.g - c.b) / d + 6, 6.0) : mx == c.g ? (c.b - c.r) / d + 2 : (c.r - c.g) / d + 4;
  return 60 * h;
}
double hsv_saturation(const Rgba& c) {
  const float mx = std::max({c.r, c.g, c.b}), mn = std::min({c.r, c.g, c.b});
  return mx > 0 ? (mx - mn) / mx : 0;
}

// CIE 1976 Delta E of two colours under one vision (nullptr: normal).
double delta_e_under(const Rgba& a, const Rgba& b, const mg::testing::Matrix* vision) {
  using mg::testing::simulate;
  return vision ? mg::testing::delta_e(simulate(linear(a), *vision), simulate(linear(b), *vision))
                : mg::testing::delta_e(linear(a), linear(b));
}

// The eight type colours (Okabe and Ito's set) for scenes of up to 8 types: every two at
// least CIE 1976 Delta E 20 apart in normal vision and 12 apart under protanopia,
// deuteranopia and tritanopia (Machado et al. 2009, full severity; the closest pairs measure
// 26.4 normal, blue/sky blue; 17.0 deuteranopia, orange/yellow; 20.7 protanopia; 16.1
// tritanopia); types 1 and 2 are the paper's blue and vermillion; outside 1..8 the nearest end.
TEST(RenderColor, EightTypeColoursStayApartUnderSimulatedDeficiencies) {
  EXPECT_EQ(palette::type_color(1), from_hex("#0072B2"));
  EXPECT_EQ(palette::type_color(2), from_hex("#D55E00"));
  EXPECT_EQ(palette::type_color(9), palette::type_color(8));
  const mg::testing::Matrix* deficiencies[] = {&mg::testing::kProtanopia, &mg::testing::kDeuteranopia,
                                               &mg::testing::kTritanopia};
  for (int i = 1; i <= palette::kTypeColors; ++i)
    for (int j = 1; j < i; ++j) {
      const Rgba a = palette::type_color(i), b = palette::type_color(j);
      EXPECT_GE(delta_e_under(a, b, nullptr), 20) << "types " << i << ", " << j;
      for (const auto* v : deficiencies) EXPECT_GE(delta_e_under(a, b, v), 12) << "types " << i << ", " << j;
    }
}

// The cluster palette (Machado et al. 2009 full-severity simulations, CIE 1976 Delta E):
// - no cluster wears a type colour: every slot at least Delta E 20 from blue #0072B2 and
//   vermillion #D55E00 in normal vision, and none of a blue hue (HSV 180 to 255 degrees);
// - neighbouring slots (k, k + 1, cyclically: the order clusters take them) at least 30
//   apart in normal vision and under protanopia, deuteranopia and tritanopia;
// - every slot at least 15 from the monomer grey in all four;
// - no near-twins anywhere: every two slots at least 15 apart in normal vision.
TEST(RenderColor, ClusterPaletteAvoidsTypeColoursAndStaysApartUnderSimulatedDeficiencies) {
  const mg::testing::Matrix* visions[] = {nullptr, &mg::testing::kProtanopia, &mg::testing::kDeuteranopia,
                                          &mg::testing::kTritanopia};
  const int n = palette::kClusterColors;
  for (int i = 0; i < n; ++i) {
    const Rgba c = palette::cluster_color(i);
    for (int type : {1, 2})
      EXPECT_GE(delta_e_under(c, palette::type_color(type), nullptr), 20) << "slot " << i << " against type " << type;
    EXPECT_FALSE(hsv_hue_deg(c) >= 180 && hsv_hue_deg(c) <= 255 && hsv_saturation(c) > 0.25)
        << "slot " << i << ": a blue (hue " << hsv_hue_deg(c) << " degrees)";
    for (const auto* v : visions) {
      EXPECT_GE(delta_e_under(c, palette::cluster_color((i + 1) % n), v), 30) << "slots " << i << ", " << i + 1;
      EXPECT_GE(delta_e_under(c, palette::monomer_color(), v), 15) << "slot " << i << " against the monomer grey";
    }
    for (int j = 0; j < i; ++j) EXPECT_GE(delta_e_under(c, palette::cluster_color(j), nullptr), 15) << i << " " << j;
  }
}

TEST(RenderColor, UnknownColourModeIsAnInputErrorNamingIt) {
  EXPECT_EQ(parse_color_mode("degree"), ColorMode::Degree);
  try {
    parse_color_mode("rainbow");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'rainbow'"), std::string::npos);
  }
}

TEST(RenderColor, ClusterModeGreysMonomersAndColoursClustersByRank) {
  State s;
  s.grains.resize(3);
  analysis::Analysis a;
  a.cluster = {0, 0, 1};
  a.clusters.resize(2);
  a.clusters[0].members = {0, 1};
  a.clusters[1].members = {2};
  RenderOptions o;
  o.color = ColorMode::Cluster;
  const auto c = grain_fill_colors(s, &a, o);
  EXPECT_EQ(c[0], palette::cluster_color(0));
  EXPECT_EQ(c[1], palette::cluster_color(0));
  EXPECT_EQ(c[2], palette::monomer_color());
  o.color_slot = {1, 2};  // wrong length
  EXPECT_THROW(grain_fill_colors(s, &a, o), std::invalid_argument);
}

}  // namespace
}  // namespace mg::render
