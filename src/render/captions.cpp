#include "render/captions.hpp"

#include <cmath>
#include <cstdio>

#include "core/number_text.hpp"

namespace mg::render {

std::string scene_title(const SceneConfig& c) {
  if (!c.types.empty()) {
    // [[types]]: each type's name and moment ("squares +2μ₂ · disks −μ₂ · rods no dipole   N = 300").
    std::string t;
    for (const GrainType& g : c.grain_types()) {
      const double m = std::abs(g.moment);
      const std::string moment = (g.moment > 0 ? "+" : "−") + (m == 1 ? std::string() : ratio_text(m)) + "μ₂";
      t += (t.empty() ? "" : " · ") + g.name + " " + (g.moment == 0 ? std::string("no dipole") : moment);
    }
    return t + "   N = " + std::to_string(c.total_grains());
  }
  return c.mixture + "   μ₁/μ₂ = " + ratio_text(c.dipole_ratio) + "   φ₁/φ₂ = " + ratio_text(c.mix_ratio) +
         "   N = " + std::to_string(c.total_grains());
}

std::string figures_caption(const analysis::Analysis& a, std::uint64_t seed) {
  const analysis::ClusterCounts n = analysis::cluster_counts(a);
  char buf[128];
  std::snprintf(buf, sizeof buf, "⟨k₁⟩ = %.2f · %d cluster%s, %d monomer%s · seed %llu", a.mean_degree_type1,
                n.clusters, n.clusters == 1 ? "" : "s", n.monomers, n.monomers == 1 ? "" : "s",
                static_cast<unsigned long long>(seed));
  return buf;
}

std::string time_caption(const State& s) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "t = %.2f s", s.time_s);  // as the movie and the frame captions give it
  return buf;
}

}  // namespace mg::render
