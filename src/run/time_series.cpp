#include "run/time_series.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mg::run {

SeriesRow series_row(const State& s, const analysis::Analysis& a, double kinetic_energy_J) {
  SeriesRow r;
  r.t_s = s.time_s;
  r.kinetic_energy_J = kinetic_energy_J;
  r.k1_mean = a.mean_degree_type1;
  r.k_mean = a.mean_degree;
  const analysis::ClusterCounts counts = analysis::cluster_counts(a);
  r.clusters = counts.clusters;
  r.monomers = counts.monomers;
  r.largest_cluster = a.largest_cluster;
  r.monomer_fraction = a.monomer_fraction;
  return r;
}

void SeriesRecorder::sample(const physics::Simulation& sim) {
  const State& s = sim.state();
  if (every_ < 1 || s.step % every_ != 0 || s.step == last_step_) return;
  rows_.push_back(series_row(s, analysis::analyse(s), sim.kinetic_energy_J()));
  last_step_ = s.step;
}

void SeriesRecorder::finish(const State& initial_state, const State& final_state, double final_kinetic_energy_J) {
  if (every_ < 1) return;
  rows_.insert(rows_.begin(), series_row(initial_state, analysis::analyse(initial_state), 0.0));
  if (final_state.step == last_step_ || final_state.step == initial_state.step) return;
  rows_.push_back(series_row(final_state, analysis::analyse(final_state), final_kinetic_energy_J));
  last_step_ = final_state.step;
}

std::string series_csv(const std::vector<SeriesRow>& rows) {
  std::string out = "t_s,kinetic_energy_J,k1_mean,k_mean,clusters,monomers,largest_cluster,monomer_fraction\n";
  char buf[256];
  for (const SeriesRow& r : rows) {
    std::snprintf(buf, sizeof buf, "%.6g,%.6g,%.6g,%.6g,%d,%d,%d,%.6g\n", r.t_s, r.kinetic_energy_J, r.k1_mean,
                  r.k_mean, r.clusters, r.monomers, r.largest_cluster, r.monomer_fraction);
    out += buf;
  }
  return out;
}

}  // namespace mg::run
