#include "run/scene_source.hpp"

#include <cstdio>

#include "analysis/overlap.hpp"
#include "core/embedded.hpp"
#include "core/error.hpp"
#include "scene/placement.hpp"

namespace mg::run {

namespace {
constexpr double kOverlapWarning_d = 0.01;  // twice Box2D's linear slop: touching grains rest at up to 0.005 d

// Explicit grains may start overlapping (a hard case the solver must handle: it pushes them
// apart in the first steps), but it is seldom what a scene's author meant: say so.
void warn_if_grains_overlap(const SceneConfig& config, const std::string& source) {
  if (config.grains.empty()) return;
  const double overlap_d = analysis::largest_overlap_d(initial_state(config));
  if (overlap_d > kOverlapWarning_d)
    std::fprintf(stderr, "magrains: warning: %s: [[grains]] overlap by up to %.3g d at t = 0; the solver pushes them apart\n",
                 source.c_str(), overlap_d);
}
}  // namespace

std::string seed_problem(const std::string& text) {
  const bool digits = !text.empty() && text.size() <= 19 && text.find_first_not_of("0123456789") == std::string::npos;
  if (!digits || std::stoull(text) > (std::uint64_t{1} << 62))
    return "Value " + text + " is not a seed (a whole number 0 to 4611686018427387904)";
  return std::string();
}

SceneConfig resolve_scene(const SceneSource& source) {
  std::vector<Override> sets;
  for (const std::string& s : source.sets) sets.push_back({s, ""});
  if (source.seed)
    if (const std::string why = seed_problem(std::to_string(*source.seed)); !why.empty()) throw InputError("--seed: " + why);
  if (source.seed) sets.push_back({"scene.seed=" + std::to_string(*source.seed), "--seed"});
  SceneConfig config;
  std::string name;
  if (!source.config_path.empty()) {
    config = load_config_located(source.config_path, sets);
    name = source.config_path;
  } else if (source.toml) {
    config = parse_config_located(*source.toml, source.toml_name, sets);
    name = source.toml_name;
  } else {
    config = parse_config_located(embedded::file("default.toml"), "default", sets);
    name = "--set";
  }
  warn_if_grains_overlap(config, name);
  return config;
}

}  // namespace mg::run
