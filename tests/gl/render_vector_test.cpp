// Vector output against the PNG (docs/rendering.md, "Vector output"): one scene (both
// shapes and types, contacts, signs, headings, legend, title, caption, scale bar) is drawn
// by GL and written as PDF and SVG; each vector file is rasterised back (pdftoppm at 72 dpi,
// one point a pixel; rsvg-convert) and compared with the GL picture by compare_images: YIQ
// threshold 0.1, anti-aliasing excepted, at most 1 % of the pixels differ (glyph edges:
// the PNG's text is FreeType-hinted, the vector text is outlines), and at most 0.1 % in
// the text-free middle where the grains are. The text stays text.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/analysis.hpp"
#include "core/child_process.hpp"
#include "render/vector/cairo_canvas.hpp"
#include "render/image/image.hpp"
#include "render/image/image_compare.hpp"
#include "render/page/picture_file.hpp"
#include "render/vector/svg_writer.hpp"
#include "render_fixture.hpp"

namespace mg::render {
namespace {
using testing::disk;
using testing::shared_renderer;
using testing::triangle;

constexpr double kYiqThreshold = 0.1;
constexpr double kMaxDifferingFraction = 0.01;
constexpr double kMaxDifferingFractionGrains = 0.001;
constexpr int kWidth = 480, kHeight = 360;

// Two clusters of both shapes and a few loose grains, in a window so grains are ~20 px.
State mixed_scene() {
  State s;
  for (int i = 0; i < 3; ++i) s.grains.push_back(disk(-2.0 + i, 0.8, 1 + i % 2));
  s.grains.push_back(triangle(1.3, 0.9, 0.4, 2));
  s.grains.push_back(triangle(1.8, -1.2, 2.5, 1));
  s.grains.push_back(disk(-1.5, -1.4, 2));
  s.grains.push_back(triangle(-0.2, -1.0, -1.2, 1));
  s.time_s = 4;
  return s;
}

struct Drawn {
  DrawList list;
  Image gl;
};

Drawn draw_scene(const State& s) {
  const analysis::Analysis a = analysis::analyse(s);
  RenderOptions o;
  o.contacts = true;
  o.title = "DT   μ₁/μ₂ = 5   vector";
  o.caption = "t = 4 s";
  o.window = ViewWindow{0, 0, 3.5};
  Drawn d;
  add_scene(d.list, shared_renderer().fonts(), s, &a, o, Rect{0, 0, kWidth, kHeight});
  d.gl = shared_renderer().draw(d.list, kWidth, kHeight, o.background);
  return d;
}

std::filesystem::path out_dir() {
  const auto dir = testing::output_dir() / "vector";
  std::filesystem::create_directories(dir);
  return dir;
}

// The exit status of `argv` (a tool such as pdftoppm), its output discarded.
int run(const std::vector<std::string>& argv) {
  ChildCommand c;
  c.argv = argv;
  c.out = ChildStream::discard();
  c.err = ChildStream::discard();
  return run_child(c).status;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string without_spaces(std::string s) {
  std::erase_if(s, [](char c) { return c == ' ' || c == '\n' || c == '\f'; });
  return s;
}

CompareResult compare(const Image& actual, const Image& expected, double max_fraction = kMaxDifferingFraction) {
  CompareOptions opts;
  opts.threshold = kYiqThreshold;
  opts.max_differing_fraction = max_fraction;
  return compare_images(actual, expected, opts);
}

// The middle of the canvas, clear of title, legend, scale bar and caption: only grains.
Image grains_only(const Image& img) { return crop(img, 20, 60, 440, 250); }

void expect_close(const Image& back, const Image& gl, const std::string& name) {
  const CompareResult r = compare(back, gl);
  // Kept to be looked at: the raster of the vector file, the GL picture, their differences.
  write_png(out_dir() / (name + ".back.png"), back);
  write_png(out_dir() / (name + ".gl.png"), gl);
  if (r.same_size) write_png(out_dir() / (name + ".diff.png"), r.diff);
  EXPECT_TRUE(r.passed) << name << ": " << r.summary() << " (images in " << out_dir() << ")";
  const CompareResult g = compare(grains_only(back), grains_only(gl), kMaxDifferingFractionGrains);
  EXPECT_TRUE(g.passed) << name << ", grains only: " << g.summary();
  std::printf("[ measured ] %s against the GL picture: %s; grains only: %s\n", name.c_str(), r.summary().c_str(),
              g.summary().c_str());
}

TEST(RenderVector, PdfRasterisedByPopplerMatchesThePng) {
  const Drawn d = draw_scene(mixed_scene());
  const auto pdf = out_dir() / "scene.pdf";
  write_pdf(pdf, d.list, kWidth, kHeight, palette::background(), shared_renderer().fonts());
  const auto stem = out_dir() / "scene-pdf";
  ASSERT_EQ(run({"pdftoppm", "-r", "72", "-png", "-singlefile", pdf.string(), stem.string()}), 0)
      << "pdftoppm (poppler-utils) failed on " << pdf;
  expect_close(read_png(stem.string() + ".png"), d.gl, "pdf");
  // Real text: poppler extracts the title and the caption from the PDF.
  const auto txt = out_dir() / "scene.txt";
  ASSERT_EQ(run({"pdftotext", pdf.string(), txt.string()}), 0);
  // (poppler guesses word spaces from glyph gaps: compared without white space).
  const std::string text = without_spaces(slurp(txt));
  EXPECT_NE(text.find("μ₁/μ₂=5"), std::string::npos) << text;
  EXPECT_NE(text.find("t=4s"), std::string::npos) << text;
}

TEST(RenderVector, SvgRasterisedByLibrsvgMatchesThePng) {
  const Drawn d = draw_scene(mixed_scene());
  const auto svg = out_dir() / "scene.svg";
  write_svg(svg, d.list, kWidth, kHeight, palette::background());
  const auto png = out_dir() / "scene-svg.png";
  ASSERT_EQ(run({"rsvg-convert", "-o", png.string(), svg.string()}), 0)
      << "rsvg-convert (librsvg2-bin) failed on " << svg;
  expect_close(read_png(png), d.gl, "svg");
  const std::string doc = slurp(svg);
  EXPECT_NE(doc.find(">DT   μ₁/μ₂ = 5   vector</text>"), std::string::npos);
  EXPECT_NE(doc.find(">t = 4 s</text>"), std::string::npos);
}

TEST(RenderVector, CairoRasterMatchesThePng) {
  const Drawn d = draw_scene(mixed_scene());
  expect_close(rasterise_with_cairo(d.list, kWidth, kHeight, palette::background(), shared_renderer().fonts()), d.gl,
               "cairo");
}

// The tolerance is not vacuous: the vector picture of a scene with one triangle turned by
// 60 degrees and one disk moved by d/4 fails against the PNG of the original.
TEST(RenderVector, AChangedSceneFailsTheComparison) {
  const Drawn d = draw_scene(mixed_scene());
  State changed = mixed_scene();
  changed.grains[3].angle_rad += units::kPi / 3;
  changed.grains[5].x_d += 0.25;
  const Drawn e = draw_scene(changed);
  const Image back = rasterise_with_cairo(e.list, kWidth, kHeight, palette::background(), shared_renderer().fonts());
  const CompareResult r = compare(grains_only(back), grains_only(d.gl), kMaxDifferingFractionGrains);
  EXPECT_FALSE(r.passed) << r.summary();
  std::printf("[ measured ] changed scene, grains only: %s\n", r.summary().c_str());
}

TEST(RenderVector, PictureFormatFollowsTheExtension) {
  EXPECT_EQ(picture_format("a/b.PDF"), PictureFormat::Pdf);
  EXPECT_EQ(picture_format("b.svg"), PictureFormat::Svg);
  EXPECT_EQ(picture_format("b.png"), PictureFormat::Png);
  EXPECT_FALSE(picture_format("b.jpg"));
  EXPECT_FALSE(picture_format("b"));
}

}  // namespace
}  // namespace mg::render
