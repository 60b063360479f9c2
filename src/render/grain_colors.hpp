#pragma once
// The fill colour of every grain under a colour mode and the per-grain overrides. GL-free.

#include <vector>

#include "analysis/analysis.hpp"
#include "render/color.hpp"
#include "render/render_options.hpp"
#include "scene/state.hpp"

namespace mg::render {

// One colour per grain of `s`:
//  type:    palette::type_color(grain.type);
//  cluster: options.color_slot when given, else greedy_cluster_slots (cluster_coloring.hpp:
//           neighbouring clusters differ; palette::cluster_color, monomers
//           palette::monomer_color);
//  degree:  palette::degree_color(contact count).
// options.grain_colors wins over all. Cluster and degree modes need `a` (unless overridden)
// and throw std::invalid_argument without it; override vectors of the wrong length too.
std::vector<Rgba> grain_fill_colors(const State& s, const analysis::Analysis* a,
                                    const RenderOptions& options);

}  // namespace mg::render
