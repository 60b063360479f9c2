#include "bench/render_bench.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/analysis.hpp"
#include "core/clock.hpp"
#include "core/rng.hpp"
#include "render/draw_list.hpp"
#include "render/image/image_compare.hpp"
#include "render/scene_layout.hpp"
#include "render/gl/renderer.hpp"

namespace mg::bench {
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
      g.shape = Shape::disk();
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
  const double cpu0_s = process_cpu_s();
  for (int i = 0; i < frames; ++i) {
    const auto t0 = WallClock::now();
    renderer.render_into(image, s, &a, options);
    const double ms = 1e3 * seconds_since(t0);
    total += ms;
    r.min_ms = std::min(r.min_ms, ms);
  }
  r.mean_ms = total / std::max(frames, 1);
  r.cpu_ms = 1e3 * (process_cpu_s() - cpu0_s) / std::max(frames, 1);
  return r;
}

namespace {

// The same drawing k times larger: positions and sizes scaled, colours kept (no text).
render::DrawList scaled(const render::DrawList& in, float k) {
  render::DrawList out;
  auto grain = [k](render::GrainInstance g) {
    g.x_px *= k, g.y_px *= k, g.size_px *= k, g.outline_px *= k;
    return g;
  };
  for (const render::DrawList::Command& c : in.commands())
    for (int i = c.first; i < c.first + (c.kind == render::DrawList::Kind::Clip ? 1 : c.count); ++i) {
      const auto u = static_cast<std::size_t>(i);
      switch (c.kind) {
        case render::DrawList::Kind::Disk: out.add_disk(grain(in.disks()[u])); break;
        case render::DrawList::Kind::Triangle: out.add_triangle(grain(in.triangles()[u])); break;
        case render::DrawList::Kind::Segment: {
          render::SegmentInstance g = in.segments()[u];
          g.x0_px *= k, g.y0_px *= k, g.x1_px *= k, g.y1_px *= k, g.half_width_px *= k;
          out.add_segment(g);
          break;
        }
        case render::DrawList::Kind::Solid:
          if ((i - c.first) % 3 == 0) {
            render::SolidVertex v[3] = {in.solids()[u], in.solids()[u + 1], in.solids()[u + 2]};
            for (auto& p : v) p.x_px *= k, p.y_px *= k;
            out.add_solid_triangle(v[0], v[1], v[2]);
          }
          break;
        case render::DrawList::Kind::Clip: {
          render::Rect r = in.clips()[u];
          if (r.w < 0) {
            out.reset_clip();
          } else {
            r.x *= k, r.y *= k, r.w *= k, r.h *= k;
            out.set_clip(r);
          }
          break;
        }
        case render::DrawList::Kind::Glyph: break;  // no text in this comparison
      }
    }
  return out;
}

// Each k x k block of `big` averaged into one pixel (the box filter of a multisample resolve).
render::Image box_downsample(const render::Image& big, int k) {
  render::Image out;
  out.width = big.width / k, out.height = big.height / k;
  out.rgba.assign(static_cast<std::size_t>(out.width) * out.height * 4, 0);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 4; ++c) {
        int sum = 0;
        for (int dy = 0; dy < k; ++dy)
          for (int dx = 0; dx < k; ++dx)
            sum += big.rgba[(static_cast<std::size_t>(y * k + dy) * big.width + (x * k + dx)) * 4 + c];
        out.rgba[(static_cast<std::size_t>(y) * out.width + x) * 4 + c] =
            static_cast<std::uint8_t>((sum + k * k / 2) / (k * k));
      }
  return out;
}

}  // namespace

MsaaErrorResult msaa_error(int width, int height, const std::vector<int>& msaa, int reference_msaa) {
  const State s = clustered_bench_state(300);
  const analysis::Analysis a = analysis::analyse(s);
  render::RenderOptions options;
  options.contacts = true;
  options.legend = options.scale_bar = false;  // text is drawn from the same bitmaps at any MSAA
  MsaaErrorResult out;
  out.width = width, out.height = height;
  // The reference: the same drawing at k times the size with the GL's most samples, box
  // filtered back down: k^2 x (samples) samples per pixel (llvmpipe stops at 4, so k = 2).
  render::Renderer probe(16, 16, reference_msaa);
  const int k = std::max(1, static_cast<int>(std::lround(std::sqrt(reference_msaa / static_cast<double>(probe.samples())))));
  render::DrawList list;
  render::FontAtlas& fonts = probe.fonts();
  add_scene(list, fonts, s, &a, options, render::Rect{0, 0, static_cast<float>(width), static_cast<float>(height)});
  render::Renderer big(k * width, k * height, reference_msaa);
  const render::Image expected = box_downsample(big.draw(scaled(list, static_cast<float>(k)), k * width, k * height,
                                                         options.background), k);
  out.reference_msaa = k * k * big.samples();
  for (const int samples : msaa) {
    render::Renderer r(width, height, samples);
    const render::CompareResult c =
        render::compare_images(r.draw(list, width, height, options.background), expected);
    out.rows.push_back({r.samples(), c.differing_pixels, c.antialiased_pixels, c.differing_fraction, c.max_delta});
  }
  return out;
}

std::string msaa_error_table(const MsaaErrorResult& m) {
  char line[400];
  std::snprintf(line, sizeof line,
                "\nAgainst a %d-sample reference, %dx%d, 300 grains with contacts, no text (YIQ threshold 0.1, "
                "anti-aliasing excepted):\n\n| MSAA | differing pixels | fraction | anti-aliasing pixels | max YIQ delta |\n"
                "|---|---|---|---|---|\n",
                m.reference_msaa, m.width, m.height);
  std::string out = line;
  for (const MsaaErrorRow& r : m.rows) {
    std::snprintf(line, sizeof line, "| %dx | %ld | %.5f%% | %ld | %.3f |\n", r.msaa, r.differing_pixels,
                  100 * r.differing_fraction, r.antialiased_pixels, r.max_delta);
    out += line;
  }
  return out;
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
