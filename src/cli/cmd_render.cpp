// magrains render RUN_DIR|STATE.xyz|CONFIG [--color type|cluster|degree] [--contacts]
//                [--size WxH] [--width column|page|LEN] [--out FILE.png|.svg|.pdf] [--dpi D] [--msaa N]
//                [--title T] [--transparent]
// magrains render --bench: the renderer benchmark of docs/rendering.md.
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <optional>
#include <tuple>

#include "analysis/analysis.hpp"
#include "bench/render_bench.hpp"
#include "cli/commands.hpp"
#include "cli/flag_checks.hpp"
#include "cli/render_args.hpp"
#include "cli/scene_args.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/print_width.hpp"
#include "render/page/state_picture.hpp"
#include "run/run_scene.hpp"
#include "scene/limits.hpp"

namespace mg::cli {
namespace {

struct RenderArgs {
  std::string input;
  std::string color = "type";
  bool contacts = false;
  bool no_markers = false;
  bool no_headings = false;
  bool transparent = false;
  std::string size = "1600x1200";
  bool size_given = false;
  std::string width;                 // --width: the printed width; empty: sizes in pixels
  std::string out;
  std::string title;
  int msaa = 4;
  double dpi = 0;                    // --dpi: PNG pHYs, PDF/SVG page size; 0: none
  std::optional<double> time_s;      // --time: the trajectory frame nearest this time
  std::optional<long long> frame;    // --frame: this trajectory frame (0 = the first)
  bool bench = false;
  int bench_frames = 30;
  SceneArgs scene;  // --seed / --set when INPUT is a config
};

std::filesystem::path default_out(const std::filesystem::path& input, bool from_trajectory) {
  if (std::filesystem::is_directory(input)) return input / (from_trajectory ? "frame.png" : "final.png");
  if (input.extension() == ".xyz") return std::filesystem::path(input).replace_extension(".png");
  return std::filesystem::path(input.stem().string() + ".png");
}

// The renderer benchmark: every size and MSAA of the table in docs/rendering.md, then the
// error against a 16-sample reference; or, with --size (and --msaa), that one case alone.
void run_bench(int frames, std::optional<std::pair<int, int>> size, std::optional<int> msaa) {
  std::vector<std::pair<int, int>> sizes = {{640, 360}, {1280, 720}, {1920, 1080}, {3840, 2160}};
  std::vector<int> samples = {4, 1};
  if (size) sizes = {*size};
  if (msaa) check_msaa(*msaa), samples = {*msaa};
  std::vector<bench::RenderBenchResult> results;
  for (auto [w, h] : sizes)
    for (int m : samples) {
      bench::RenderBenchCase c;
      c.width = w, c.height = h, c.msaa = m;
      results.push_back(bench::bench_render(c, frames));
      std::fprintf(stderr, "render bench: %dx%d msaa %d: %.2f ms\n", w, h, m, results.back().mean_ms);
    }
  std::fputs(bench::render_bench_table(results).c_str(), stdout);
  if (!size && !msaa) std::fputs(bench::msaa_error_table(bench::msaa_error(1920, 1080, {1, 2, 4})).c_str(), stdout);
}

void run_render(const RenderArgs& a) {
  // Every check that can fail on bad input comes before any simulation or drawing.
  render::RenderOptions opt =
      render::render_options_of({a.color, a.contacts, !a.no_markers, !a.no_headings, a.transparent});
  auto [w, h] = parse_size(a.size);
  // --width: the canvas is that width at --dpi (300 by default), 3/4 as high; with --size,
  // the size's pixels printed at that width (its resolution follows).
  double dpi = a.dpi;
  std::string size_text = a.size;
  if (!a.width.empty()) {
    const double cm = parse_print_width_cm(a.width);
    if (a.size_given) {
      if (dpi > 0) throw InputError("--dpi: not with both --width and --size, which give the resolution");
      dpi = render::print_resolution(a.size, w, a.width, cm);
    } else {
      if (dpi == 0) dpi = kPrintDpi;
      std::tie(w, h) = render::print_canvas_size(a.width, cm, dpi, 0.75);
      size_text = std::to_string(w) + "x" + std::to_string(h) + " (--width " + a.width + ")";
    }
  }
  if (a.input.empty()) throw InputError("render: give a run folder, a state .xyz or a config .toml");
  const std::filesystem::path input(a.input);
  const bool moment = a.time_s || a.frame;
  if (a.time_s && a.frame) throw InputError("render: give --time or --frame, not both");
  if (a.frame && *a.frame < 0) throw InputError("--frame " + std::to_string(*a.frame) + ": expected a frame index >= 0");
  if (moment && !is_saved_state(input))
    throw InputError("--time/--frame: " + a.input + " is not a run folder or a trajectory .xyz");
  const std::filesystem::path out =
      a.out.empty() ? default_out(input, moment) : std::filesystem::path(a.out);
  check_picture_output(out);
  check_msaa(a.msaa);

  // Files are read and a config is checked before the canvas is made (no GL work for an input
  // that fails to read); the canvas is made before any simulation, so that a size GL cannot
  // draw fails first.
  State state;
  std::optional<SceneConfig> config;
  std::string moment_caption;
  const bool simulate = !moment && !is_saved_state(input);
  if (moment) {
    TrajectoryMoment m = load_trajectory_moment(input, a.time_s, a.frame);
    state = std::move(m.state);
    config = std::move(m.config);
    moment_caption = m.caption;
  } else if (!simulate) {
    LoadedState loaded = load_saved_state(input);
    state = std::move(loaded.state);
    config = std::move(loaded.config);
  } else {
    SceneArgs scene = a.scene;
    scene.config_path = a.input;
    config = resolve_scene(scene);
  }
  const auto renderer = render::picture_renderer(w, h, a.msaa, size_text);
  if (simulate) {
    install_interrupt_handler();
    run::RunOptions ro;
    ro.interrupt = interrupt_flag();
    ro.label = "render: simulating";
    state = run::run_scene(*config, ro).final_state;
  }
  const analysis::Analysis analysis = analysis::analyse(state);
  opt.title = !a.title.empty() ? a.title : config ? scene_title(*config) : std::string();
  opt.caption = moment ? moment_caption : time_caption(state);
  render::write_state_picture(out, *renderer, state, analysis, render::StatePicture{opt, w, h, dpi, a.transparent, !a.width.empty()});
  std::fprintf(stderr, "magrains: wrote %s (%dx%d, %s colours%s)\n", out.c_str(), w, h, a.color.c_str(),
               a.contacts ? ", contacts" : "");
}

}  // namespace

void add_render_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("render", "Draw a saved state (run folder or .xyz) or a simulated config as PNG, SVG or PDF");
  auto a = std::make_shared<RenderArgs>();
  cmd->add_option("input", a->input, "RUN_DIR, STATE.xyz or CONFIG.toml");
  cmd->add_option("--color", a->color, "Colour mode: type, cluster or degree")->capture_default_str();
  cmd->add_flag("--contacts", a->contacts, "Overlay the contact network");
  cmd->add_flag("--no-markers", a->no_markers, "Leave out the dipole-sign markers");
  cmd->add_flag("--no-headings", a->no_headings, "Leave out the heading marks (triangle vertex 0, disk axis)");
  cmd->add_flag("--transparent", a->transparent, "Transparent background (RGBA PNG)");
  cmd->add_option("--size", a->size, "Image size WxH in pixels")->capture_default_str();
  add_print_width_option(cmd, a->width);
  cmd->add_option("--out", a->out, "Output .png, .svg or .pdf (default: RUN_DIR/final.png, STATE.png, CONFIG.png)")->check(non_empty_path());
  cmd->add_option("--title", a->title, "Title (default: mixture and ratios from the config)");
  cmd->add_option("--time", a->time_s, "Draw the trajectory frame nearest this time (s; RUN_DIR/trajectory.xyz or a trajectory .xyz)")
      ->check(finite_range(limits::kTime_s.lo, limits::kTime_s.hi));  // checked as typed: 1e400 is echoed, not inf
  cmd->add_option("--frame", a->frame, "Draw this trajectory frame (0 = the first)");
  add_dpi_option(cmd, a->dpi);
  cmd->add_option("--msaa", a->msaa, "Samples per pixel (1 = shader anti-aliasing only)")->capture_default_str();
  cmd->add_option("--seed", a->scene.seed, "Scene seed when INPUT is a config")->check(seed_check());
  cmd->add_option("--set", a->scene.sets, "key=value overrides when INPUT is a config");
  cmd->add_flag("--bench", a->bench, "Time the renderer (docs/rendering.md) and print a table; with --size (and --msaa), that case alone");
  cmd->add_option("--bench-frames", a->bench_frames, "Frames per benchmark case")->capture_default_str()->check(CLI::Range(1, 100000));
  cmd->callback([a, cmd, &exit_code] {
    if (a->bench) {
      std::optional<std::pair<int, int>> size;
      std::optional<int> msaa;
      if (cmd->count("--size") > 0) size = parse_size(a->size);
      if (cmd->count("--msaa") > 0) msaa = a->msaa;
      run_bench(a->bench_frames, size, msaa);
    } else {
      a->size_given = cmd->count("--size") > 0;
      run_render(*a);
    }
    exit_code = 0;
  });
}

}  // namespace mg::cli
