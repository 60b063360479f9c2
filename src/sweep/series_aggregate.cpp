#include "sweep/series_aggregate.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "run/run_folder.hpp"
#include "sweep/csv_table.hpp"
#include "sweep/results_table.hpp"
#include "sweep/series_figure.hpp"

namespace mg::sweep {
namespace fs = std::filesystem;

std::optional<RunSeries> read_run_series(const fs::path& dir) {
  const fs::path file = dir / run::kSeriesFile;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  const CsvTable t = load_csv(file.string());
  if (t.rows.empty()) throw InputError(file.string() + ": no rows");
  const int c_t = t.column("t_s");
  std::array<int, kSeriesMetrics.size()> cols{};
  for (std::size_t m = 0; m < kSeriesMetrics.size(); ++m) cols[m] = t.column(kSeriesMetrics[m]);
  RunSeries s;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double time = t.number(r, c_t);
    if (!std::isfinite(time) || (!s.t_s.empty() && time < s.t_s.back()))
      throw InputError(file.string() + ":" + std::to_string(r + 2) + ": t_s: not finite or earlier than the row before");
    SeriesValues v{};
    for (std::size_t m = 0; m < kSeriesMetrics.size(); ++m) v[m] = t.number(r, cols[m]);
    s.t_s.push_back(time);
    s.values.push_back(v);
  }
  return s;
}

std::vector<SeriesPointRow> aggregate_series(const std::vector<RunSeries>& runs) {
  std::vector<const RunSeries*> used;
  std::vector<double> grid;
  for (const RunSeries& r : runs) {
    if (r.t_s.empty()) continue;
    used.push_back(&r);
    grid.insert(grid.end(), r.t_s.begin(), r.t_s.end());
  }
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  std::vector<SeriesPointRow> out;
  std::vector<std::size_t> at(used.size(), 0);  // per run: its latest row at or before t
  for (double t : grid) {
    SeriesPointRow row;
    row.t_s = t;
    std::array<std::vector<double>, kSeriesMetrics.size()> x;
    for (std::size_t k = 0; k < used.size(); ++k) {
      const RunSeries& r = *used[k];
      if (r.t_s.front() > t) continue;  // starts later (never for series of one point: all start at t = 0)
      while (at[k] + 1 < r.t_s.size() && r.t_s[at[k] + 1] <= t) ++at[k];
      ++row.n;
      if (r.t_s.back() >= t) ++row.n_running;
      for (std::size_t m = 0; m < kSeriesMetrics.size(); ++m) x[m].push_back(r.values[at[k]][m]);
    }
    // Sorted, so the sums and thus the table do not depend on the order of the runs.
    for (std::size_t m = 0; m < kSeriesMetrics.size(); ++m) {
      std::sort(x[m].begin(), x[m].end());
      row.stats[m] = sample_stats(x[m]);
    }
    out.push_back(row);
  }
  return out;
}

std::string series_aggregate_csv(const std::vector<RunRecord>& records) {
  const auto extras = extra_axis_keys(records);
  std::ostringstream os;
  os << point_header(extras) << ",point_hash,t_s,n,n_running";
  for (const char* m : kSeriesMetrics) os << "," << m << "_mean," << m << "_sd," << m << "_se";
  os << ",kinetic_energy_fwd_mean,kinetic_energy_fwd_sd,kinetic_energy_fwd_se\n";
  for (const auto& g : groups_of(records)) {
    std::vector<RunSeries> runs;
    for (const RunRecord* r : g)
      if (r->stop_reason != "unstable")
        if (auto s = read_run_series(r->dir)) runs.push_back(std::move(*s));
    const std::string point = point_cells(*g.front(), extras) + "," + csv_cell(g.front()->group_hash) + ",";
    // The kinetic energy in F_w d too, the unit of the progress line and the stop rule: the
    // runs of a point share their scene but the seed, so one F_w d scales all three figures.
    const double fw_d = fw_d_J(load_config_file((g.front()->dir / "config.toml").string()));
    for (const SeriesPointRow& row : aggregate_series(runs)) {
      os << point << csv_number(row.t_s) << "," << row.n << "," << row.n_running;
      for (const SampleStats& s : row.stats)
        os << "," << csv_number(s.mean) << "," << csv_number(s.sd) << "," << csv_number(s.se);
      const SampleStats& e = row.stats[kKineticEnergy];
      os << "," << csv_number(e.mean / fw_d) << "," << csv_number(e.sd / fw_d) << "," << csv_number(e.se / fw_d) << "\n";
    }
  }
  return os.str();
}

}  // namespace mg::sweep
