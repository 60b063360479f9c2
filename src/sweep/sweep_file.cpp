#include "sweep/sweep_file.hpp"

#include <algorithm>
#include <cstdio>
#include <thread>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "run/batch.hpp"
#include "sweep/results_table.hpp"
#include "sweep/run_record.hpp"
#include "sweep/sweep_spec.hpp"

namespace mg::sweep {

namespace {

// Found before the sweep starts: a point's folder that is a symlink is refused, and a rerun
// into folders holding another scene's finished runs redoes them: said, not silent.
void check_point_folders(const std::vector<SweepPoint>& points, const std::string& out) {
  for (const auto& p : points) run::refuse_symlinked_run_folder(std::filesystem::path(out) / p.name);
  const auto other = points_of_other_scenes(points, out);
  if (other.empty()) return;
  std::fprintf(stderr, "%s\n",
               one_line("magrains: warning: " + out + ": " + std::to_string(other.size()) +
                        " finished runs of another scene are in the folders of this sweep's points (e.g. " +
                        other.front()->name + "); they are redone, replacing them (give another --out to keep them)")
                   .c_str());
}

// Every run this sweep finished or found is in its folder at the end, unless another process
// replaced it meanwhile (two sweeps of different scenes into one --out): then this sweep's
// tables lack it, and that is an error, not success.
void refuse_replaced_runs(const std::vector<SweepPoint>& points, const std::string& out, std::size_t counted,
                          const SweepOutcome& o) {
  if (o.interrupted || o.abandoned > 0 || counted >= points.size()) return;
  const auto other = points_of_other_scenes(points, out);
  throw RuntimeFailure(one_line(
      out + ": " + std::to_string(points.size() - counted) + " runs of this sweep were replaced meanwhile" +
      (other.empty() ? std::string() : " by another scene's (e.g. " + other.front()->name + ")") +
      ", left out of its tables: another sweep writes into the same folders; give each sweep its own --out"));
}

void report_outcome(const SweepOutcome& o) {
  if (o.ran > 0)
    std::fprintf(stderr,
                 "magrains: %d runs in %s wall, %.2f runs/min; per run (one thread each) %.2f s wall, %.2f s CPU\n",
                 o.ran, Progress::format_duration(o.wall_s).c_str(), o.ran / (o.wall_s / 60), o.run_wall_s / o.ran,
                 o.run_cpu_s / o.ran);
  if (o.unstable > 0)
    std::fprintf(stderr, "magrains: warning: %d runs stopped unstable (left out of aggregate.csv)\n", o.unstable);
}

}  // namespace

SweepFileResult run_sweep_file(const SweepRequest& a) {
  SweepFileResult result;
  const SweepSpec spec = load_sweep_file(a.file);
  result.points = expand_points(spec);
  const bool sharded = !a.shard.empty();
  if (sharded) result.points = select_shard(result.points, parse_shard(a.shard));
  const auto& points = result.points;
  const int jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // Every point that cannot run is found now, in a dry run too, not halfway through.
  check_placement(points, a.file);
  check_directory_writable(a.out);
  check_point_folders(points, a.out);
  if (a.dry_run) return result;

  SweepOptions opt;
  opt.jobs = jobs;
  opt.interrupt = a.interrupt;
  std::fprintf(stderr, "magrains: sweep %s: %zu runs%s into %s, %d jobs\n", a.file.c_str(), points.size(),
               sharded ? (" (shard " + a.shard + ")").c_str() : "", a.out.c_str(), jobs);
  const SweepOutcome& o = result.outcome = run_sweep(points, a.out, opt);
  report_outcome(o);
  if (sharded && o.interrupted) {
    std::fprintf(stderr, "magrains: shard %s interrupted, finished runs kept; run the same command again to finish it\n",
                 a.shard.c_str());
  } else if (sharded) {
    std::fprintf(stderr, "magrains: shard %s done; merge the shards with `magrains collect %s`\n", a.shard.c_str(),
                 a.out.c_str());
  } else {
    std::vector<RunRecord> records;
    for (const auto& p : points)
      if (auto r = read_run_record(std::filesystem::path(a.out) / p.name); r && r->hash == p.hash)
        records.push_back(std::move(*r));  // a folder of the point's name holding another scene's run is not counted
    result.tables = a.tables.empty() ? a.out : a.tables;
    result.runs_in_tables = records.size();
    write_tables(result.tables, records);
    std::fprintf(stderr,
                 "magrains: wrote %s/{results.csv,aggregate.csv,cluster_sizes.csv,series_aggregate.csv} "
                 "(%zu of %zu runs)\n",
                 result.tables.c_str(), result.runs_in_tables, points.size());
    refuse_replaced_runs(points, a.out, result.runs_in_tables, o);
  }
  return result;
}

}  // namespace mg::sweep
