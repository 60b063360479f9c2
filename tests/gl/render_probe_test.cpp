// Pixel probes of the renderer on hand-placed states (no physics). A probe reads one
// pixel where geometry alone says what must be there; tolerances are in 8-bit levels.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/analysis.hpp"
#include "core/error.hpp"
#include "render/image/image.hpp"
#include "render/gl/shader_program.hpp"
#include "render_fixture.hpp"

namespace mg::render {
namespace {
using testing::bare_options;
using testing::disk;
using testing::rgb_distance;
using testing::shared_renderer;
using testing::triangle;
using testing::zoomed;

using testing::to_px;
using testing::view_for;

// The canvas is 320 px; a window of half side 4 d is shown (about 38 px per d).
constexpr double kHalf_d = 4.0;
constexpr int kSize = 320;

TEST(RenderProbe, ImageHasTheRequestedSizeAndIsOpaque) {
  Renderer r(123, 77, 4);
  State s;
  s.grains = {disk(0, 0, 1)};
  const Image img = r.render(s, nullptr, bare_options());
  ASSERT_EQ(img.width, 123);
  ASSERT_EQ(img.height, 77);
  ASSERT_EQ(img.rgba.size(), 123u * 77u * 4u);
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) ASSERT_EQ(img.rgba[i], 255) << "pixel " << i / 4;
}

TEST(RenderProbe, CentreOfTypeOneDiskHasTypeOneColourWithin2Levels) {
  State s;
  s.grains = {disk(0, 0, 1), disk(2, 0, 2)};
  const RenderOptions o = zoomed(bare_options(), kHalf_d);
  const auto v = view_for(s, o);
  const Image img = shared_renderer().render(s, nullptr, o);
  EXPECT_LE(rgb_distance(img, to_px(v, 0, 0), palette::type_color(1)), 2);
  EXPECT_LE(rgb_distance(img, to_px(v, 2, 0), palette::type_color(2)), 2);
  // 0.4 d from the centre is still inside (radius 0.5 d) and inside the outline ring.
  EXPECT_LE(rgb_distance(img, to_px(v, 0.4, 0), palette::type_color(1)), 2);
}

TEST(RenderProbe, PointBetweenTwoGrainsHasTheArenaFloorWithin1Level) {
  State s;
  s.grains = {disk(-1.5, 0, 1), disk(1.5, 0, 2)};
  const RenderOptions o = zoomed(bare_options(), kHalf_d);
  const auto v = view_for(s, o);
  const Image img = shared_renderer().render(s, nullptr, o);
  EXPECT_LE(rgb_distance(img, to_px(v, 0, 0), palette::arena_floor()), 1);
  // Outside the arena the page background shows.
  State small = s;
  small.arena.circumradius_d = 2.0;  // the window's corner (4, 4) d lies outside
  const Image img2 = shared_renderer().render(small, nullptr, o);
  EXPECT_LE(rgb_distance(img2, to_px(v, -3.8, 3.8), palette::background()), 1);
}

// Vertex 0 of a triangle lies on the body +x axis at the circumradius R_c = 0.778 d; the
// opposite side is an edge at the inradius 0.389 d. So the point 0.6 R_c along the angle is
// inside, the point 0.6 R_c against it is outside, for every angle (and a y flip would fail).
TEST(RenderProbe, TriangleVertexPointsWhereItsAngleSays) {
  for (double angle_deg : {0.0, 30.0, 90.0, 145.0, 200.0, 270.0, 333.0}) {
    const double a = angle_deg * units::kPi / 180.0;
    State s;
    s.grains = {triangle(0, 0, a, 1)};
    const RenderOptions o = zoomed(bare_options(), kHalf_d);
    const auto v = view_for(s, o);
    const Image img = shared_renderer().render(s, nullptr, o);
    const double r = 0.6 * geometry::kTriangleCircumradius_d;
    EXPECT_LE(rgb_distance(img, to_px(v, r * std::cos(a), r * std::sin(a)), palette::type_color(1)), 2)
        << "towards vertex 0 at " << angle_deg << " deg";
    EXPECT_LE(rgb_distance(img, to_px(v, -r * std::cos(a), -r * std::sin(a)), palette::arena_floor()), 1)
        << "opposite vertex 0 at " << angle_deg << " deg";
  }
}

// The heading mark shows the propulsion axis: a white dot (on the dark type-1 blue) at
// 0.55 R_c from a triangle's centre toward vertex 0 and at 0.34 d along a disk's body +x
// axis; the point as far the other way keeps the fill. For 5 angles, 8-bit tolerances.
TEST(RenderProbe, HeadingDotLiesOnTheBodyAxisTowardVertexZero) {
  for (double angle_deg : {0.0, 60.0, 145.0, 200.0, 300.0}) {
    const double a = angle_deg * units::kPi / 180.0;
    for (bool is_disk : {false, true}) {
      State s;
      s.grains = {is_disk ? disk(0, 0, 1) : triangle(0, 0, a, 1)};
      s.grains[0].angle_rad = a;
      RenderOptions o = zoomed(bare_options(), kHalf_d);
      o.headings = true;
      const auto v = view_for(s, o);
      const Image img = shared_renderer().render(s, nullptr, o);
      const double r = is_disk ? 0.34 : 0.55 * geometry::kTriangleCircumradius_d;
      const double back = is_disk ? 0.34 : 0.2;  // inside the grain, clear of the mark
      EXPECT_LE(rgb_distance(img, to_px(v, r * std::cos(a), r * std::sin(a)), Rgba{1, 1, 1, 1}), 30)
          << (is_disk ? "disk" : "triangle") << " heading at " << angle_deg << " deg";
      EXPECT_LE(rgb_distance(img, to_px(v, -back * std::cos(a), -back * std::sin(a)), palette::type_color(1)), 2)
          << (is_disk ? "disk" : "triangle") << " opposite at " << angle_deg << " deg";
    }
  }
}

TEST(RenderProbe, RowsAreTopDownAGrainAtPositiveYIsInTheUpperHalf) {
  State s;
  s.grains = {disk(0, 2.5, 1)};
  const RenderOptions o = zoomed(bare_options(), kHalf_d);
  const auto v = view_for(s, o);
  const Image img = shared_renderer().render(s, nullptr, o);
  ASSERT_LT(to_px(v, 0, 2.5).y, kSize / 2);
  EXPECT_LE(rgb_distance(img, to_px(v, 0, 2.5), palette::type_color(1)), 2);
  EXPECT_GT(rgb_distance(img, to_px(v, 0, -2.5), palette::type_color(1)), 50);
}

TEST(RenderProbe, DipoleMarkerPlusHasAVerticalBarMinusHasNone) {
  State s;
  s.grains = {disk(-1, 0, 1), disk(1, 0, 2)};
  RenderOptions o = zoomed(bare_options(), kHalf_d);
  o.dipole_markers = true;
  const auto v = view_for(s, o);
  const Image img = shared_renderer().render(s, nullptr, o);
  // Marker arms are 0.38 r (7 px here) long: 5 px above the centre is on the "+" bar only.
  const auto plus = to_px(v, -1, 0), minus = to_px(v, 1, 0);
  EXPECT_LE(rgb_distance(img, plus.x, plus.y - 5, from_hex("#FFFFFF")), 40);
  EXPECT_LE(rgb_distance(img, minus.x, minus.y - 5, palette::type_color(2)), 2);
  // Both have the horizontal bar.
  EXPECT_LE(rgb_distance(img, minus.x + 5, minus.y, from_hex("#FFFFFF")), 40);
}

TEST(RenderProbe, ContactOverlayDrawsALineBetweenTouchingCentres) {
  State s;
  s.grains = {disk(-0.5, 0, 1), disk(0.5, 0, 2), disk(0, 2, 1)};
  const analysis::Analysis a = analysis::analyse(s);
  ASSERT_EQ(a.graph.edges.size(), 1u);
  RenderOptions o = zoomed(bare_options(), kHalf_d);
  o.contacts = true;
  const auto v = view_for(s, o, &a);
  const Image on = shared_renderer().render(s, &a, o);
  // On the segment, inside the first grain: the ink, not the fill.
  EXPECT_LE(rgb_distance(on, to_px(v, -0.25, 0), palette::ink()), 30);
  o.contacts = false;
  const Image off = shared_renderer().render(s, &a, o);
  EXPECT_LE(rgb_distance(off, to_px(v, -0.25, 0), palette::type_color(1)), 2);
}

TEST(RenderProbe, DegreeModeColoursByContactCount) {
  State s;  // a chain of three: degrees 1, 2, 1; and a lone grain: 0
  s.grains = {disk(-1, 0, 1), disk(0, 0, 2), disk(1, 0, 1), disk(0, 2.5, 2)};
  const analysis::Analysis a = analysis::analyse(s);
  RenderOptions o = zoomed(bare_options(), kHalf_d);
  o.color = ColorMode::Degree;
  const auto v = view_for(s, o, &a);
  const Image img = shared_renderer().render(s, &a, o);
  EXPECT_LE(rgb_distance(img, to_px(v, 0, 0), palette::degree_color(2)), 2);
  EXPECT_LE(rgb_distance(img, to_px(v, 1, 0), palette::degree_color(1)), 2);
  EXPECT_LE(rgb_distance(img, to_px(v, 0, 2.5), palette::degree_color(0)), 2);
}

TEST(RenderProbe, ColorSlotOverrideWinsInClusterMode) {
  State s;
  s.grains = {disk(-1, 0, 1), disk(1, 0, 2)};
  RenderOptions o = zoomed(bare_options(), kHalf_d);
  o.color = ColorMode::Cluster;
  o.color_slot = {5, -1};
  const auto v = view_for(s, o);
  const Image img = shared_renderer().render(s, nullptr, o);
  EXPECT_LE(rgb_distance(img, to_px(v, -1, 0), palette::cluster_color(5)), 2);
  EXPECT_LE(rgb_distance(img, to_px(v, 1, 0), palette::monomer_color()), 2);
}

TEST(RenderProbe, TransparentBackgroundLeavesAlphaZeroOutsideAndOpaqueGrains) {
  State s;
  s.grains = {disk(0, 0, 2)};
  RenderOptions o = zoomed(bare_options(), kHalf_d);
  o.arena = false;
  o.background = with_alpha(palette::background(), 0.0f);
  const auto v = view_for(s, o);
  const Image img = shared_renderer().render(s, nullptr, o);
  const auto c = to_px(v, 0, 0);
  EXPECT_EQ(img.pixel(3, 3)[3], 0);
  EXPECT_EQ(img.pixel(c.x, c.y)[3], 255);
  EXPECT_LE(rgb_distance(img, c, palette::type_color(2)), 2);
  // The anti-aliased rim is partly transparent but keeps the outline's hue (straight alpha),
  // not darkened towards black as premultiplied pixels would be.
  int partial = 0;
  for (int x = c.x; x < kSize; ++x) {
    const unsigned char* p = img.pixel(x, c.y);
    if (p[3] > 20 && p[3] < 235) {
      ++partial;
      EXPECT_GT(p[0], 100) << "x " << x;  // vermillion darkened to 0.62 keeps red > 130
    }
  }
  EXPECT_GE(partial, 1);
}

TEST(RenderProbe, PngOfARenderReadsBackWithLibpngPixelForPixel) {
  State s;
  s.grains = {disk(0, 0, 1), triangle(1.2, 0.3, 0.4, 2)};
  RenderOptions o = zoomed(RenderOptions{}, kHalf_d);
  const Image img = shared_renderer().render(s, nullptr, o);
  const auto path = testing::output_dir() / "readback.png";
  std::filesystem::create_directories(path.parent_path());
  write_png(path, img);
  const Image back = read_png(path);
  ASSERT_EQ(back.width, img.width);
  ASSERT_EQ(back.height, img.height);
  EXPECT_EQ(back.rgba, img.rgba);
}

TEST(RenderProbe, ShaderCompileErrorNamesTheFileAndGivesTheGlLog) {
  shared_renderer();  // a current context
  try {
    ShaderProgram p(ShaderProgram::Sources{"broken.vert", "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n",
                                           "broken.frag", "#version 330 core\nout vec4 c;\nvoid main() { c = undefined_thing; }\n"});
    FAIL() << "compiled a broken shader";
  } catch (const RuntimeFailure& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("broken.frag"), std::string::npos) << msg;
    EXPECT_NE(msg.find("compile error"), std::string::npos) << msg;
    EXPECT_NE(msg.find("undefined_thing"), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace mg::render
