#pragma once
// Picks the clusters a structure gallery shows (Fig. 4-like), by the analysis' own measures
// (docs/rendering.md, "Gallery"). Pure: no GL.
//
//   globular / linear / branched: the largest cluster of that shape class (>= 3 grains)
//                           that is a clear example of it (clear_example);
//   square arrangement:     a globular cluster (a patch: not a network of chains with
//                           square corners), >= 6 grains, >= 2 grains of degree >= 3,
//                           thick, psi_4 >= 0.6, largest psi_4 - psi_6 (a chain has
//                           psi_4 = psi_6 = 1 and is excluded, a zig-zag by being thin);
//   triangular arrangement: the same with psi_6 and psi_4 exchanged;
//   TD triangle:            the paper's structure: one triangle and >= 3 disks, every disk
//                           touching the triangle and no two disks touching each other; the
//                           most disks (up to three along each side).
// A category with no candidate is listed with no cluster (the gallery says "none found").

#include <string>
#include <vector>

#include "analysis/analysis.hpp"
#include "scene/state.hpp"

namespace mg::render {

// At least 1/4 independent cycles per grain (docs/analysis.md: what "thin" is not): a
// patch, not a chain or a tree.
bool thick(const analysis::Cluster& c);
// A cluster a reader would name by its class at a glance: globular and thick (a patch, not
// one grain surrounded by single grains or a small ring: the classifier's globular clusters
// are already compact, docs/analysis.md); linear with a chain backbone of at least 2/3 of its
// grains (not only by the 2 sqrt(N) allowance, the elongation or the radius of gyration,
// which also admit ribbons and chains carrying many single side grains); branched as
// classified (a third arm).
bool clear_example(const analysis::Cluster& c);

struct GallerySource {
  const State* state = nullptr;
  const analysis::Analysis* analysis = nullptr;
  std::string label;  // e.g. the run folder's name
};

struct GalleryPick {
  std::size_t source = 0;  // index into the sources
  int cluster = 0;         // -1: none found for the category
  std::string category;    // "globular", "square arrangement", ...
  std::string detail;      // "DT · μ₁/μ₂ = 5 · φ₁/φ₂ = 0.333\n23 grains · ψ₆ = 0.91" (source label, then figures:
                           // backbone grains, arms, R_g or psi_n by category)
};

// One pick per category, in the order above; a category without a candidate has cluster -1.
std::vector<GalleryPick> pick_gallery_clusters(const std::vector<GallerySource>& sources);

}  // namespace mg::render
