// GL-free tests of the colour modes: palettes, the perceptual map, colour-blind safety.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "render/color.hpp"
#include "render/grain_colors.hpp"
#include "render/render_options.hpp"

namespace mg::render {
namespace {

double to_linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double luminance(const Rgba& c) {
  return 0.2126 * to_linear(c.r) + 0.7152 * to_linear(c.g) + 0.0722 * to_linear(c.b);
}

// Machado, Oliveira & Fernandes (2009) full-severity simulation matrices, linear RGB.
std::array<double, 3> simulate(const Rgba& c, const double m[3][3]) {
  const double v[3] = {to_linear(c.r), to_linear(c.g), to_linear(c.b)};
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i) out[static_cast<std::size_t>(i)] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
  return out;
}
double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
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
  const double deutan[3][3] = {{0.367322, 0.860646, -0.227968}, {0.280085, 0.672501, 0.047413},
                               {-0.011820, 0.042940, 0.968881}};
  const double protan[3][3] = {{0.152286, 1.052583, -0.204868}, {0.114503, 0.786281, 0.099216},
                               {-0.003882, -0.048116, 1.051998}};
  const Rgba a = palette::type_color(1), b = palette::type_color(2);
  EXPECT_GT(distance(simulate(a, deutan), simulate(b, deutan)), 0.2);
  EXPECT_GT(distance(simulate(a, protan), simulate(b, protan)), 0.2);
}

TEST(RenderColor, ClusterPaletteHasTwelveDistinctColoursAndMonomerGreyIsNotOne) {
  for (int i = 0; i < palette::kClusterColors; ++i) {
    EXPECT_NE(palette::cluster_color(i), palette::monomer_color());
    for (int j = 0; j < i; ++j) EXPECT_NE(palette::cluster_color(i), palette::cluster_color(j)) << i << " " << j;
  }
  EXPECT_EQ(palette::cluster_color(palette::kClusterColors), palette::cluster_color(0));  // repeats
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
