#pragma once
// The tables of a sweep, from its finished run records (pure text builders, plus the
// writer that scans folders):
//   results.csv        one row per run, every summary figure
//   aggregate.csv      one row per point: n, and mean, sd, se of the main figures
//   cluster_sizes.csv  per point and cluster size s: mean clusters of size s per run and
//                      the mean fraction of grains in them
//   series_aggregate.csv  per point and time: the runs' series.csv over seeds (series_aggregate.hpp)
// sd is the sample standard deviation over seeds (divisor n - 1), se = sd / sqrt(n).

#include <filesystem>
#include <string>
#include <vector>

#include "sweep/run_record.hpp"

namespace mg::sweep {

// Sorted by point (mixture, mix_ratio, dipole_ratio, extra axes, point hash) then seed.
void sort_records(std::vector<RunRecord>& records);
// The extra-axis keys found in the records, in first-seen order.
std::vector<std::string> extra_axis_keys(const std::vector<RunRecord>& records);
// The point columns that start every table's row: "point,mixture,dipole_ratio,mix_ratio"
// and the extra axes, and their cells for `r`.
std::string point_header(const std::vector<std::string>& extras);
std::string point_cells(const RunRecord& r, const std::vector<std::string>& extras);
// Consecutive records of one point (records sorted).
std::vector<std::vector<const RunRecord*>> groups_of(const std::vector<RunRecord>& records);

inline constexpr const char* kSeriesAggregateFile = "series_aggregate.csv";

std::string results_csv(const std::vector<RunRecord>& records);
// Runs whose stop reason is "unstable" are left out of the aggregates (counted in n_unstable).
std::string aggregate_csv(const std::vector<RunRecord>& records);
std::string cluster_sizes_csv(const std::vector<RunRecord>& records);

// Every finished run folder under `dirs` (searched recursively). Two folders with the
// same config hash (a run present in two shard outputs) count once; the second is reported.
// With `reanalyse`, each run's analysis figures are this build's analysis of its final.xyz
// (reanalyse_run_record), and a folder with a summary but no readable final.xyz is refused.
std::vector<RunRecord> find_run_records(const std::vector<std::filesystem::path>& dirs, int* duplicates = nullptr,
                                        bool reanalyse = false);

// Writes the four tables into `out_dir` atomically.
void write_tables(const std::filesystem::path& out_dir, std::vector<RunRecord> records);

}  // namespace mg::sweep
