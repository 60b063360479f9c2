#pragma once
// Helpers for the sweep tests: tiny sweep files (6 grains, 0.05 s of propulsion: a run
// takes about a millisecond) in a fresh temporary folder, and running the binary.

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "sweep/sweep_points.hpp"
#include "sweep/sweep_spec.hpp"

namespace mg::sweep::test {

inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("magrains-" + name + "-" + std::to_string(std::random_device{}()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// 2 mixtures x 2 dipole ratios x 1 mix ratio x 3 seeds = 12 runs of a 6-grain scene.
inline const char* kTinySweep = R"([sweep]
mixture = ["DD", "TD"]
dipole_ratio = [1, 5]
mix_ratio = [1.0]
seeds = 3
[scene]
n_grains = 6
arena_diameter_d = 8.0
[propulsion]
t_off_s = 0.05
)";

// The points of kTinySweep, with `extra` (TOML) appended: e.g. a changed base key, which gives
// the same folder names with other config hashes.
inline std::vector<SweepPoint> tiny_points(const std::string& extra = "") {
  return expand_points(parse_sweep(std::string(kTinySweep) + extra, "tiny.toml", "."));
}

using Exec = ChildResult;  // status, and stderr in err

// Runs MAGRAINS_BINARY with `args`, capturing stderr; `env` (name, value) is set for that one
// command.
inline Exec run_binary(const std::vector<std::string>& args,
                       const std::vector<std::pair<std::string, std::string>>& env = {}) {
  ChildCommand c = cli_test::magrains_command(args);
  c.env = env;
  return run_child(c);
}

inline int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace mg::sweep::test
