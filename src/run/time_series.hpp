#pragma once
// A run measured over time (docs/analysis.md, "Time series"): every K steps the state is
// analysed (geometric contacts) and one row kept; `run` writes them as series.csv, `plot`
// draws them and the movie overlay shows the same numbers (series_row is the one place
// they are computed).

#include <cstdint>
#include <string>
#include <vector>

#include "analysis/analysis.hpp"
#include "physics/simulation.hpp"
#include "scene/state.hpp"

namespace mg::run {

struct SeriesRow {
  double t_s = 0;
  double kinetic_energy_J = 0;
  double k1_mean = 0, k_mean = 0;  // <k_1>, <k>
  int clusters = 0;                // clusters of two or more grains
  int monomers = 0;                // single grains
  int largest_cluster = 0;         // grains
  double monomer_fraction = 0;     // monomers / clusters of any size (summary.json's definition)
};

SeriesRow series_row(const State& s, const analysis::Analysis& a, double kinetic_energy_J);

// Collects a row every `every_steps` steps from a running simulation
// (run::RunOptions::on_step); every_steps < 1 collects nothing.
class SeriesRecorder {
 public:
  explicit SeriesRecorder(int every_steps) : every_(every_steps) {}
  void sample(const physics::Simulation& sim);
  // Adds the initial state (at rest: kinetic energy 0) in front, and the final state when
  // the run stopped between two samples.
  void finish(const State& initial_state, const State& final_state, double final_kinetic_energy_J);
  const std::vector<SeriesRow>& rows() const { return rows_; }

 private:
  int every_;
  std::int64_t last_step_ = -1;
  std::vector<SeriesRow> rows_;
};

// series.csv: a header line "t_s,kinetic_energy_J,k1_mean,k_mean,clusters,monomers,
// largest_cluster,monomer_fraction" and one line per row.
std::string series_csv(const std::vector<SeriesRow>& rows);

}  // namespace mg::run
