#pragma once
// A sweep file: a base scene and the axes to vary (docs/sweeps.md gives the format).
//
//   [sweep]
//   base = "../default.toml"            # optional; relative to the sweep file
//   mixture = ["DD", "TD"]              # default all four
//   dipole_ratio = [1, 3, 5]            # mu_1/mu_2, default [1, 2, 3, 4, 5]
//   mix_ratio = [0.053, 1.0]            # phi_1/phi_2, default [0.053, 0.333, 1.0]
//   seeds = 10                          # a count (1..N) or a list, default 50
//   "physics.base_friction" = ["coulomb", "seed"]   # any other scene key: an extra axis
//   [propulsion]                        # inline scene keys override the base scene
//   period_steps = 5

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <toml++/toml.h>

namespace mg::sweep {

struct AxisValue {
  std::string toml;   // the value as TOML text, e.g. "\"seed\"", "3", "0.333"
  std::string label;  // the value in folder names and CSV cells, e.g. "seed", "3", "0.333"
};

struct Axis {
  std::string key;               // scene key, "scene.dipole_ratio", "physics.base_friction"
  std::vector<AxisValue> values;
  std::string origin;            // "file:line" of its definition, for messages
};

struct InlineSet {
  std::string key, toml, origin;  // scene key, value as TOML text, "file:line"
};

struct SweepSpec {
  std::string source;                // the sweep file, for messages
  std::string base_text;             // the base scene's TOML ("" = embedded default scene)
  std::string base_source;           // its path, or "default"
  std::vector<InlineSet> inline_sets;
  std::vector<Axis> axes;            // scene.mixture, scene.dipole_ratio, scene.mix_ratio, extras
  std::vector<std::uint64_t> seeds;
};

// One axis as written: a scalar (a one-point axis) or a non-empty array of distinct strings,
// numbers or booleans. Throws InputError "<source>:<line>: <key>: <what>" (also used by panel
// grid files, panel/grid_spec.hpp).
Axis read_axis(const std::string& source, const std::string& key, const toml::node& n);

// Seeds as written: a count N (seeds 1..N) or a list of distinct integers >= 0; InputError
// naming `key` and the line otherwise.
std::vector<std::uint64_t> read_seeds(const std::string& source, const std::string& key, const toml::node& n);

// Flattens a table's entries to dotted keys: "physics.x" = v (quoted) and physics.x = v (dotted)
// both give ("physics.x", v), `prefix` prepended.
void collect_extra(const std::string& source, const std::string& prefix, const toml::table& t,
                   std::vector<std::pair<std::string, const toml::node*>>& out);

inline constexpr int kDefaultSeedCount = 50;  // the paper's seeds per point

// Parses a sweep file; `dir` resolves a relative base path. Throws InputError with
// "<source>:<line>: <key>: <what is wrong>". Scene values are checked by expand_points().
SweepSpec parse_sweep(std::string_view text, const std::string& source, const std::filesystem::path& dir);
SweepSpec load_sweep_file(const std::string& path);

}  // namespace mg::sweep
