#pragma once
// A movie of one scene, rendered while it is simulated (docs/video.md): a simulation thread
// queues the state every K steps; the calling thread analyses it (geometric contacts), draws
// it with the OSMesa renderer and the overlay, converts it and feeds the encoder thread. The
// three stages overlap; no intermediate image files.
// Needs GL (render::Renderer); everything it is built from is tested without GL.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "render/image/image.hpp"
#include "render/render_options.hpp"
#include "scene/config.hpp"
#include "scene/state.hpp"
#include "video/frame_pipeline.hpp"
#include "video/movie_overlay.hpp"

namespace mg::video {

struct MovieOptions {
  std::filesystem::path out = "movie.mp4";
  int fps = 30;
  int every_steps = 0;              // K: a frame every K steps; 0 = real time, round(1/(fps dt))
  int width = 1280, height = 720;   // odd sizes are padded to even (video/color_convert.hpp)
  render::ColorMode color = render::ColorMode::Type;  // type or cluster (stable colours)
  int crf = 18;
  std::string preset = "veryfast";
  int threads = 1;                  // x264 threads (docs/video.md "Speed" for the choice)
  double hold_s = 1.0;              // the final state is shown this long at the end
  std::filesystem::path poster;     // non-empty: the last frame also as a PNG
  int msaa = 1;                     // samples per pixel; the shaders anti-alias every edge
  bool progress = true;             // progress line on stderr
  const std::atomic<bool>* interrupt = nullptr;  // set (Ctrl-C): stop and finish the file
  // Called with every distinct rendered frame (not the held copies): index, state, image.
  std::function<void(int, const State&, const render::Image&)> on_frame;
};

struct MovieResult {
  int frames = 0;                   // frames in the file, held copies included
  int rendered = 0;                 // distinct states rendered
  int every_steps = 0;              // K used
  bool interrupted = false;
  std::string stop_reason;          // physics::stop_reason_name of the run
  std::string codec;                // "libx264", or the fallback
  int width = 0, height = 0;        // encoded (even) size
  double wall_s = 0;                // whole command
  double simulate_s = 0;            // stepping (simulation thread, waits for the queue excluded)
  double analyse_s = 0;             // contact graph + clusters + tracking
  double render_s = 0;              // drawing and reading back the frames
  PipelineStats pipeline;           // conversion, encoding, waits
};

// Throws RuntimeFailure when GL is unavailable or the file cannot be written, InputError
// for bad options; in both cases no file is left behind.
MovieResult make_movie(const SceneConfig& config, const MovieOptions& options);

// A movie of saved frames (a run's trajectory.xyz), one movie frame each, without
// simulating: the same overlay, colours and encoding as make_movie; `config` gives the
// overlay's mixture and t_off. every_steps in the result: the steps between frames.
MovieResult make_movie_from_frames(const std::vector<State>& frames, const SceneConfig& config,
                                   const MovieOptions& options);

// What the overlay says of `config` (video/movie_overlay.hpp).
OverlayScene overlay_scene(const SceneConfig& config);

// K for `fps` and `dt_s` when every_steps = 0: one second of simulated time per second of
// movie, at least 1.
int real_time_every_steps(int fps, double dt_s);

}  // namespace mg::video
