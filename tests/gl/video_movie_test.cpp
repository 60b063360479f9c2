// magrains movie end to end (needs GL): a small scene filmed, decoded back and compared
// with the renderer's PNG images of the same states.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>

#include "analysis/analysis.hpp"
#include "core/error.hpp"
#include "render/gl/renderer.hpp"
#include "scene/placement.hpp"
#include "video/movie_overlay.hpp"
#include "render/image/image.hpp"
#include "scene/config.hpp"
#include "video/mp4_decoder.hpp"
#include "video/movie.hpp"

namespace fs = std::filesystem;
using namespace mg;

namespace {
fs::path test_dir(const std::string& name) {
  const fs::path d = fs::path(MAGRAINS_BINARY).parent_path() / "test-output" / "video" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// 40 grains propelled for 0.3 s, then relaxing until t_max = 0.6 s at the latest.
SceneConfig small_scene() {
  return default_config({"scene.n_grains=40", "propulsion.t_off_s=0.3", "stop.t_max_s=0.6"});
}

double psnr_rgb(const render::Image& a, const video::RgbaImage& b) {
  double se = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const double d = double(a.pixel(x, y)[c]) - b.rgba[(std::size_t(y) * b.width + x) * 4 + c];
        se += d * d;
      }
  const double mse = se / (3.0 * a.width * a.height);
  return mse == 0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
}
}  // namespace

// The file is H.264 in MP4 with every rendered frame (count, size, duration = frames/fps
// within one frame), and its first and last frames match the PNGs of the same states at
// PSNR >= 35 dB (crf 18).
TEST(VideoMovie, DecodedMovieHasAllFramesAndMatchesRendererPngsAtLeast35dB) {
  const fs::path dir = test_dir("movie_basic");
  video::MovieOptions o;
  o.out = dir / "m.mp4";
  o.width = 480;
  o.height = 360;
  o.fps = 25;
  o.every_steps = 25;
  o.hold_s = 0.2;  // 5 held frames
  o.color = render::ColorMode::Cluster;
  o.progress = false;
  int last_index = -1;
  o.on_frame = [&](int i, const State&, const render::Image& img) {
    if (i == 0) render::write_png(dir / "first.png", img);
    render::write_png(dir / "last.png", img);
    last_index = i;
  };
  const video::MovieResult r = video::make_movie(small_scene(), o);
  EXPECT_FALSE(r.interrupted);
  EXPECT_EQ(r.rendered, last_index + 1);
  EXPECT_EQ(r.frames, r.rendered + 5);
  EXPECT_GE(r.rendered, 1 + 300 / 25);  // at least the propelled phase, every 25 steps

  const video::DecodedVideo v = video::decode_mp4(o.out, {0, -1});
  EXPECT_EQ(v.info.codec, "h264");
  EXPECT_EQ(v.info.frame_count, r.frames);
  EXPECT_EQ(v.info.width, 480);
  EXPECT_EQ(v.info.height, 360);
  EXPECT_NEAR(v.info.duration_s, r.frames / 25.0, 1.0 / 25.0);
  ASSERT_EQ(v.frames.size(), 2u);
  const render::Image first = render::read_png(dir / "first.png");
  const render::Image last = render::read_png(dir / "last.png");
  EXPECT_GE(psnr_rgb(first, v.frames[0]), 35.0);
  EXPECT_GE(psnr_rgb(last, v.frames[1]), 35.0);
  // Frames differ from each other (the scene moves): the check can tell them apart.
  EXPECT_LT(psnr_rgb(first, v.frames[1]), psnr_rgb(last, v.frames[1]));
}

// Interrupted after 4 frames (the flag Ctrl-C sets): the run stops, the file is playable
// and holds exactly the frames rendered so far (no hold frames).
TEST(VideoMovie, InterruptedMovieIsPlayableWithFramesSoFar) {
  const fs::path dir = test_dir("movie_interrupt");
  std::atomic<bool> flag{false};
  video::MovieOptions o;
  o.out = dir / "i.mp4";
  o.width = 160;
  o.height = 120;
  o.every_steps = 10;
  o.progress = false;
  o.interrupt = &flag;
  o.on_frame = [&](int i, const State&, const render::Image&) {
    if (i == 3) flag = true;
  };
  const video::MovieResult r = video::make_movie(small_scene(), o);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.frames, 4);
  EXPECT_EQ(video::probe_mp4(o.out).frame_count, 4);
}

// An unwritable output fails before simulating, naming the path; nothing is left behind.
TEST(VideoMovie, UnwritableOutputFailsFirstAndLeavesNothing) {
  const fs::path dir = test_dir("movie_unwritable");
  video::MovieOptions o;
  o.out = dir / "missing" / "m.mp4";
  o.progress = false;
  bool rendered = false;
  o.on_frame = [&](int, const State&, const render::Image&) { rendered = true; };
  try {
    video::make_movie(small_scene(), o);
    FAIL() << "expected RuntimeFailure";
  } catch (const RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find(o.out.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(rendered);
  EXPECT_TRUE(fs::is_empty(dir));
}

// A movie of a saved trajectory (movie --from) is the frames rendered one by one: 4 saved
// states of a drifting 40-grain scene, filmed at crf 18 in type colours, decoded back;
// each decoded frame k matches the renderer's own picture of state k (the movie's overlay
// text) at PSNR >= 35 dB, and matches it better than the picture of any other state.
TEST(VideoMovie, MovieFromSavedFramesMatchesTheFramesRenderedOneByOne) {
  const fs::path dir = test_dir("movie_from_frames");
  const SceneConfig config = small_scene();
  std::vector<State> frames;
  State s = initial_state(config);
  for (int k = 0; k < 4; ++k) {
    frames.push_back(s);
    for (Grain& g : s.grains) g.x_d += 0.6, g.angle_rad += 0.5;
    s.time_s += 0.1;
    s.step += 100;
  }
  video::MovieOptions o;
  o.out = dir / "from.mp4";
  o.width = 320;
  o.height = 240;
  o.hold_s = 0;
  o.progress = false;
  const video::MovieResult r = video::make_movie_from_frames(frames, config, o);
  EXPECT_EQ(r.frames, 4);
  EXPECT_EQ(r.every_steps, 100);
  const video::DecodedVideo v = video::decode_mp4(o.out);
  ASSERT_EQ(v.frames.size(), 4u);
  render::Renderer renderer(320, 240, 4);
  std::vector<render::Image> one_by_one;
  for (const State& f : frames) {
    const analysis::Analysis a = analysis::analyse(f);
    render::RenderOptions ro;
    const video::OverlayText text =
        video::movie_overlay(video::overlay_scene(config), static_cast<int>(f.grains.size()), run::series_row(f, a, 0));
    ro.title = text.title;
    ro.caption = text.caption;
    one_by_one.push_back(renderer.render(f, &a, ro));
  }
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_GE(psnr_rgb(one_by_one[k], v.frames[k]), 35.0) << "frame " << k;
    for (std::size_t j = 0; j < 4; ++j)
      if (j != k) {
        EXPECT_LT(psnr_rgb(one_by_one[j], v.frames[k]), psnr_rgb(one_by_one[k], v.frames[k])) << k << " " << j;
      }
  }
}
