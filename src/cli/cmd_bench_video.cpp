// magrains bench-video: speed of colour conversion, encoding and the movie pipeline.
#include <cstdio>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/flag_checks.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "video/video_benchmark.hpp"

namespace mg::cli {
void add_bench_video_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "bench-video", "Measure frames/s of RGBA->YUV conversion, H.264 encoding and the movie pipeline");
  auto opts = std::make_shared<video::VideoBenchmarkOptions>();
  auto csv = std::make_shared<std::string>();
  auto quick = std::make_shared<bool>(false);
  cmd->add_option("--frames", opts->frames, "Frames per measurement")->check(CLI::Range(10, 100000));
  cmd->add_option("--crf", opts->crf, "x264 constant rate factor")->check(CLI::Range(0, 51));
  cmd->add_option("--render-ms", opts->render_ms_1080p,
                  "Stand-in render cost per 1920x1080 frame, in ms (scaled by pixels)")
      ->check(finite_range(0.0, 1000.0));
  cmd->add_option("--presets", opts->presets, "x264 presets to measure");
  cmd->add_option("--csv", *csv, "Also write the rows as CSV to this file");
  cmd->add_flag("--quick", *quick, "One small size (640x360), 30 frames: a smoke test");
  cmd->callback([opts, csv, quick, &exit_code] {
    if (*quick) {
      opts->sizes = {{640, 360}};
      opts->frames = 30;
    }
    const auto rows = video::run_video_benchmark(std::cout, *opts);
    if (!csv->empty()) write_file_atomically(*csv, video::benchmark_csv(rows));
    exit_code = 0;
  });
}
}  // namespace mg::cli
