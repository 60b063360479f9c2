#pragma once
// The picture half of a check: the rendered picture against its golden PNG under the
// folder's tolerances (YIQ distance per pixel, anti-aliasing tolerated: render/image/image_compare.hpp)
// and a limit on the differing pixels: the smaller of max_diff_fraction of all pixels and
// max_diff_grain_fraction of one grain's area (docs/check.md "Tolerances"). GL-free.

#include <filesystem>
#include <string>

#include "check/check_tolerances.hpp"
#include "render/image/image.hpp"
#include "render/image/image_compare.hpp"

namespace mg::check {

// Differing pixels allowed in a width x height picture whose grains cover `grain_area_px`.
long allowed_differing_pixels(const Tolerances& t, int width, int height, double grain_area_px);

// Per-pixel threshold and anti-aliasing from `t`, the limit from allowed_differing_pixels.
render::CompareOptions compare_options(const Tolerances& t, int width, int height, double grain_area_px);

struct ImageVerdict {
  bool ok = false;
  long allowed_pixels = 0;
  std::string message;             // one line when !ok: what differs
  render::CompareResult result;    // result.diff is empty when the sizes differ
};

// `grain_area_px`: the area of one grain in the picture, in pixels (pi/4 (px per d)^2: disks
// and triangles have the same area). `golden_path` only names the golden in messages.
ImageVerdict compare_with_golden(const render::Image& actual, const render::Image& golden,
                                 const std::filesystem::path& golden_path, const Tolerances& t,
                                 double grain_area_px);

}  // namespace mg::check
