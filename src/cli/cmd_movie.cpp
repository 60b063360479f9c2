// magrains movie [CONFIG] [--fps 30] [--every K] [--size WxH] [--color type|cluster]
//                [--crf N] [--msaa N] [--out FILE.mp4]: a scene simulated and filmed (docs/video.md).
// magrains movie --from RUN_DIR/trajectory.xyz [...]: the saved frames filmed, no simulation.
#include <cstdio>
#include <filesystem>
#include <regex>

#include "cli/commands.hpp"
#include "cli/flag_checks.hpp"
#include "cli/render_args.hpp"
#include "cli/scene_args.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "io/xyz.hpp"
#include "render/render_options.hpp"
#include "video/movie.hpp"

namespace mg::cli {

namespace {
void parse_size(const std::string& text, int& w, int& h) {
  std::smatch m;
  static const std::regex re(R"(^(\d{1,5})x(\d{1,5})$)");
  if (!std::regex_match(text, m, re))
    throw InputError("movie: --size '" + text + "' must be WIDTHxHEIGHT in pixels, e.g. 1280x720");
  w = std::stoi(m[1]);
  h = std::stoi(m[2]);
}
}  // namespace

void add_movie_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("movie", "Simulate a scene and film it: H.264 MP4 rendered while it runs");
  auto args = std::make_shared<SceneArgs>();
  auto opt = std::make_shared<video::MovieOptions>();
  auto size = std::make_shared<std::string>("1280x720");
  auto color = std::make_shared<std::string>("type");
  auto out = std::make_shared<std::string>("movie.mp4");
  auto poster = std::make_shared<std::string>();
  auto from = std::make_shared<std::string>();
  add_scene_args(*cmd, *args);
  cmd->add_option("--from", *from,
                  "Film this trajectory.xyz (one frame per saved state; its config.toml beside it) instead of simulating");
  cmd->add_option("--fps", opt->fps, "Frames per second of the movie")->capture_default_str()->check(CLI::Range(1, 240));
  cmd->add_option("--every", opt->every_steps, "A frame every K steps (default: real time, 1/(fps dt))")->check(CLI::Range(1, 100000000));
  cmd->add_option("--size", *size, "Frame size WIDTHxHEIGHT in pixels (odd sizes padded to even)")->capture_default_str();
  cmd->add_option("--color", *color, "Grain colours: type, or cluster (stable across frames)")->capture_default_str();
  cmd->add_option("--crf", opt->crf, "x264 constant rate factor, 0 (lossless) .. 51; 18 is near transparent")->capture_default_str()->check(CLI::Range(0, 51));
  cmd->add_option("--preset", opt->preset, "x264 preset (ultrafast .. veryslow)")->capture_default_str();
  cmd->add_option("--threads", opt->threads, "Encoder threads, 0 = automatic")->capture_default_str()->check(CLI::Range(0, 64));
  cmd->add_option("--msaa", opt->msaa, "Samples per pixel (1: the shaders' own anti-aliasing, as good on these shapes)")
      ->capture_default_str()->check(CLI::IsMember({1, 2, 4, 8, 16}));
  cmd->add_option("--hold", opt->hold_s, "Seconds the final state stays on screen")->capture_default_str()->check(finite_range(0, 60));
  cmd->add_option("--poster", *poster, "Also write the last frame as this PNG")->check(non_empty_path());
  cmd->add_option("--out", *out, "Output movie (.mp4)")->capture_default_str()->check(non_empty_path());
  cmd->callback([args, opt, size, color, out, poster, from, &exit_code] {
    std::vector<State> frames;
    SceneConfig config;
    if (from->empty()) {
      config = resolve_scene(*args);
    } else {
      if (!args->config_path.empty() || args->seed || !args->sets.empty() || opt->every_steps != 0)
        throw InputError("movie: --from films a saved trajectory (one frame per saved state); CONFIG, --seed, --set "
                         "and --every do not apply");
      const std::filesystem::path beside = std::filesystem::path(*from).parent_path() / "config.toml";
      frames = io::read_xyz_frames(*from);
      config = std::filesystem::exists(beside) ? load_config_file(beside.string()) : default_config({});
    }
    // Before any simulation: a movie that cannot be written is found now, not after the run.
    check_output_path(*out, ".mp4");
    if (!poster->empty()) check_output_path(*poster, ".png", "--poster");
    parse_size(*size, opt->width, opt->height);
    opt->color = render::parse_color_mode(*color);
    if (opt->color == render::ColorMode::Degree)
      throw InputError("movie: --color '" + *color + "' must be type or cluster");
    opt->out = *out;
    opt->poster = *poster;
    install_interrupt_handler();
    opt->interrupt = interrupt_flag();
    const video::MovieResult r =
        from->empty() ? video::make_movie(config, *opt) : video::make_movie_from_frames(frames, config, *opt);
    const double n = r.rendered > 0 ? r.rendered : 1;
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(*out, ec);
    std::fprintf(stderr,
                 "magrains: wrote %s: %d frames %dx%d at %d fps, %s %s crf %d, %.1f MB; every %d steps; "
                 "%.1f rendered frames per wall s (per frame: simulate %.1f ms, analyse %.1f ms, "
                 "render %.1f ms, convert %.1f ms, encode %.1f ms)\n",
                 out->c_str(), r.frames, r.width, r.height, opt->fps, r.codec.c_str(), opt->preset.c_str(),
                 opt->crf, ec ? 0.0 : bytes / 1e6, r.every_steps, r.rendered / r.wall_s,
                 1e3 * r.simulate_s / n, 1e3 * r.analyse_s / n, 1e3 * r.render_s / n,
                 1e3 * r.pipeline.convert_s / n, 1e3 * r.pipeline.encode_s / r.frames);
    if (!poster->empty()) std::fprintf(stderr, "magrains: wrote %s\n", poster->c_str());
    exit_code = 0;
    if (r.interrupted) exit_code = kExitInterrupted;
    if (r.stop_reason == "unstable") {
      std::fprintf(stderr, "magrains: run unstable (the movie ends at the last good state)\n");
      exit_code = kExitRuntimeFailure;
    }
  });
}

}  // namespace mg::cli
