#pragma once
// The cells of a panel grid: for every page, row and column the resolved scene of each seed
// the cell needs (one, or all seeds of the representative choice) and the batch job that
// makes its run folder. Every config is built and validated here, before anything runs.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "panel/grid_spec.hpp"
#include "run/batch.hpp"

namespace mg::panel {

struct CellRun {
  std::uint64_t seed = 0;
  run::BatchJob job;               // config, label, the folder it is written to when simulated
  std::filesystem::path found;     // a finished run folder of job.config; empty: missing
};

struct GridCell {
  std::string label;               // "DD · P = 5 steps · μ₁/μ₂ = 3", for messages
  std::vector<CellRun> runs;       // one per seed, in the order of the seeds
};

struct GridPage {
  std::string title;               // the grid's title, with the page's label
  std::filesystem::path out;       // the picture
  std::vector<std::string> row_labels, column_labels;
  std::vector<GridCell> cells;     // row-major
};

// Builds every page. Throws InputError naming the grid or sweep file line (or --fix flag) of
// a value its scene key refuses ("grid.toml:4: rows: propulsion.period_steps: must be an
// integer (got 2.5)").
std::vector<GridPage> expand_grid(const GridSpec& g);

// The title from the fixed keys when the grid gives none: "DD   φ₁/φ₂ = 1".
std::string default_title(const GridSpec& g);

}  // namespace mg::panel
