// image_diff ACTUAL.png EXPECTED.png: whether two pictures agree within the tolerances of
// `magrains check` (render::compare_images: pixelmatch's threshold 0.1, anti-aliasing apart,
// at most 0.1% of the pixels differing).
// image_diff --mp4 ACTUAL.mp4 EXPECTED.mp4: the same for five frames of two movies (the
// first, the quarters and the last, decoded by libavcodec), which must have as many frames:
// the bytes of a movie depend on the libx264 build, what a viewer sees does not.
// Prints the comparison; exit 0 when they agree, 1 when not, 2 on an unreadable file. For
// tests/media/media_fresh_test.py.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "render/image/image.hpp"
#include "render/image/image_compare.hpp"
#include "video/mp4_decoder.hpp"

namespace {

mg::render::Image as_image(const mg::video::RgbaImage& f) {
  mg::render::Image im(f.width, f.height);
  im.rgba = f.rgba;
  return im;
}

// The frames compared: the first, the three quarters and the last of `count`.
std::vector<int> sampled_frames(int count) {
  std::vector<int> k;
  for (int q = 0; q < 4; ++q) k.push_back(q * (count - 1) / 4);
  k.erase(std::unique(k.begin(), k.end()), k.end());  // a short movie: each frame once
  k.push_back(-1);
  return k;
}

int compare_movies(const char* actual, const char* expected) {
  const int n_actual = mg::video::probe_mp4(actual).frame_count, n_expected = mg::video::probe_mp4(expected).frame_count;
  if (n_actual != n_expected || n_actual < 1) {
    std::printf("frame counts differ: %d against %d\n", n_actual, n_expected);
    return 1;
  }
  const std::vector<int> keep = sampled_frames(n_actual);
  const auto a = mg::video::decode_mp4(actual, keep), e = mg::video::decode_mp4(expected, keep);
  bool passed = true;
  for (std::size_t i = 0; i < keep.size(); ++i) {
    const mg::render::CompareResult r = mg::render::compare_images(as_image(a.frames[i]), as_image(e.frames[i]));
    const int frame = keep[i] < 0 ? n_actual - 1 : keep[i];
    std::printf("frame %d: %s%s\n", frame, r.same_size ? "" : "sizes differ; ", r.summary().c_str());
    passed = passed && r.passed;
  }
  return passed ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const bool movie = argc == 4 && std::strcmp(argv[1], "--mp4") == 0;
  if (argc != 3 && !movie) {
    std::fprintf(stderr, "usage: image_diff [--mp4] ACTUAL EXPECTED\n");
    return 2;
  }
  try {
    if (movie) return compare_movies(argv[2], argv[3]);
    const mg::render::CompareResult r =
        mg::render::compare_images(mg::render::read_png(argv[1]), mg::render::read_png(argv[2]));
    std::printf("%s%s\n", r.same_size ? "" : "sizes differ; ", r.summary().c_str());
    return r.passed ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "image_diff: %s\n", e.what());
    return 2;
  }
}
