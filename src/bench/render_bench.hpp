#pragma once
// Renderer benchmark (docs/rendering.md, "Speed"): frames of a clustered 300-grain state,
// drawn, resolved and read back, timed over many frames with one reused Renderer.

#include <cstdint>
#include <string>
#include <vector>

#include "scene/state.hpp"

namespace mg::bench {

struct RenderBenchCase {
  int width = 1920, height = 1080;
  int msaa = 4;
  int grains = 300;
  bool contacts = true;
};

struct RenderBenchResult {
  RenderBenchCase c;
  int frames = 0;
  double mean_ms = 0, min_ms = 0;  // wall time per frame: draw list, GL draw, resolve, read-back
  double cpu_ms = 0;               // process CPU time per frame (all threads): immune to a
                                   // busy machine; with LP_NUM_THREADS=0 it is one core's work
};

// A state of `grains` disks and triangles of both types in touching clusters (hexagonal
// patches and chains) spread over the arena, as after self-assembly. Deterministic in seed.
State clustered_bench_state(int grains, std::uint64_t seed = 1);

RenderBenchResult bench_render(const RenderBenchCase& c, int frames);

// A Markdown table: size, megapixels, MSAA, grains, contacts, wall mean/min and CPU ms/frame.
std::string render_bench_table(const std::vector<RenderBenchResult>& results);

}  // namespace mg::bench
