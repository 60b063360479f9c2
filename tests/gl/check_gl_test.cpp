// magrains check on real renders (OSMesa): the default tolerances catch one grain moved by
// 0.5 d at every grain scale from the default 45 d arena (the smallest grains on a 512 px
// picture) to a 10 d one, and the diff marks that grain; a one-pixel shift of a grain passes; a golden scene checks clean; the same
// scene with mu_1/mu_2 changed fails.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "check/check_image.hpp"
#include "check/check_render.hpp"
#include "check/check_run.hpp"
#include "check/check_tolerances.hpp"
#include "../unit/check_support.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "render/scene_layout.hpp"
#include "scene/config.hpp"
#include "scene/placement.hpp"

namespace mg::check {
namespace {

using render::Image;

render::Renderer& check_renderer() {
  static render::Renderer r(512, 512, kCheckMsaaSamples);
  return r;
}

render::WorldView view_of(const State& s) {
  render::DrawList scratch;
  return render::add_scene(scratch, check_renderer().fonts(), s, nullptr, check_render_options(),
                           render::Rect{0, 0, 512, 512});
}

Image picture(const State& s) { return check_renderer().render(s, nullptr, check_render_options()); }

struct RedPixels {
  long total = 0, near = 0;
};

// Red diff pixels, and those within `radius_px` of (cx, cy).
RedPixels red_pixels(const Image& diff, double cx, double cy, double radius_px) {
  RedPixels r;
  for (int y = 0; y < diff.height; ++y)
    for (int x = 0; x < diff.width; ++x) {
      const unsigned char* p = diff.pixel(x, y);
      if (p[0] > 200 && p[1] < 40 && p[2] < 40) {
        ++r.total;
        if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) <= radius_px) ++r.near;
      }
    }
  return r;
}

// Three scales of grain on the 512 px picture: the default arena (45 d, 10.6 px per d), the
// golden scenes' (20 d, 23.7 px/d) and a small one (10 d, 46 px/d); random placement.
struct Arena {
  double diameter_d;
  int n_grains;
};
constexpr Arena kArenas[] = {{45, 300}, {20, 64}, {10, 16}};

State arena_state(const std::string& mixture, const Arena& a) {
  return initial_state(default_config({"scene.mixture=\"" + mixture + "\"",
                                       "scene.arena_diameter_d=" + std::to_string(a.diameter_d),
                                       "scene.n_grains=" + std::to_string(a.n_grains)}));
}

// Moves grain `i` by `dx_d` along x and compares with the unmoved picture (default tolerances).
ImageVerdict moved(const State& s, int i, double dx_d) {
  State m = s;
  m.grains[static_cast<std::size_t>(i)].x_d += dx_d;
  const double px_per_d = check_px_per_d(check_renderer(), s, 512);
  return compare_with_golden(picture(m), picture(s), "golden.png", Tolerances{},
                             0.25 * units::kPi * px_per_d * px_per_d);
}

// Criterion: a move of 0.5 d changes about one grain's area (0.76 (px/d)^2 pixels, measured);
// the default limit is half a grain's area, so it fails at every scale.
TEST(CheckGl, GrainMovedByHalfADiameterFailsAtEveryScaleAndTheDiffMarksIt) {
  for (const Arena& arena : kArenas)
    for (const char* mixture : {"DD", "TT"}) {
      const State s = arena_state(mixture, arena);
      const render::WorldView v = view_of(s);
      for (int i : {0, arena.n_grains / 2, arena.n_grains - 1}) {
        const ImageVerdict r = moved(s, i, 0.5);
        const Grain& g = s.grains[static_cast<std::size_t>(i)];
        const RedPixels red =
            red_pixels(r.result.diff, v.to_x_px(g.x_d + 0.25), v.to_y_px(g.y_d), 1.1 * v.px_per_d);
        std::printf("%s %g d grain %d moved 0.5 d (%.1f px/d, allowed %ld): %s\n", mixture, arena.diameter_d, i,
                    v.px_per_d, r.allowed_pixels, r.result.summary().c_str());
        EXPECT_FALSE(r.ok) << mixture << " grain " << i << ": " << r.result.summary();
        EXPECT_GT(red.total, 0);
        EXPECT_EQ(red.near, red.total) << mixture << " grain " << i << ": red pixels away from the grain";
      }
    }
}

