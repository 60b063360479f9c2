#include "check/check_image.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mg::check {

long allowed_differing_pixels(const Tolerances& t, int width, int height, double grain_area_px) {
  const double of_picture = t.max_diff_fraction * static_cast<double>(width) * height;
  const double of_grain = t.max_diff_grain_fraction * std::max(grain_area_px, 0.0);
  return static_cast<long>(std::floor(std::min(of_picture, of_grain)));
}

render::CompareOptions compare_options(const Tolerances& t, int width, int height, double grain_area_px) {
  render::CompareOptions o;
  o.threshold = t.yiq_threshold;
  o.include_antialiasing = t.include_antialiasing;
  const double total = std::max(1.0, static_cast<double>(width) * height);
  o.max_differing_fraction = static_cast<double>(allowed_differing_pixels(t, width, height, grain_area_px)) / total;
  return o;
}

ImageVerdict compare_with_golden(const render::Image& actual, const render::Image& golden,
                                 const std::filesystem::path& golden_path, const Tolerances& t,
                                 double grain_area_px) {
  ImageVerdict v;
  v.allowed_pixels = allowed_differing_pixels(t, actual.width, actual.height, grain_area_px);
  v.result = render::compare_images(actual, golden, compare_options(t, actual.width, actual.height, grain_area_px));
  if (!v.result.same_size) {
    v.message = golden_path.string() + ": golden is " + std::to_string(golden.width) + "x" +
                std::to_string(golden.height) + " pixels, the picture is " + std::to_string(actual.width) + "x" +
                std::to_string(actual.height) + " (image_size_px = " + std::to_string(t.image_size_px) +
                "); re-create it with --update";
    return v;
  }
  v.ok = v.result.differing_pixels <= v.allowed_pixels;
  if (!v.ok) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "; allowed %ld (max_diff_fraction %g, max_diff_grain_fraction %g of a %.0f px grain)",
                  v.allowed_pixels, t.max_diff_fraction, t.max_diff_grain_fraction, grain_area_px);
    v.message = "picture: " + v.result.summary() + buf;
  }
  return v;
}

}  // namespace mg::check
