#pragma once
// The analysis figures a check compares (docs/check.md "Figures"), their golden JSON file
// and the side-by-side comparison. GL-free.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/analysis.hpp"
#include "check/check_tolerances.hpp"
#include "scene/state.hpp"

namespace mg::check {

struct Figures {
  double k1 = 0;              // <k_1>: mean contacts per type-1 grain
  double k2 = 0;              // <k_2>
  int cluster_count = 0;      // connected components, monomers included
  int largest_cluster = 0;    // grains in the largest cluster
  int shape_counts[5] = {0, 0, 0, 0, 0};  // indexed by analysis::ShapeClass
  // Shown, never compared: how long the run was.
  std::int64_t steps = 0;
  double time_s = 0;          // simulated seconds
};

Figures figures_of(const analysis::Analysis& a, const State& final_state);

// The golden JSON text (keys: k1, k2, cluster_count, largest_cluster, shape_counts{monomer,
// dimer, globular, linear, branched}, steps, time_s); doubles printed to round-trip.
std::string golden_json_text(const Figures& f);
// Strict reading: every key present with the right type, no unknown key. Throws InputError
// "<source>: <key>: <what is wrong>".
Figures parse_golden_json(std::string_view text, const std::string& source);
// Throws InputError when the file cannot be read or is malformed.
Figures read_golden_json(const std::filesystem::path& path);

struct FigureRow {
  std::string name;              // "<k_1>", "clusters", "shape: linear", ...
  std::string golden, actual;    // as printed
  std::string tolerance;         // "+-0", "+-1e-06", "not compared"
  bool compared = true;
  bool ok = true;
};

// One row per figure, in a fixed order; informational rows (steps, time) are not compared.
std::vector<FigureRow> compare_figures(const Figures& actual, const Figures& golden, const Tolerances& t);
bool figures_agree(const std::vector<FigureRow>& rows);
// The rows as an aligned text table: figure, golden, actual, tolerance, verdict.
std::string figures_table(const std::vector<FigureRow>& rows);
// "clusters 12 -> 14 (+-0); <k_1> 1.5 -> 1.4 (+-1e-06)": the failing rows on one line.
std::string failing_figures_line(const std::vector<FigureRow>& rows);

}  // namespace mg::check
