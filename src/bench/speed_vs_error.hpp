#pragma once
// `magrains bench`: speed against error for the reference scene (docs/speed-vs-error.md).
// One setting is varied at a time from the defaults; each variant runs the same seeds, and
// is compared with a high-accuracy reference (dt 0.5 ms, 20/10 iterations).

#include <filesystem>
#include <string>
#include <vector>

#include "scene/config.hpp"

namespace mg::bench {

struct Variant {
  std::string name;               // e.g. "dt 2 ms"
  std::string group;              // the setting varied: "dt", "iterations", "cutoff", ...
  std::vector<std::string> sets;  // --set style overrides on the base scene
};

// The variants of the speed-against-error table, the first being the reference and the second the defaults.
std::vector<Variant> standard_variants();

struct BenchOptions {
  int seeds = 10;                     // runs per variant (seeds 1..seeds)
  int jobs = 1;                       // runs in parallel (timings are per run, single-threaded)
  std::filesystem::path out_dir = "docs/bench";
  std::vector<std::string> base_sets = {"scene.dipole_ratio=5.0", "scene.mix_ratio=1.0"};  // the reference scene
  std::vector<std::string> only;      // names of groups to run (empty: all)
};

// Runs the benchmark, writes speed-vs-error.csv, speed-vs-error.md, ke-history.csv and
// pareto.png (gnuplot, when present) into out_dir, and returns the Markdown table.
std::string run_speed_vs_error(const BenchOptions& options);

}  // namespace mg::bench
