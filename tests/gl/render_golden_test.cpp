// Golden-image tests: small hand-placed states (no physics) rendered and compared with the
// PNGs in tests/golden/render/ under explicit tolerances: a pixel differs when its YIQ
// distance (pixelmatch) exceeds 0.1, anti-aliasing pixels excepted, and at most 0.2 % of
// the pixels may differ. On failure the actual image and a diff (red = differs, yellow =
// anti-aliasing) are written to <build>/test-output/render/.
// MAGRAINS_UPDATE_GOLDEN=1 rewrites the golden files instead (then look at them!).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "analysis/analysis.hpp"
#include "render/image/image.hpp"
#include "render/image/image_compare.hpp"
#include "render_fixture.hpp"

namespace mg::render {
namespace {
using testing::disk;
using testing::shared_renderer;
using testing::triangle;

constexpr double kYiqThreshold = 0.1;
constexpr double kMaxDifferingFraction = 0.002;

std::filesystem::path golden_path(const std::string& name) {
  return std::filesystem::path(MAGRAINS_SOURCE_DIR) / "tests" / "golden" / "render" / (name + ".png");
}

void expect_matches_golden(const Image& actual, const std::string& name) {
  const auto golden = golden_path(name);
  if (std::getenv("MAGRAINS_UPDATE_GOLDEN")) {
    write_png(golden, actual);
    GTEST_SKIP() << "rewrote " << golden;
  }
  ASSERT_TRUE(std::filesystem::exists(golden)) << golden << " is missing (MAGRAINS_UPDATE_GOLDEN=1 makes it)";
  const Image expected = read_png(golden);
  CompareOptions opts;
  opts.threshold = kYiqThreshold;
  opts.max_differing_fraction = kMaxDifferingFraction;
  const CompareResult r = compare_images(actual, expected, opts);
  if (!r.passed || !r.same_size) {
    const auto dir = testing::output_dir();
    std::filesystem::create_directories(dir);
    write_png(dir / (name + ".actual.png"), actual);
    if (r.same_size) write_png(dir / (name + ".diff.png"), r.diff);
    ADD_FAILURE() << name << ": " << r.summary() << "; actual and diff in " << dir;
  }
}

// A 3 x 3 square patch of alternating types (every bond a contact) and a loose pair.
State square_patch() {
  State s;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s.grains.push_back(disk(i - 1.0, j - 1.0, (i + j) % 2 ? 2 : 1));
  s.grains.push_back(disk(2.3, -1.8, 1));
  s.grains.push_back(triangle(-2.2, 2.0, 0.5, 2));
  return s;
}

// A type-1 triangle decorated by six type-2 disks: one touching the middle of each side,
// one beyond each vertex.
State decorated_triangle() {
  State s;
  s.grains.push_back(triangle(0, 0, units::kPi / 2, 1));
  const double inradius = geometry::kTriangleInradius_d, circumradius = geometry::kTriangleCircumradius_d;
  for (int k = 0; k < 3; ++k) {
    const double vertex = units::kPi / 2 + 2 * units::kPi * k / 3, side = vertex + units::kPi / 3;
    s.grains.push_back(disk((inradius + 0.5) * std::cos(side), (inradius + 0.5) * std::sin(side), 2));
    s.grains.push_back(disk((circumradius + 0.5) * std::cos(vertex), (circumradius + 0.5) * std::sin(vertex), 2));
  }
  return s;
}

// Twenty grains of both shapes over the whole arena, with a title and the type legend.
State scattered() {
  State s;
  for (int k = 0; k < 20; ++k) {
    const double r = 4.0 + 0.9 * k, t = 2.4 * k;
    Grain g = k % 3 ? disk(r * std::cos(t), r * std::sin(t), 1 + k % 2)
                    : triangle(r * std::cos(t), r * std::sin(t), 0.7 * k, 1 + k % 2);
    s.grains.push_back(g);
  }
  return s;
}

TEST(RenderGolden, SquarePatchTypeColoursContactsMarkers) {
  const State s = square_patch();
  const analysis::Analysis a = analysis::analyse(s);
  RenderOptions o;
  o.contacts = true;
  o.legend = false;
  o.window = ViewWindow{0, 0, 3.2};
  expect_matches_golden(shared_renderer().render(s, &a, o), "square_patch");
}

TEST(RenderGolden, DecoratedTriangleDegreeColours) {
  const State s = decorated_triangle();
  const analysis::Analysis a = analysis::analyse(s);
  RenderOptions o;
  o.color = ColorMode::Degree;
  o.contacts = true;
  o.legend = false;
  o.window = ViewWindow{0, 0, 2.6};
  expect_matches_golden(shared_renderer().render(s, &a, o), "decorated_triangle");
}

TEST(RenderGolden, WholeArenaWithTitleLegendAndScaleBar) {
  const State s = scattered();
  RenderOptions o;
  o.title = "golden";
  o.caption = "t = 1 s";
  expect_matches_golden(shared_renderer().render(s, nullptr, o), "scattered_arena");
}

// The tolerance is not vacuous: moving one grain by a quarter diameter fails the comparison.
TEST(RenderGolden, MovingOneGrainByAQuarterDiameterFailsTheComparison) {
  State s = square_patch();
  RenderOptions o;
  o.legend = false;
  o.window = ViewWindow{0, 0, 3.2};
  const Image before = shared_renderer().render(s, nullptr, o);
  s.grains.back().x_d += 0.25;
  const Image after = shared_renderer().render(s, nullptr, o);
  CompareOptions opts;
  opts.threshold = kYiqThreshold;
  opts.max_differing_fraction = kMaxDifferingFraction;
  const CompareResult r = compare_images(after, before, opts);
  EXPECT_FALSE(r.passed) << r.summary();
  EXPECT_TRUE(compare_images(before, before, opts).passed);
}

}  // namespace
}  // namespace mg::render
