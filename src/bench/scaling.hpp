#pragma once
// The scaling benchmark (docs/speed-vs-error.md "Scaling"): the reference scene grown to N
// grains at the paper's packing fraction (the arena's diameter grows as sqrt(N / 300)),
// stepped for a fixed number of steps from its start, with the exact dipole sum and with a
// cutoff found through a cell list. Per-step cost split into Box2D, the dipole sum and the
// rest; the cutoff's RMS magnetic-force error measured on the state the run ends in.

#include <filesystem>
#include <string>
#include <vector>

namespace mg::bench {

struct ScalingOptions {
  std::vector<int> grains = {300, 1000, 3000, 10000};
  std::vector<double> cutoffs_d = {6.0};   // each with the cell list; 0 = the exact sum
  int steps = 1000;                        // steps per run, from t = 0 (the grains propelled)
  int exact_steps_max_n = 3000;            // above this N the exact sum runs exact_steps_large
  int exact_steps_large = 30;              // (it is O(N^2); its cost: docs/speed-vs-error.md "Scaling")
  std::vector<std::string> base_sets;      // changes to the reference scene
  std::filesystem::path out_dir = "docs/bench";
};

struct ScalingRow {
  int grains = 0;
  double arena_diameter_d = 0;
  double cutoff_d = 0;                     // 0: exact all-pairs sum
  long long steps = 0;
  double box2d_us = 0, dipole_us = 0, rest_us = 0;  // CPU microseconds per step (wall split x CPU/wall)
  double cpu_us = 0;                       // CPU microseconds per step of the whole step loop
  double force_error = 0;                  // RMS relative force error against the exact sum
};

std::vector<ScalingRow> run_scaling(const ScalingOptions& options);

// The markdown table (cost relative to the first row of the same cutoff too).
std::string scaling_table(const std::vector<ScalingRow>& rows);

// Writes scaling.dat, scaling.gp and scaling.png (log-log cost against N) into dir; false
// with a message on stderr when gnuplot is missing or fails.
bool draw_scaling_plot(const std::filesystem::path& dir, const std::vector<ScalingRow>& rows);

}  // namespace mg::bench
