#pragma once
// The time series of a sweep point over its seeds (docs/sweeps.md, "Series over seeds"):
// every run's series.csv (run/time_series.hpp) put on one time grid, the union of the
// times of all its rows, where a run is taken at its latest row at or before t. A run that
// stopped before t is thus held at its final state, which is where it stays: a run stops
// at rest. Mean, sd and standard error over the runs at each t (statistics.hpp).

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sweep/run_record.hpp"
#include "sweep/statistics.hpp"

namespace mg::sweep {

// The measured columns of series.csv that are aggregated, in this order.
inline constexpr std::array<const char*, 7> kSeriesMetrics = {
    "kinetic_energy_J", "k1_mean", "k_mean", "clusters", "monomers", "largest_cluster", "monomer_fraction"};
using SeriesValues = std::array<double, kSeriesMetrics.size()>;
inline constexpr std::size_t kKineticEnergy = 0;  // kinetic_energy_J's place in kSeriesMetrics

// One run's series: times (s, ascending as written) and the metrics at each.
struct RunSeries {
  std::vector<double> t_s;
  std::vector<SeriesValues> values;
};

// RUN_DIR/series.csv, or nullopt when the folder has none (a run made with
// output.series_every_steps = 0, or by a version that kept no series). InputError naming
// the file and line for a bad cell, a missing column, no row or times that go back.
std::optional<RunSeries> read_run_series(const std::filesystem::path& dir);

struct SeriesPointRow {
  double t_s = 0;
  int n = 0;          // runs aggregated (all runs of the point with a series)
  int n_running = 0;  // of them, runs measured at t itself: not yet stopped (the rest are held)
  std::array<SampleStats, kSeriesMetrics.size()> stats;
};

// The runs of one point on their common grid (empty runs are ignored).
std::vector<SeriesPointRow> aggregate_series(const std::vector<RunSeries>& runs);

// series_aggregate.csv: per point (the point columns of aggregate.csv, then point_hash) and
// grid time: t_s, n, n_running, and <metric>_mean, _sd, _se for each of kSeriesMetrics, then
// kinetic_energy_fwd_mean, _sd, _se: the kinetic energy in F_w d (the point's config.toml).
// `records` sorted (sort_records); unstable runs are left out, as in aggregate.csv.
std::string series_aggregate_csv(const std::vector<RunRecord>& records);

}  // namespace mg::sweep
