#include "video/video_benchmark.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <algorithm>
#include <map>
#include <ostream>
#include <sstream>

#include "core/clock.hpp"
#include "video/color_convert.hpp"
#include "video/frame_pipeline.hpp"
#include "video/mp4_encoder.hpp"
#include "video/synthetic_scene.hpp"

namespace mg::video {

namespace {
double load_average_1min() {
  double l[1] = {0};
  return getloadavg(l, 1) == 1 ? l[0] : 0.0;
}

// Keeps the CPU busy for `ms` (a stand-in for rendering on the producer thread).
void spin_ms(double ms) {
  const auto until = WallClock::now() + std::chrono::duration<double, std::milli>(ms);
  volatile double x = 1;
  while (WallClock::now() < until)
    for (int i = 0; i < 200; ++i) x = x * 1.0000001 + 1e-9;
}

std::filesystem::path movie_path(const VideoBenchmarkOptions& o, const std::string& name) {
  const std::filesystem::path dir = o.out_dir.empty() ? std::filesystem::temp_directory_path() : std::filesystem::path(o.out_dir);
  return dir / ("magrains_bench_" + std::to_string(::getpid()) + "_" + name + ".mp4");
}

void print_row(std::ostream& out, const VideoBenchmarkRow& r) {
  char buf[256];
  auto percent = [](double x) { return x > 0 ? std::to_string(static_cast<int>(100 * x + 0.5)) + "%" : std::string(); };
  char bound[32] = "";
  if (r.cpu_bound_fps > 0) std::snprintf(bound, sizeof bound, "%.1f", r.cpu_bound_fps);
  else if (r.cpu_ms_per_frame > 0 && r.what != "pipeline") std::snprintf(bound, sizeof bound, "%.1f", 1e3 / r.cpu_ms_per_frame);
  std::snprintf(buf, sizeof buf,
                "| %-8s | %4dx%-4d | %-9s | %-15s | %7.1f | %6.2f | %6.2f | %6.2f | %6.2f | %5s | %7s | %5s | %4.1f |\n",
                r.what.c_str(), r.width, r.height, r.preset.c_str(), r.threads.c_str(), r.fps,
                r.ms_per_frame_render, r.ms_per_frame_convert, r.ms_per_frame_encode,
                r.cpu_ms_per_frame, percent(r.of_encoder).c_str(), bound,
                percent(r.cpu_bound_of_encoder).c_str(), r.load_average);
  out << buf << std::flush;
}

VideoBenchmarkRow bench_convert(int w, int h, const VideoBenchmarkOptions& o) {
  SyntheticScene scene(w, h, o.grains);
  RgbaToYuv420 conv(w, h);
  std::vector<std::uint8_t> rgba;
  Yuv420Image yuv;
  double t = 0, cpu = 0;
  for (int i = 0; i < o.frames; ++i) {
    scene.next(rgba);
    const auto t0 = WallClock::now();
    const double c0 = process_cpu_s();
    conv.convert(rgba.data(), yuv);
    cpu += process_cpu_s() - c0;
    t += seconds_since(t0);
  }
  VideoBenchmarkRow r{"convert", w, h, "", "1", o.frames / t, 0, 1e3 * t / o.frames, 0, 0};
  r.cpu_ms_per_frame = 1e3 * cpu / o.frames;
  return r;
}

// The encoder alone: frames converted beforehand (a ring of 24 played forwards and
// backwards, so the motion stays continuous), wall time of all add_frame() and finish().
VideoBenchmarkRow bench_encode(int w, int h, const std::string& preset, int threads,
                               const VideoBenchmarkOptions& o) {
  SyntheticScene scene(w, h, o.grains);
  RgbaToYuv420 conv(w, h);
  std::vector<std::uint8_t> rgba;
  std::vector<Yuv420Image> ring(24);
  for (Yuv420Image& yuv : ring) {
    scene.next(rgba);
    conv.convert(rgba.data(), yuv);
  }
  EncoderSettings s;
  s.crf = o.crf;
  s.preset = preset;
  s.threads = threads;
  const auto path = movie_path(o, "encode");
  Mp4Encoder enc(path, w, h, s);
  const int period = 2 * static_cast<int>(ring.size()) - 2;
  const auto t0 = WallClock::now();
  const double c0 = process_cpu_s();
  for (int i = 0; i < o.frames; ++i) {
    const int k = i % period;
    enc.add_frame(ring[k < static_cast<int>(ring.size()) ? k : period - k]);
  }
  enc.finish();
  const double t = seconds_since(t0), cpu = process_cpu_s() - c0;
  std::filesystem::remove(path);
  VideoBenchmarkRow r{"encode", w, h, preset, threads ? std::to_string(threads) : "auto",
                      o.frames / t, 0, 0, 1e3 * t / o.frames, 0};
  r.cpu_ms_per_frame = 1e3 * cpu / o.frames;
  return r;
}

VideoBenchmarkRow bench_pipeline(int w, int h, const std::string& preset, int threads,
                                 ConvertOn side, const VideoBenchmarkOptions& o) {
  SyntheticScene scene(w, h, o.grains);
  const double render_ms = o.render_ms_1080p * (double(w) * h) / (1920.0 * 1080.0);
  EncoderSettings s;
  s.crf = o.crf;
  s.preset = preset;
  s.threads = threads;
  const auto path = movie_path(o, "pipeline");
  const auto t_start = WallClock::now();
  const double c0 = process_cpu_s(), producer_c0 = thread_cpu_s();
  FramePipeline pipe(std::make_unique<Mp4Encoder>(path, w, h, s), side);
  double render_s = 0;
  for (int i = 0; i < o.frames; ++i) {
    const auto t0 = WallClock::now();
    std::vector<std::uint8_t> rgba;
    scene.next(rgba);
    spin_ms(render_ms);
    render_s += seconds_since(t0);
    pipe.push(std::move(rgba));
  }
  const double producer_cpu = thread_cpu_s() - producer_c0;
  pipe.finish();
  const double wall = seconds_since(t_start), cpu = process_cpu_s() - c0;
  std::filesystem::remove(path);
  const PipelineStats st = pipe.stats();
  std::string where = (threads ? std::to_string(threads) : std::string("auto")) +
                      (side == ConvertOn::Producer ? ", conv prod" : ", conv cons");
  VideoBenchmarkRow r{"pipeline", w, h, preset, where, o.frames / wall, 1e3 * render_s / o.frames,
                      1e3 * st.convert_s / o.frames, 1e3 * st.encode_s / o.frames, 0};
  r.cpu_ms_per_frame = 1e3 * cpu / o.frames;
  // Everything but the producer thread is encoder side (consumer and any x264 threads).
  // With threads = 1 that side needs one core; with automatic threads the bound says nothing.
  (void)st.consumer_cpu_s;
  if (threads == 1) r.cpu_bound_fps = o.frames / std::max(producer_cpu, cpu - producer_cpu);
  return r;
}

}  // namespace

std::vector<VideoBenchmarkRow> run_video_benchmark(std::ostream& out, const VideoBenchmarkOptions& o) {
  out << "| stage    | size      | preset    | threads         | wall fps | render | conv   | encode | cpu    | of enc | cpu fps | of enc | load |\n"
      << "|----------|-----------|-----------|-----------------|----------|--------|--------|--------|--------|--------|---------|--------|------|\n";
  std::vector<VideoBenchmarkRow> rows;
  auto add = [&](VideoBenchmarkRow r) {
    r.load_average = load_average_1min();
    print_row(out, r);
    rows.push_back(std::move(r));
  };
  for (auto [w, h] : o.sizes) {
    add(bench_convert(w, h, o));
    for (const std::string& preset : o.presets) {
      std::map<int, double> encoder_fps, encoder_cpu_ms;
      for (int threads : {1, 0}) {
        VideoBenchmarkRow r = bench_encode(w, h, preset, threads, o);
        encoder_fps[threads] = r.fps;
        encoder_cpu_ms[threads] = r.cpu_ms_per_frame;
        add(r);
      }
      for (int threads : {1, 0})
        for (ConvertOn side : {ConvertOn::Producer, ConvertOn::Consumer}) {
          VideoBenchmarkRow r = bench_pipeline(w, h, preset, threads, side, o);
          r.of_encoder = r.fps / encoder_fps[threads];
          if (threads == 1) r.cpu_bound_of_encoder = r.cpu_bound_fps * encoder_cpu_ms[1] / 1e3;
          add(r);
        }
    }
  }
  return rows;
}

std::string benchmark_csv(const std::vector<VideoBenchmarkRow>& rows) {
  std::ostringstream s;
  s << "stage,width,height,preset,threads,wall_fps,render_ms,convert_ms,encode_ms,cpu_ms,of_encoder,cpu_bound_fps,cpu_bound_of_encoder,load_average\n";
  for (const auto& r : rows)
    s << r.what << ',' << r.width << ',' << r.height << ',' << r.preset << ",\"" << r.threads << "\","
      << r.fps << ',' << r.ms_per_frame_render << ',' << r.ms_per_frame_convert << ','
      << r.ms_per_frame_encode << ',' << r.cpu_ms_per_frame << ',' << r.of_encoder << ','
      << r.cpu_bound_fps << ',' << r.cpu_bound_of_encoder << ',' << r.load_average << '\n';
  return s.str();
}

}  // namespace mg::video
