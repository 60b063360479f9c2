// image_diff ACTUAL.png EXPECTED.png: whether two pictures agree within the tolerances of
// `magrains check` (render::compare_images: pixelmatch's threshold 0.1, anti-aliasing apart,
// at most 0.1% of the pixels differing). Prints the comparison; exit 0 when they agree, 1 when
// not, 2 on an unreadable file. For tests/media/media_fresh_test.py.
#include <cstdio>
#include <exception>

#include "render/image/image.hpp"
#include "render/image/image_compare.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: image_diff ACTUAL.png EXPECTED.png\n");
    return 2;
  }
  try {
    const mg::render::CompareResult r =
        mg::render::compare_images(mg::render::read_png(argv[1]), mg::render::read_png(argv[2]));
    std::printf("%s%s\n", r.same_size ? "" : "sizes differ; ", r.summary().c_str());
    return r.passed ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "image_diff: %s\n", e.what());
    return 2;
  }
}
