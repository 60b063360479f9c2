#pragma once
// Structure galleries, like the paper's Fig. 4: chosen clusters, each drawn zoomed to fill
// its own cell, with its own scale bar (members only, with their contact network), over a
// caption, in a grid, with a key of the types and shapes drawn beneath; a category with no
// cluster gets a cell that says so.

#include <string>
#include <vector>

#include "analysis/analysis.hpp"
#include "render/page/grid_layout.hpp"
#include "render/gl/renderer.hpp"

namespace mg::render {

struct GalleryItem {
  const State* state = nullptr;
  const analysis::Analysis* analysis = nullptr;
  int cluster = 0;        // index into analysis->clusters; -1: none found (the cell says `detail`)
  std::string caption;    // first line, bold: e.g. "branched"
  std::string detail;     // lines beneath ('\n' between): e.g. "DT · μ₁/μ₂ = 5\n23 grains · 4 branch points"
};

struct GallerySpec {
  std::string title;
  int columns = 3;
  int cell_px = 380;
  RenderOptions cell_options;  // colour mode, contacts, markers
};

// The smallest square window (half side, in d) about the cluster's centroid that holds all
// its members with a margin of one grain diameter. A gallery shows each cluster in its own
// window (its scale bar gives the scale), so that a cluster of 7 grains is as legible as
// one of 40.
ViewWindow cluster_window(const State& s, const analysis::Cluster& c);

Canvas layout_gallery(FontAtlas& fonts, const GallerySpec& spec, const std::vector<GalleryItem>& items);
Image render_gallery(Renderer& renderer, const GallerySpec& spec, const std::vector<GalleryItem>& items);

}  // namespace mg::render
