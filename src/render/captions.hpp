#pragma once
// The texts a picture of a state carries: its title, its time, a panel cell's figures.

#include <cstdint>
#include <string>

#include "analysis/analysis.hpp"
#include "scene/config.hpp"
#include "scene/state.hpp"

namespace mg::render {

// "DT   μ₁/μ₂ = 1   φ₁/φ₂ = 0.333   N = 300"
std::string scene_title(const SceneConfig& c);
// "t = 123 s"
std::string time_caption(const State& s);
// A state's figures for a cell caption: "⟨k₁⟩ = 3.29 · 40 clusters, 13 monomers · seed 1"
// (clusters of two or more grains, as the cluster legend counts them, and the monomers apart).
std::string figures_caption(const analysis::Analysis& a, std::uint64_t seed);

}  // namespace mg::render
