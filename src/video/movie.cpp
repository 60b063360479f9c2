#include "video/movie.hpp"

#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <thread>

#include "analysis/analysis.hpp"
#include "core/bounded_queue.hpp"
#include "core/clock.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "render/cluster_coloring.hpp"
#include "render/color.hpp"
#include "render/gl/renderer.hpp"
#include "run/run_scene.hpp"
#include "run/time_series.hpp"
#include "scene/placement.hpp"
#include "video/cluster_tracker.hpp"
#include "video/movie_overlay.hpp"

namespace mg::video {

OverlayScene overlay_scene(const SceneConfig& c) { return {c.mixture, c.dipole_ratio, c.mix_ratio, c.t_off_s}; }

int real_time_every_steps(int fps, double dt_s) {
  if (fps < 1 || !(dt_s > 0)) return 1;
  return std::max(1, static_cast<int>(std::lround(1.0 / (fps * dt_s))));
}

namespace {

void check_options(const MovieOptions& o) {
  if (o.color != render::ColorMode::Type && o.color != render::ColorMode::Cluster)
    throw InputError("movie: --color must be type or cluster");
  if (o.every_steps < 0) throw InputError("movie: --every must be >= 1 (0 = real time)");
  if (o.width < 16 || o.height < 16 || o.width > 7680 || o.height > 4320)
    throw InputError("movie: --size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                     " must be between 16x16 and 7680x4320");
  if (!(o.hold_s >= 0 && o.hold_s <= 60)) throw InputError("movie: --hold must be in 0..60 s");
}

// What every movie does with a state: analyse it, colour it (stable cluster colours),
// write the overlay, draw it and feed the encoder; then hold the last frame and finish.
class Filming {
 public:
  Filming(const SceneConfig& config, const MovieOptions& o, MovieResult& res, int expected_frames, double t_expect_s)
      : config_(config), o_(o), res_(res), expected_frames_(expected_frames), t_expect_s_(t_expect_s),
        progress_("movie", "frames", o.progress) {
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
    renderer_ = std::make_unique<render::Renderer>(o.width, o.height, o.msaa);
    pipe_ = std::make_unique<FramePipeline>(std::move(encoder), ConvertOn::Producer);
    ro_.color = o.color;
  }

  void emit(const State& s) {
    const auto t0 = WallClock::now();
    const analysis::Analysis a = analysis::analyse(s);
    if (o_.color == render::ColorMode::Cluster) {
      tracker_.update(a.cluster);
      ro_.color_slot = tracker_.color_slots(render::palette::kClusterColors, render::cluster_neighbours(s, a));
    }
    // The numbers of series.csv, from the same code (the kinetic energy is not shown).
    const OverlayText text =
        movie_overlay(overlay_scene(config_), static_cast<int>(s.grains.size()), run::series_row(s, a, 0.0));
    ro_.title = text.title;
    ro_.caption = text.caption;
    const auto t1 = WallClock::now();
    res_.analyse_s += seconds_between(t0, t1);
    renderer_->render_into(frame_, s, &a, ro_);
    res_.render_s += seconds_since(t1);
    if (o_.on_frame) o_.on_frame(res_.rendered, s, frame_);
    pipe_->push(frame_.rgba.data());
    ++res_.rendered;
    ++res_.frames;
    char detail[96];
    std::snprintf(detail, sizeof detail, "t %.2f s, %s", s.time_s, movie_phase(s.time_s, config_.t_off_s));
    // The length is known while the grains are propelled; after that the energy decides.
    progress_.update(res_.frames, s.time_s < t_expect_s_ ? expected_frames_ : 0, detail);
  }

  // Holds the last frame (unless interrupted), finishes the file, then the poster.
  void finish(bool hold) {
    if (hold)
      for (int i = 0, n = static_cast<int>(std::lround(o_.hold_s * o_.fps)); i < n; ++i) {
        pipe_->push(frame_.rgba.data());
        ++res_.frames;
      }
    pipe_->finish();  // the movie first: a failing poster must not cost it
    if (!o_.poster.empty()) render::write_png(o_.poster, frame_);
    progress_.finish(std::to_string(res_.frames) + " frames, " + res_.stop_reason);
    res_.pipeline = pipe_->stats();
  }

 private:
  const SceneConfig& config_;
  const MovieOptions& o_;
  MovieResult& res_;
  int expected_frames_;
  double t_expect_s_;
  Progress progress_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<FramePipeline> pipe_;
  ClusterTracker tracker_;
  render::Image frame_;
  render::RenderOptions ro_;
};

// The simulation on a thread of its own, one state every K steps into a short queue, so
// that stepping overlaps with the drawing of the frames before (docs/video.md "Pipeline").
class SimulationThread {
 public:
  SimulationThread(const SceneConfig& config, int every_steps) : queue_(kQueuedStates) {
    thread_ = std::thread([this, &config, every_steps] { simulate(config, every_steps); });
  }
  ~SimulationThread() { stop(); }
  SimulationThread(const SimulationThread&) = delete;
  SimulationThread& operator=(const SimulationThread&) = delete;

  // The next state to film; empty when the run is over (or stopped).
  std::optional<State> next() { return queue_.pop(); }
  // Stops the run at its next step and waits for the thread; then rethrows its error.
  void stop() {
    stop_ = true;
    queue_.close();
    if (thread_.joinable()) thread_.join();
  }
  void rethrow_error() const {
    if (error_) std::rethrow_exception(error_);
  }
  const run::RunResult& run() const { return run_; }
  double push_wait_s() const { return push_wait_s_; }

 private:
  static constexpr std::size_t kQueuedStates = 4;  // a few hundred grains: ~100 kB
  void simulate(const SceneConfig& config, int K) {
    try {
      std::int64_t last_step = 0;  // the initial state is filmed by the caller
      auto push = [&](const State& s) {
        const auto t0 = WallClock::now();
        if (!queue_.push(s)) stop_ = true;
        push_wait_s_ += seconds_since(t0);
        last_step = s.step;
      };
      run::RunOptions run_opts;
      run_opts.progress = false;
      run_opts.label = "movie";
      run_opts.interrupt = &stop_;
      run_opts.on_step = [&](const physics::Simulation& sim) {
        if (sim.state().step % K == 0) push(sim.state());
      };
      run_ = run::run_scene(config, run_opts);
      if (!stop_ && run_.final_state.step != last_step) push(run_.final_state);
    } catch (...) {
      error_ = std::current_exception();
    }
    queue_.close();
  }

  BoundedQueue<State> queue_;
  std::atomic<bool> stop_{false};
  run::RunResult run_;
  double push_wait_s_ = 0;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace

MovieResult make_movie(const SceneConfig& config, const MovieOptions& o) {
  const auto t_start = WallClock::now();
  check_options(o);
  MovieResult res;
  res.every_steps = o.every_steps > 0 ? o.every_steps : real_time_every_steps(o.fps, config.dt_s);
  const double t_expect_s = std::max(config.t_off_s, config.min_time_s);
  const int hold_frames = static_cast<int>(std::lround(o.hold_s * o.fps));
  const int expected_frames =
      static_cast<int>(std::floor(t_expect_s / config.dt_s / res.every_steps)) + 1 + hold_frames;
  Filming film(config, o, res, expected_frames, t_expect_s);

  SimulationThread sim(config, res.every_steps);
  film.emit(initial_state(config));
  while (std::optional<State> s = sim.next()) {
    if (o.interrupt && o.interrupt->load()) {
      res.interrupted = true;  // the frames so far make the movie; no hold
      break;
    }
    film.emit(*s);
  }
  sim.stop();
  sim.rethrow_error();
  const run::RunResult& run = sim.run();
  res.simulate_s = run.outcome.wall_s - sim.push_wait_s();
  res.stop_reason = res.interrupted ? "interrupted" : physics::stop_reason_name(run.outcome.reason);
  film.finish(!res.interrupted);
  res.wall_s = seconds_since(t_start);
  return res;
}

MovieResult make_movie_from_frames(const std::vector<State>& frames, const SceneConfig& config,
                                   const MovieOptions& o) {
  const auto t_start = WallClock::now();
  check_options(o);
  if (frames.empty()) throw InputError("movie: the trajectory holds no frame");
  MovieResult res;
  res.every_steps = frames.size() > 1 ? static_cast<int>(frames[1].step - frames[0].step) : 0;
  res.stop_reason = "trajectory";
  Filming film(config, o, res, static_cast<int>(frames.size()), frames.back().time_s + 1);
  for (const State& s : frames) {
    if (o.interrupt && o.interrupt->load()) {
      res.interrupted = true;
      break;
    }
    film.emit(s);
  }
  film.finish(!res.interrupted);
  res.wall_s = seconds_since(t_start);
  return res;
}

}  // namespace mg::video
