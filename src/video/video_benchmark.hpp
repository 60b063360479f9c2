#pragma once
// The video benchmark behind `magrains bench-video` (docs/video.md "Speed"): frames per
// second of colour conversion alone, of the encoder alone (one thread and automatic
// threads) and of the whole two-thread pipeline with a stand-in renderer, at each size.

#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace mg::video {

struct VideoBenchmarkOptions {
  std::vector<std::pair<int, int>> sizes = {{1280, 720}, {1920, 1080}};
  std::vector<std::string> presets = {"veryfast", "ultrafast"};
  int frames = 120;            // frames per measurement
  int crf = 18;
  int grains = 600;            // disks in the synthetic scene
  // Stand-in renderer cost per frame at 1920x1080, in ms of busy CPU on the producer thread
  // (scaled by pixel count for other sizes): about what the OSMesa renderer takes there
  // (docs/video.md, "Speed", says where the value comes from).
  double render_ms_1080p = 7.5;
  std::string out_dir;         // where the temporary movies go; empty = system temp dir
};

struct VideoBenchmarkRow {
  std::string what;            // "convert", "encode", "pipeline"
  int width = 0, height = 0;
  std::string preset;          // empty for "convert"
  std::string threads;         // "1" or "auto"; for pipeline also where conversion ran
  double fps = 0;              // frames per wall second
  double ms_per_frame_render = 0, ms_per_frame_convert = 0, ms_per_frame_encode = 0;
  double of_encoder = 0;       // pipeline fps / encoder-alone fps at the same settings
  double cpu_ms_per_frame = 0; // process CPU time per frame (all threads): load-independent
  // Pipeline with one encoder thread only: the rate if each side had a core of its own,
  // frames / max(producer thread CPU s, CPU s of all other threads); and that over the
  // encoder's own CPU-bound rate 1000 / (encoder CPU ms per frame). Still meaningful on a
  // loaded machine, where the wall-clock rates are not.
  double cpu_bound_fps = 0, cpu_bound_of_encoder = 0;
  double load_average = 0;     // 1-minute load average when the row was measured
};

// Runs everything, prints a Markdown table to `out` as it goes, returns the rows.
std::vector<VideoBenchmarkRow> run_video_benchmark(std::ostream& out,
                                                   const VideoBenchmarkOptions& options = {});

// The rows as CSV (header line first).
std::string benchmark_csv(const std::vector<VideoBenchmarkRow>& rows);

}  // namespace mg::video
