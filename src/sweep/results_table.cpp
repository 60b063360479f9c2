#include "sweep/results_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "sweep/csv_table.hpp"
#include "sweep/series_aggregate.hpp"
#include "sweep/statistics.hpp"

namespace mg::sweep {
namespace fs = std::filesystem;
namespace {

const std::set<std::string> kMainAxes = {"scene.mixture", "scene.dipole_ratio", "scene.mix_ratio"};

std::string num(double v) { return csv_number(v); }

std::string cell(const std::string& s) { return csv_cell(s); }

std::string axis_label(const RunRecord& r, const std::string& key) {
  for (const auto& [k, v] : r.axes)
    if (k == key) return v;
  return "";
}

bool same_point(const RunRecord& a, const RunRecord& b) { return a.group_hash == b.group_hash && a.group == b.group; }

}  // namespace

std::string point_cells(const RunRecord& r, const std::vector<std::string>& extras) {
  std::string s = cell(r.group) + "," + cell(r.mixture) + "," + num(r.dipole_ratio) + "," + num(r.mix_ratio);
  for (const auto& k : extras) s += "," + cell(axis_label(r, k));
  return s;
}

std::string point_header(const std::vector<std::string>& extras) {
  std::string s = "point,mixture,dipole_ratio,mix_ratio";
  for (const auto& k : extras) s += "," + cell(k);
  return s;
}

std::vector<std::vector<const RunRecord*>> groups_of(const std::vector<RunRecord>& records) {
  std::vector<std::vector<const RunRecord*>> groups;
  for (const auto& r : records) {
    if (groups.empty() || !same_point(*groups.back().front(), r)) groups.emplace_back();
    groups.back().push_back(&r);
  }
  return groups;
}

std::vector<std::string> extra_axis_keys(const std::vector<RunRecord>& records) {
  std::vector<std::string> keys;
  for (const auto& r : records)
    for (const auto& [k, v] : r.axes)
      if (!kMainAxes.count(k) && std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  return keys;
}

void sort_records(std::vector<RunRecord>& records) {
  const auto extras = extra_axis_keys(records);
  auto key = [&](const RunRecord& r) {
    std::vector<std::string> e;
    for (const auto& k : extras) e.push_back(axis_label(r, k));
    return std::make_tuple(r.mixture, r.mix_ratio, r.dipole_ratio, e, r.group, r.group_hash, r.seed);
  };
  std::stable_sort(records.begin(), records.end(), [&](const RunRecord& a, const RunRecord& b) { return key(a) < key(b); });
}

std::string results_csv(const std::vector<RunRecord>& records) {
  const auto extras = extra_axis_keys(records);
  std::ostringstream os;
  os << point_header(extras)
     << ",seed,n_grains,n_type1,k_mean,k1_mean,k2_mean,contacts,mixed_contacts,cluster_count,largest_cluster,"
        "monomer_fraction,dimer_fraction,n_monomer,n_dimer,n_globular,n_linear,n_branched,psi4,psi6,psi4_local,"
        "psi6_local,steps,"
        "simulated_time_s,stop_reason,wall_seconds,cpu_seconds,run\n";
  for (const auto& r : records) {
    os << point_cells(r, extras) << "," << r.seed << "," << r.n_grains << "," << r.n_type1 << "," << num(r.k) << ","
       << num(r.k1) << "," << num(r.k2) << "," << r.contacts << "," << r.mixed_contacts << "," << r.cluster_count << ","
       << r.largest_cluster << "," << num(r.monomer_fraction) << "," << num(r.dimer_fraction);
    for (int c = 0; c < 5; ++c) os << "," << r.shape_counts[c];
    os << "," << num(r.psi4) << "," << num(r.psi6) << "," << num(r.psi4_local) << "," << num(r.psi6_local) << ","
       << r.steps << "," << num(r.simulated_time_s) << ","
       << cell(r.stop_reason) << "," << num(r.wall_seconds) << "," << num(r.cpu_seconds) << "," << cell(r.dir.filename().string()) << "\n";
  }
  return os.str();
}

std::string aggregate_csv(const std::vector<RunRecord>& records) {
  const auto extras = extra_axis_keys(records);
  struct Metric {
    std::string name;
    double (*get)(const RunRecord&);
  };
  static const Metric metrics[] = {
      {"k1", [](const RunRecord& r) { return r.k1; }},
      {"k", [](const RunRecord& r) { return r.k; }},
      {"k2", [](const RunRecord& r) { return r.k2; }},
      {"cluster_count", [](const RunRecord& r) { return double(r.cluster_count); }},
      {"largest_cluster", [](const RunRecord& r) { return double(r.largest_cluster); }},
      {"monomer_fraction", [](const RunRecord& r) { return r.monomer_fraction; }},
      {"dimer_fraction", [](const RunRecord& r) { return r.dimer_fraction; }},
      // Shape-class fractions: clusters of that class over all clusters of the run.
      {"frac_globular", [](const RunRecord& r) { return r.cluster_count ? double(r.shape_counts[2]) / r.cluster_count : 0.0; }},
      {"frac_linear", [](const RunRecord& r) { return r.cluster_count ? double(r.shape_counts[3]) / r.cluster_count : 0.0; }},
      {"frac_branched", [](const RunRecord& r) { return r.cluster_count ? double(r.shape_counts[4]) / r.cluster_count : 0.0; }},
      {"psi4", [](const RunRecord& r) { return r.psi4; }},
      {"psi6", [](const RunRecord& r) { return r.psi6; }},
      {"psi4_local", [](const RunRecord& r) { return r.psi4_local; }},
      {"psi6_local", [](const RunRecord& r) { return r.psi6_local; }},
  };
  std::ostringstream os;
  os << point_header(extras) << ",point_hash,n,n_unstable";
  for (const auto& m : metrics) os << "," << m.name << "_mean," << m.name << "_sd," << m.name << "_se";
  os << ",simulated_time_s_mean,wall_seconds_mean,cpu_seconds_mean\n";
  for (const auto& g : groups_of(records)) {
    std::vector<const RunRecord*> ok;
    for (const RunRecord* r : g)
      if (r->stop_reason != "unstable") ok.push_back(r);
    os << point_cells(*g.front(), extras) << "," << cell(g.front()->group_hash) << "," << ok.size() << ","
       << g.size() - ok.size();
    for (const auto& m : metrics) {
      std::vector<double> x;
      for (const RunRecord* r : ok) x.push_back(m.get(*r));
      const SampleStats s = sample_stats(x);
      os << "," << num(s.mean) << "," << num(s.sd) << "," << num(s.se);
    }
    std::vector<double> t, w, c;
    for (const RunRecord* r : ok) t.push_back(r->simulated_time_s), w.push_back(r->wall_seconds), c.push_back(r->cpu_seconds);
    os << "," << num(sample_stats(t).mean) << "," << num(sample_stats(w).mean) << "," << num(sample_stats(c).mean) << "\n";
  }
  return os.str();
}

std::string cluster_sizes_csv(const std::vector<RunRecord>& records) {
  const auto extras = extra_axis_keys(records);
  std::ostringstream os;
  os << point_header(extras) << ",point_hash,n,size,clusters_per_run,grain_fraction\n";
  for (const auto& g : groups_of(records)) {
    std::vector<const RunRecord*> ok;
    for (const RunRecord* r : g)
      if (r->stop_reason != "unstable") ok.push_back(r);
    if (ok.empty()) continue;
    std::size_t max_size = 0;
    for (const RunRecord* r : ok) max_size = std::max(max_size, r->size_histogram.size());
    for (std::size_t s = 1; s < max_size; ++s) {
      double clusters = 0, grains = 0;
      for (const RunRecord* r : ok) {
        const int c = s < r->size_histogram.size() ? r->size_histogram[s] : 0;
        clusters += c;
        grains += r->n_grains > 0 ? double(c) * s / r->n_grains : 0.0;
      }
      if (clusters == 0) continue;
      os << point_cells(*g.front(), extras) << "," << cell(g.front()->group_hash) << "," << ok.size() << "," << s << ","
         << num(clusters / ok.size()) << "," << num(grains / ok.size()) << "\n";
    }
  }
  return os.str();
}

std::vector<RunRecord> find_run_records(const std::vector<fs::path>& dirs, int* duplicates, bool reanalyse) {
  std::vector<RunRecord> records;
  std::set<std::string> seen;
  int dup = 0;
  for (const auto& d : dirs) {
    std::error_code ec;
    if (!fs::is_directory(d, ec)) throw InputError(d.string() + ": not a folder");
    std::vector<fs::path> run_dirs;
    if (fs::exists(d / kPointFile)) run_dirs.push_back(d);
    for (fs::recursive_directory_iterator it(d, ec), end; it != end; it.increment(ec)) {
      if (ec) break;
      if (it->is_regular_file() && it->path().filename() == kPointFile && it->path().parent_path() != d)
        run_dirs.push_back(it->path().parent_path());
    }
    std::sort(run_dirs.begin(), run_dirs.end());
    for (const auto& rd : run_dirs) {
      auto r = read_run_record(rd);
      if (!r) {
        if (reanalyse) refuse_unreadable_final_state(rd);
        continue;
      }
      if (!seen.insert(r->hash).second) {
        ++dup;
        continue;
      }
      if (reanalyse) reanalyse_run_record(*r);
      records.push_back(std::move(*r));
    }
  }
  if (duplicates) *duplicates = dup;
  return records;
}

void write_tables(const fs::path& out_dir, std::vector<RunRecord> records) {
  sort_records(records);
  ensure_directory(out_dir);
  // As one set: a full disk leaves the old four, never new ones beside an old one.
  write_files_atomically({{out_dir / "results.csv", results_csv(records)},
                          {out_dir / "aggregate.csv", aggregate_csv(records)},
                          {out_dir / "cluster_sizes.csv", cluster_sizes_csv(records)},
                          {out_dir / kSeriesAggregateFile, series_aggregate_csv(records)}});
}

}  // namespace mg::sweep
