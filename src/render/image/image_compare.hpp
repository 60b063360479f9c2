#pragma once
// Perceptual image comparison, after pixelmatch (Mapbox): a pixel differs when the YIQ
// colour distance of the two pixels, blended over white, exceeds a threshold; a differing
// pixel that looks like anti-aliasing in either image (it sits on an edge between a darker
// and a brighter neighbour) is counted apart. Used by golden-image tests and `check`.

#include <string>

#include "render/image/image.hpp"

namespace mg::render {

struct CompareOptions {
  // Per-pixel threshold on the normalised YIQ distance, 0 (exact) .. 1: pixelmatch's 0.1
  // lets pass differences a reader cannot see side by side.
  double threshold = 0.1;
  bool include_antialiasing = false;  // count anti-aliasing pixels as differences too
  // The comparison passes when (differing pixels) / (all pixels) <= this fraction.
  double max_differing_fraction = 0.001;
};

struct CompareResult {
  bool same_size = false;
  long differing_pixels = 0;      // above threshold, not anti-aliasing
  long antialiased_pixels = 0;    // above threshold but anti-aliasing
  double differing_fraction = 0;  // differing_pixels / total
  double max_delta = 0;           // largest normalised YIQ distance seen, 0..1
  bool passed = false;
  Image diff;  // the expected image faded to grey; differences red, anti-aliasing yellow
  std::string summary() const;  // "412 of 65536 pixels differ (0.63%), max delta 0.82"
};

CompareResult compare_images(const Image& actual, const Image& expected,
                             const CompareOptions& options = {});

// Normalised YIQ distance of two RGBA pixels blended over white, in [0, 1].
double yiq_distance(const unsigned char* a, const unsigned char* b);

}  // namespace mg::render
