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

// How far frames with fewer samples per pixel are from a many-sample reference of the same
// clustered state with contacts (the renderer's own comparison, render/image/image_compare.hpp,
// at the golden tests' settings: YIQ threshold 0.1, anti-aliasing excepted). The reference
// is drawn k times larger with the GL's most samples and box-filtered down, k^2 x samples
// >= reference_msaa per pixel.
struct MsaaErrorRow {
  int msaa = 1;                  // samples per pixel (after the GL's clamp)
  long differing_pixels = 0;     // against the reference, anti-aliasing excepted
  long antialiased_pixels = 0;   // differing but recognised as anti-aliasing
  double differing_fraction = 0;
  double max_delta = 0;          // largest normalised YIQ distance
};
struct MsaaErrorResult {
  int width = 0, height = 0, reference_msaa = 0;  // samples per pixel of the reference
  std::vector<MsaaErrorRow> rows;
};
MsaaErrorResult msaa_error(int width, int height, const std::vector<int>& msaa, int reference_msaa = 16);
std::string msaa_error_table(const MsaaErrorResult& result);

// A Markdown table: size, megapixels, MSAA, grains, contacts, wall mean/min and CPU ms/frame.
std::string render_bench_table(const std::vector<RenderBenchResult>& results);

}  // namespace mg::bench
