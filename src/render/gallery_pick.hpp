#pragma once
// Picks the clusters a structure gallery shows (Fig. 4-like), by the analysis' own measures
// (docs/rendering.md, "Gallery"). Pure: no GL.
//
//   globular / linear / branched: the largest cluster of that shape class (>= 3 grains);
//   square arrangement:     >= 6 grains, >= 2 grains of degree >= 3, psi_4 >= 0.6, largest
//                           psi_4 - psi_6 (a chain has psi_4 = psi_6 = 1 and is excluded);
//   triangular arrangement: the same with psi_6 and psi_4 exchanged;
//   TD triangle:            one triangle and >= 3 disks, the triangle touching >= 3 of them,
//                           size nearest 10 (a triangle with three disks along each side).
// A category with no candidate is left out.

#include <string>
#include <vector>

#include "analysis/analysis.hpp"
#include "scene/state.hpp"

namespace mg::render {

struct GallerySource {
  const State* state = nullptr;
  const analysis::Analysis* analysis = nullptr;
  std::string label;  // e.g. the run folder's name
};

struct GalleryPick {
  std::size_t source = 0;  // index into the sources
  int cluster = 0;
  std::string category;    // "globular", "square arrangement", ...
  std::string detail;      // "run_DT_0.333 · 23 grains · psi_6 = 0.91"
};

std::vector<GalleryPick> pick_gallery_clusters(const std::vector<GallerySource>& sources);

}  // namespace mg::render
