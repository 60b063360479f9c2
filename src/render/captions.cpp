#include "render/captions.hpp"

#include <cstdio>

#include "core/number_text.hpp"

namespace mg::render {

std::string scene_title(const SceneConfig& c) {
  return c.mixture + "   μ₁/μ₂ = " + ratio_text(c.dipole_ratio) + "   φ₁/φ₂ = " + ratio_text(c.mix_ratio) +
         "   N = " + std::to_string(c.total_grains());
}

std::string figures_caption(const analysis::Analysis& a, std::uint64_t seed) {
  const int clusters = analysis::cluster_counts(a).clusters;
  char buf[96];
  std::snprintf(buf, sizeof buf, "⟨k₁⟩ = %.2f · %d clusters · seed %llu", a.mean_degree_type1, clusters,
                static_cast<unsigned long long>(seed));
  return buf;
}

std::string time_caption(const State& s) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "t = %.2f s", s.time_s);  // as the movie and the frame captions give it
  return buf;
}

}  // namespace mg::render