// Criterion: a shift of one pixel only changes the grain's rim (about 2 (px/d) pixels beyond
// the YIQ threshold, half of them recognised as anti-aliasing); it passes at every scale.
TEST(CheckGl, GrainShiftedByOnePixelPassesAtEveryScale) {
  for (const Arena& arena : kArenas)
    for (const char* mixture : {"DD", "TT"}) {
      const State s = arena_state(mixture, arena);
      const double one_px_d = 1.0 / view_of(s).px_per_d;
      for (int i : {0, arena.n_grains / 2, arena.n_grains - 1}) {
        const ImageVerdict r = moved(s, i, one_px_d);
        std::printf("%s %g d grain %d moved 1 px (allowed %ld): %s\n", mixture, arena.diameter_d, i,
                    r.allowed_pixels, r.result.summary().c_str());
        EXPECT_TRUE(r.ok) << mixture << " grain " << i << ": " << r.message;
        EXPECT_GT(r.result.differing_pixels + r.result.antialiased_pixels, 0);  // seen, but tolerated
      }
    }
}

// A copy of one golden scene (config and goldens) in a fresh folder.
void copy_golden_scene(const std::filesystem::path& to, const std::string& name) {
  const std::filesystem::path from = std::filesystem::path(MAGRAINS_SOURCE_DIR) / "tests/golden/scenes";
  for (const std::string ext : {".toml", ".golden.png", ".golden.json"})
    std::filesystem::copy_file(from / (name + ext), to / (name + ext));
}

CheckOptions quiet(const std::filesystem::path& dir) {
  CheckOptions o;
  o.dir = dir;
  o.progress = false;
  return o;
}

TEST(CheckGl, UnchangedGoldenScenePasses) {
  testing::TempDir dir;
  copy_golden_scene(dir.path(), "dt_coulomb");
  const CheckSummary s = run_check(quiet(dir.path()));
  ASSERT_EQ(s.cases.size(), 1u);
  EXPECT_EQ(s.cases[0].verdict, Verdict::Pass) << summary_text(s);
  EXPECT_EQ(s.exit_code, 0);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "check-out" / "report.html"));
}

// mu_1/mu_2 = 1 -> 0.5 changes the assembly: picture and figures fail, with evidence written.
TEST(CheckGl, DipoleRatioChangedFailsWithEvidence) {
  testing::TempDir dir;
  copy_golden_scene(dir.path(), "dd_coulomb");
  const std::filesystem::path cfg = dir.path() / "dd_coulomb.toml";
  std::string text = testing::read_text(cfg);
  text.replace(text.find("[scene]\n"), 8, "[scene]\ndipole_ratio = 0.5\n");
  testing::write_text(cfg, text);
  const CheckSummary s = run_check(quiet(dir.path()));
  ASSERT_EQ(s.cases.size(), 1u);
  EXPECT_EQ(s.cases[0].verdict, Verdict::Fail) << summary_text(s);
  EXPECT_EQ(s.exit_code, 1);
  ASSERT_FALSE(s.cases[0].messages.empty());
  EXPECT_EQ(s.cases[0].messages[0].rfind("picture: ", 0), 0u) << s.cases[0].messages[0];
  const std::filesystem::path out = dir.path() / "check-out";
  EXPECT_TRUE(std::filesystem::exists(out / "dd_coulomb.actual.png"));
  EXPECT_TRUE(std::filesystem::exists(out / "dd_coulomb.diff.png"));
  EXPECT_TRUE(std::filesystem::exists(out / "dd_coulomb.figures.txt"));
  const std::string html = testing::read_text(out / "report.html");
  EXPECT_NE(html.find("dd_coulomb.diff.png"), std::string::npos);
}

TEST(CheckGl, BadToleranceFileStopsBeforeAnySimulation) {
  testing::TempDir dir;
  copy_golden_scene(dir.path(), "tt_seed");
  testing::write_text(dir.path() / "check.toml", "yiq = 0.1\n");
  EXPECT_THROW(run_check(quiet(dir.path())), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "check-out"));
}

}  // namespace
}  // namespace mg::check
