#include "render/page/gallery_pick.hpp"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <optional>

#include "analysis/shape_class.hpp"

namespace mg::render {
namespace {

struct Candidate {
  std::size_t source;
  int cluster;
  double score;
};

std::string format_detail(const GallerySource& src, const analysis::Cluster& c, const std::string& extra) {
  std::string s = src.label.empty() ? std::string() : src.label + "\n";
  s += std::to_string(c.members.size()) + " grains";
  if (!extra.empty()) s += " · " + extra;
  return s;
}

std::string fixed2(const char* name, double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%s = %.2f", name, v);
  return buf;
}

// Best cluster over all sources by `score` (nullopt: rejected).
std::optional<Candidate> best(const std::vector<GallerySource>& sources,
                              const std::function<std::optional<double>(const State&, const analysis::Analysis&,
                                                                        const analysis::Cluster&)>& score) {
  std::optional<Candidate> top;
  for (std::size_t k = 0; k < sources.size(); ++k) {
    const auto& src = sources[k];
    if (!src.state || !src.analysis) continue;
    for (const auto& c : src.analysis->clusters) {
      const auto sc = score(*src.state, *src.analysis, c);
      if (sc && (!top || *sc > top->score)) top = Candidate{k, c.id, *sc};
    }
  }
  return top;
}

}  // namespace

bool thick(const analysis::Cluster& c) {
  const double cycles = static_cast<double>(c.n_contacts - static_cast<int>(c.members.size()) + 1);
  return cycles / static_cast<double>(c.members.size()) >= analysis::kThinMaxCyclesPerGrain;
}

bool clear_example(const analysis::Cluster& c) {
  const double n = static_cast<double>(c.members.size());
  switch (c.shape) {
    case analysis::ShapeClass::Globular:
      return thick(c);
    case analysis::ShapeClass::Linear:
      return c.backbone_grains >= analysis::kChainBackboneFraction * n - 1e-9;
    case analysis::ShapeClass::Branched:
      return true;
    default:
      return false;
  }
}

std::vector<GalleryPick> pick_gallery_clusters(const std::vector<GallerySource>& sources) {
  using analysis::Analysis;
  using analysis::Cluster;
  using analysis::ShapeClass;
  std::vector<GalleryPick> picks;
  auto add = [&](const std::optional<Candidate>& c, const std::string& category,
                 const std::function<std::string(const Cluster&)>& extra) {
    if (!c) {
      picks.push_back({0, -1, category, "none found in these states"});
      return;
    }
    const Cluster& cl = sources[c->source].analysis->clusters[static_cast<std::size_t>(c->cluster)];
    picks.push_back({c->source, c->cluster, category, format_detail(sources[c->source], cl, extra(cl))});
  };

  for (auto [shape, name] : {std::pair{ShapeClass::Globular, "globular"}, std::pair{ShapeClass::Linear, "linear"},
                             std::pair{ShapeClass::Branched, "branched"}}) {
    add(best(sources,
             [shape = shape](const State&, const Analysis&, const Cluster& c) -> std::optional<double> {
               if (c.shape != shape || c.members.size() < 3 || !clear_example(c)) return std::nullopt;
               return static_cast<double>(c.members.size());
             }),
        name, [shape = shape](const Cluster& c) {
          // The measure that makes the class (docs/analysis.md): a chain's backbone, a
          // branched cluster's arms, a compact cluster's radius of gyration. (Grains of
          // degree 3 or more say little: kinks and single side grains make them along chains.)
          if (shape == ShapeClass::Linear) return "backbone " + std::to_string(c.backbone_grains);
          if (shape == ShapeClass::Branched)
            return std::to_string(std::max(c.n_long_arms, 2 + c.n_side_branches)) + " arms";
          return fixed2("R_g", c.radius_of_gyration_d) + " d";
        });
  }

  auto lattice = [](bool square) {
    return [square](const State&, const Analysis&, const Cluster& c) -> std::optional<double> {
      const double mine = square ? c.psi4 : c.psi6, other = square ? c.psi6 : c.psi4;
      if (c.members.size() < 6 || c.n_branch_points < 2 || mine < 0.6 || !thick(c) ||
          c.shape != analysis::ShapeClass::Globular)
        return std::nullopt;
      return mine - other;
    };
  };
  add(best(sources, lattice(true)), "square arrangement", [](const Cluster& c) { return fixed2("ψ₄", c.psi4); });
  add(best(sources, lattice(false)), "triangular arrangement",
      [](const Cluster& c) { return fixed2("ψ₆", c.psi6); });

  // The paper's TD structure: disks around one triangle, each touching it, none another disk.
  add(best(sources,
           [](const State& s, const Analysis& a, const Cluster& c) -> std::optional<double> {
             int triangles = 0, tri = -1;
             for (int i : c.members)
               if (s.grains[static_cast<std::size_t>(i)].shape.sides() == 3) ++triangles, tri = i;
             const int disks = static_cast<int>(c.members.size()) - triangles;
             if (triangles != 1 || disks < 3) return std::nullopt;
             // Connected with no disk-disk contact: every disk touches the triangle.
             for (const auto& [i, j] : a.graph.edges)
               if (a.cluster[static_cast<std::size_t>(i)] == c.id && i != tri && j != tri) return std::nullopt;
             return static_cast<double>(disks);
           }),
      "TD triangle", [](const Cluster& c) { return std::to_string(c.members.size() - 1) + " disks, none touching"; });
  return picks;
}

}  // namespace mg::render
