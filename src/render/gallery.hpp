#pragma once
// Structure galleries, like the paper's Fig. 4: chosen clusters, each drawn zoomed in its
// own cell (members only, with their contact network) over a caption, in a grid.

#include <string>
#include <vector>

#include "analysis/analysis.hpp"
#include "render/panel.hpp"
#include "render/renderer.hpp"

namespace mg::render {

struct GalleryItem {
  const State* state = nullptr;
  const analysis::Analysis* analysis = nullptr;
  int cluster = 0;        // index into analysis->clusters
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
// its members with a margin of one grain diameter. A gallery shows every cluster at the
// scale of the largest such window, so that sizes compare across its cells.
ViewWindow cluster_window(const State& s, const analysis::Cluster& c);

Canvas layout_gallery(FontAtlas& fonts, const GallerySpec& spec, const std::vector<GalleryItem>& items);
Image render_gallery(Renderer& renderer, const GallerySpec& spec, const std::vector<GalleryItem>& items);

}  // namespace mg::render
