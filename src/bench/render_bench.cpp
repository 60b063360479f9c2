#include "bench/render_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "analysis/analysis.hpp"
#include "core/rng.hpp"
#include "render/renderer.hpp"

namespace mg::bench {
namespace {
double process_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}
}  // namespace

State clustered_bench_state(int grains, std::uint64_t seed) {
  State s;
  Rng rng(seed);
  const double limit_d = s.arena.inradius_d() - 1.0;
  while (static_cast<int>(s.grains.size()) < grains) {
    // A cluster seed somewhere in the arena; a patch (hexagonal) or a chain grows from it.
    const double r = limit_d * std::sqrt(rng.uniform01()), t = rng.uniform(0, 2 * units::kPi);
    const double cx = r * std::cos(t), cy = r * std::sin(t);
    const bool chain = rng.uniform01() < 0.4;
    const int size = 1 + static_cast<int>(rng.below(12));
    const double dir = rng.uniform(0, 2 * units::kPi);
    for (int k = 0; k < size && static_cast<int>(s.grains.size()) < grains; ++k) {
      double x, y;
      if (chain) {
        x = cx + k * std::cos(dir), y = cy + k * std::sin(dir);
      } else {  // a hexagonal patch, row by row, 4 per row
        const int row = k / 4, col = k % 4;
        x = cx + col + 0.5 * (row % 2), y = cy + row * std::sqrt(3.0) / 2;
      }
      if (std::hypot(x, y) > limit_d) continue;
      Grain g;
      g.type = rng.uniform01() < 0.5 ? 1 : 2;
      g.mu = g.type == 1 ? 1.0 : -1.0;
      g.shape = Shape::Disk;
      g.x_d = x, g.y_d = y;
      g.angle_rad = rng.uniform(0, 2 * units::kPi);
      s.grains.push_back(g);
    }
  }
  return s;
}

RenderBenchResult bench_render(const RenderBenchCase& c, int frames) {
  const State s = clustered_bench_state(c.grains);
  const analysis::Analysis a = analysis::analyse(s);
  render::Renderer renderer(c.width, c.height, c.msaa);
  render::RenderOptions options;
  options.contacts = c.contacts;
  render::Image image;
  for (int i = 0; i < 3; ++i) renderer.render_into(image, s, &a, options);  // JIT, glyphs, buffers
  RenderBenchResult r;
  r.c = c;
  r.c.msaa = renderer.samples();
  r.frames = frames;
  r.min_ms = 1e300;
  double total = 0;
  const double cpu0 = process_cpu_ms();
  for (int i = 0; i < frames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    renderer.render_into(image, s, &a, options);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    total += ms;
    r.min_ms = std::min(r.min_ms, ms);
  }
  r.mean_ms = total / std::max(frames, 1);
  r.cpu_ms = (process_cpu_ms() - cpu0) / std::max(frames, 1);
  return r;
}

std::string render_bench_table(const std::vector<RenderBenchResult>& results) {
  std::string out = "| size | Mpixel | MSAA | grains | contacts | wall mean ms | wall min ms | CPU ms |\n"
                    "|---|---|---|---|---|---|---|---|\n";
  char line[200];
  for (const auto& r : results) {
    std::snprintf(line, sizeof line, "| %dx%d | %.2f | %dx | %d | %s | %.2f | %.2f | %.2f |\n", r.c.width,
                  r.c.height, r.c.width * static_cast<double>(r.c.height) / 1e6, r.c.msaa, r.c.grains,
                  r.c.contacts ? "yes" : "no", r.mean_ms, r.min_ms, r.cpu_ms);
    out += line;
  }
  return out;
}

}  // namespace mg::bench
