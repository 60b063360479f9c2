#pragma once
// The points of a sweep in a stable order, their folder names, and shards of them.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "scene/config.hpp"
#include "sweep/sweep_spec.hpp"

namespace mg::sweep {

struct SweepPoint {
  int index = 0;  // position in the stable order of the whole sweep
  std::vector<std::pair<std::string, std::string>> axes;  // (scene key, label), seed excluded
  std::uint64_t seed = 0;
  std::string name;        // run folder, e.g. "DD_mu3_phi0.333_seed07"; "_h<hash>" is added to the
                           // point of two distinct scenes whose labels alone would name them alike
  std::string group;       // the point without its seed, e.g. "DD_mu3_phi0.333"
  SceneConfig config;      // fully resolved
  std::string hash;        // config_hash(config)
  std::string group_hash;  // config_hash(config with scene.seed = 0): the same for every seed
};

// The most runs one sweep file may give (a documented maximum: seeds = 1000000 alone is allowed
// only on one combination of the axes).
inline constexpr std::size_t kMaxPoints = 1000000;

// Every point of the sweep, validated: a bad value throws InputError naming the sweep
// file line of the axis or inline key. Order: seeds outermost (so a sweep stopped early
// has about the same seeds at every point), then the axes in spec order, last fastest.
std::vector<SweepPoint> expand_points(const SweepSpec& spec);

// Places every point's grains (scene/placement.hpp) without simulating: a point that cannot
// be placed throws InputError naming it, before any run starts and in --dry-run.
void check_placement(const std::vector<SweepPoint>& points, const std::string& source);

struct Shard {
  int index = 1, count = 1;  // I of N, 1 <= I <= N
};
// Parses "I/N" (from --shard). Throws InputError: "--shard 3/2: ...".
Shard parse_shard(const std::string& text);
// The points whose index satisfies index mod N == I - 1: over I = 1..N each point once.
std::vector<SweepPoint> select_shard(const std::vector<SweepPoint>& points, const Shard& shard);

// The folder-name piece of one axis value: "DD", "mu3", "phi0.333", "base_friction-seed".
std::string name_piece(const std::string& key, const std::string& label);

}  // namespace mg::sweep
