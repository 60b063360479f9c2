#include "video/movie.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "analysis/analysis.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "render/color.hpp"
#include "render/renderer.hpp"
#include "run/run_scene.hpp"
#include "scene/placement.hpp"
#include "video/cluster_tracker.hpp"
#include "video/movie_overlay.hpp"

namespace mg::video {

namespace {
using Clock = std::chrono::steady_clock;
double since_s(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

int real_time_every_steps(int fps, double dt_s) {
  if (fps < 1 || !(dt_s > 0)) return 1;
  return std::max(1, static_cast<int>(std::lround(1.0 / (fps * dt_s))));
}

MovieResult make_movie(const SceneConfig& config, const MovieOptions& o) {
  const auto t_start = Clock::now();
  if (o.color != render::ColorMode::Type && o.color != render::ColorMode::Cluster)
    throw InputError("movie: --color must be type or cluster");
  if (o.every_steps < 0) throw InputError("movie: --every must be >= 1 (0 = real time)");
  if (o.width < 16 || o.height < 16 || o.width > 7680 || o.height > 4320)
    throw InputError("movie: --size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                     " must be between 16x16 and 7680x4320");
  if (o.hold_s < 0 || o.hold_s > 60) throw InputError("movie: --hold must be in 0..60 s");

  MovieResult res;
  res.every_steps = o.every_steps > 0 ? o.every_steps : real_time_every_steps(o.fps, config.dt_s);
  const int K = res.every_steps;

  // The encoder first: an unwritable path fails before any simulation time is spent.
  EncoderSettings es;
  es.fps = o.fps;
  es.crf = o.crf;
  es.preset = o.preset;
  es.threads = o.threads;
  auto encoder = std::make_unique<Mp4Encoder>(o.out, o.width, o.height, es);
  res.codec = encoder->codec_name();
  res.width = encoder->encoded_width();
  res.height = encoder->encoded_height();
  render::Renderer renderer(o.width, o.height, o.msaa);
  FramePipeline pipe(std::move(encoder), ConvertOn::Producer);

  ClusterTracker tracker;
  render::Image frame;
  render::RenderOptions ro;
  ro.color = o.color;
  std::int64_t last_step = -1;
  const double t_expect_s = std::max(config.t_off_s, config.min_time_s);
  const int hold_frames = static_cast<int>(std::lround(o.hold_s * o.fps));
  const int expected_frames =
      static_cast<int>(std::floor(t_expect_s / config.dt_s / K)) + 1 + hold_frames;
  Progress progress("movie", "frames", o.progress);

  double emit_s = 0;  // everything the producer does per frame besides stepping
  auto emit = [&](const State& s) {
    const auto t0 = Clock::now();
    const analysis::Analysis a = analysis::analyse(s);
    if (o.color == render::ColorMode::Cluster) {
      tracker.update(a.cluster);
      ro.color_slot = tracker.color_slots(render::palette::kClusterColors);
    }
    const OverlayText text = movie_overlay(config.mixture, static_cast<int>(s.grains.size()), s.time_s,
                                           config.t_off_s, a.mean_degree_type1, a.cluster_count);
    ro.title = text.title;
    ro.caption = text.caption;
    const auto t1 = Clock::now();
    res.analyse_s += std::chrono::duration<double>(t1 - t0).count();
    renderer.render_into(frame, s, &a, ro);
    res.render_s += since_s(t1);
    if (o.on_frame) o.on_frame(res.rendered, s, frame);
    pipe.push(frame.rgba.data());
    ++res.rendered;
    ++res.frames;
    last_step = s.step;
    emit_s += since_s(t0);
    char detail[96];
    std::snprintf(detail, sizeof detail, "t %.2f s, %s", s.time_s, movie_phase(s.time_s, config.t_off_s));
    // The length is known while the grains are propelled; after that the energy decides.
    progress.update(res.frames, s.time_s < t_expect_s ? expected_frames : 0, detail);
  };

  const State initial = initial_state(config);
  emit(initial);
  run::RunOptions run_opts;
  run_opts.progress = false;
  run_opts.label = "movie";
  run_opts.interrupt = o.interrupt;
  run_opts.on_step = [&](const physics::Simulation& sim) {
    if (sim.state().step % K == 0) emit(sim.state());
  };
  const double emit_before_s = emit_s;
  const run::RunResult run = run::run_scene(config, run_opts);
  res.simulate_s = run.outcome.wall_s - (emit_s - emit_before_s);
  res.stop_reason = physics::stop_reason_name(run.outcome.reason);
  res.interrupted = run.outcome.reason == physics::StopReason::Interrupted;
  if (run.final_state.step != last_step) emit(run.final_state);
  if (!res.interrupted)
    for (int i = 0; i < hold_frames; ++i) {
      pipe.push(frame.rgba.data());
      ++res.frames;
    }
  pipe.finish();  // the movie first: a failing poster must not cost it
  if (!o.poster.empty()) render::write_png(o.poster, frame);
  progress.finish(std::to_string(res.frames) + " frames, " + res.stop_reason);
  res.pipeline = pipe.stats();
  res.wall_s = since_s(t_start);
  return res;
}

}  // namespace mg::video
