#include "render/grain_colors.hpp"

#include <stdexcept>
#include <string>

#include "render/cluster_coloring.hpp"

namespace mg::render {

std::vector<Rgba> grain_fill_colors(const State& s, const analysis::Analysis* a,
                                    const RenderOptions& options) {
  const std::size_t n = s.grains.size();
  auto check_length = [n](std::size_t got, const char* what) {
    if (got != n)
      throw std::invalid_argument(std::string(what) + " has " + std::to_string(got) +
                                  " entries for " + std::to_string(n) + " grains");
  };
  if (!options.grain_colors.empty()) {
    check_length(options.grain_colors.size(), "RenderOptions::grain_colors");
    return options.grain_colors;
  }
  std::vector<Rgba> out(n);
  switch (options.color) {
    case ColorMode::Type:
      for (std::size_t i = 0; i < n; ++i) out[i] = palette::type_color(s.grains[i].type);
      break;
    case ColorMode::Cluster:
      if (!options.color_slot.empty()) {
        check_length(options.color_slot.size(), "RenderOptions::color_slot");
        for (std::size_t i = 0; i < n; ++i)
          out[i] = options.color_slot[i] < 0 ? palette::monomer_color()
                                              : palette::cluster_color(options.color_slot[i]);
        break;
      }
      if (!a) throw std::invalid_argument("cluster colours need an Analysis");
      check_length(a->cluster.size(), "Analysis::cluster");
      {
        // Neighbouring clusters get different colours (cluster_coloring.hpp).
        const std::vector<int> slots = greedy_cluster_slots(s, *a, palette::kClusterColors);
        for (std::size_t i = 0; i < n; ++i)
          out[i] = slots[i] < 0 ? palette::monomer_color() : palette::cluster_color(slots[i]);
      }
      break;
    case ColorMode::Degree:
      if (!a) throw std::invalid_argument("degree colours need an Analysis");
      check_length(a->degree.size(), "Analysis::degree");
      for (std::size_t i = 0; i < n; ++i) out[i] = palette::degree_color(a->degree[i]);
      break;
  }
  return out;
}

}  // namespace mg::render
