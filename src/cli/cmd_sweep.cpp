// magrains sweep SWEEP.toml [--jobs N] [--out DIR] [--shard I/N]
#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>

#include "cli/commands.hpp"
#include "cli/flag_checks.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/progress.hpp"
#include "run/batch.hpp"
#include "sweep/results_table.hpp"
#include "sweep/run_record.hpp"
#include "sweep/sweep_points.hpp"
#include "sweep/sweep_runner.hpp"
#include "sweep/sweep_spec.hpp"

namespace mg::cli {

namespace {

// Found before the sweep starts: a point's folder that is a symlink is refused, and a rerun
// into folders holding another scene's finished runs redoes them: said, not silent.
void check_point_folders(const std::vector<sweep::SweepPoint>& points, const std::string& out) {
  for (const auto& p : points) run::refuse_symlinked_run_folder(std::filesystem::path(out) / p.name);
  const auto other = sweep::points_of_other_scenes(points, out);
  if (other.empty()) return;
  std::fprintf(stderr, "%s\n",
               one_line("magrains: warning: " + out + ": " + std::to_string(other.size()) +
                        " finished runs of another scene are in the folders of this sweep's points (e.g. " +
                        other.front()->name + "); they are redone, replacing them (give another --out to keep them)")
                   .c_str());
}

// Every run this sweep finished or found is in its folder at the end, unless another process
// replaced it meanwhile (two sweeps of different scenes into one --out): then this sweep's
// tables lack it, and that is an error, not exit 0.
void refuse_replaced_runs(const std::vector<sweep::SweepPoint>& points, const std::string& out, std::size_t counted,
                          const sweep::SweepOutcome& o) {
  if (o.interrupted || o.abandoned > 0 || counted >= points.size()) return;
  const auto other = sweep::points_of_other_scenes(points, out);
  throw RuntimeFailure(one_line(
      out + ": " + std::to_string(points.size() - counted) + " runs of this sweep were replaced meanwhile" +
      (other.empty() ? std::string() : " by another scene's (e.g. " + other.front()->name + ")") +
      ", left out of its tables: another sweep writes into the same folders; give each sweep its own --out"));
}

}  // namespace

void add_sweep_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("sweep", "Run every point of a sweep file in parallel; resumable and shardable");
  struct Args {
    std::string file, out = "out/sweep", shard, tables;
    int jobs = 0;
    bool dry_run = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("sweep", a->file, "Sweep file (TOML, docs/sweeps.md)")->required();
  cmd->add_option("--out", a->out, "Output folder: one run folder per point, results.csv, aggregate.csv")
      ->capture_default_str()->check(non_empty_path());
  cmd->add_option("--jobs,-j", a->jobs, "Runs in parallel (default: the number of cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--shard", a->shard, "Run only shard I of N (I/N, 1 <= I <= N); merge with `magrains collect`");
  cmd->add_option("--tables", a->tables,
                  "Where to write results.csv, aggregate.csv, cluster_sizes.csv, series_aggregate.csv (default: "
                  "--out; use it when several sweeps share one run folder)")
      ->check(non_empty_path());
  cmd->add_flag("--dry-run", a->dry_run, "List the run folders of the points and exit");
  cmd->callback([a, &exit_code] {
    const sweep::SweepSpec spec = sweep::load_sweep_file(a->file);
    std::vector<sweep::SweepPoint> points = sweep::expand_points(spec);
    const bool sharded = !a->shard.empty();
    if (sharded) points = sweep::select_shard(points, sweep::parse_shard(a->shard));
    const int jobs = a->jobs > 0 ? a->jobs : std::max(1u, std::thread::hardware_concurrency());
    // Every point that cannot run is found now, in a dry run too, not halfway through.
    sweep::check_placement(points, a->file);
    check_directory_writable(a->out);
    check_point_folders(points, a->out);
    if (a->dry_run) {
      for (const auto& p : points) std::printf("%s\n", p.name.c_str());
      exit_code = 0;
      return;
    }
    install_interrupt_handler();
    sweep::SweepOptions opt;
    opt.jobs = jobs;
    opt.interrupt = interrupt_flag();
    std::fprintf(stderr, "magrains: sweep %s: %zu runs%s into %s, %d jobs\n", a->file.c_str(), points.size(),
                 sharded ? (" (shard " + a->shard + ")").c_str() : "", a->out.c_str(), jobs);
    const sweep::SweepOutcome o = sweep::run_sweep(points, a->out, opt);
    if (o.ran > 0)
      std::fprintf(stderr,
                   "magrains: %d runs in %s wall, %.2f runs/min; per run (one thread each) %.2f s wall, %.2f s CPU\n",
                   o.ran, Progress::format_duration(o.wall_s).c_str(), o.ran / (o.wall_s / 60), o.run_wall_s / o.ran,
                   o.run_cpu_s / o.ran);
    if (o.unstable > 0)
      std::fprintf(stderr, "magrains: warning: %d runs stopped unstable (left out of aggregate.csv)\n", o.unstable);
    if (sharded && o.interrupted) {
      std::fprintf(stderr, "magrains: shard %s interrupted, finished runs kept; run the same command again to finish it\n",
                   a->shard.c_str());
    } else if (sharded) {
      std::fprintf(stderr, "magrains: shard %s done; merge the shards with `magrains collect %s`\n", a->shard.c_str(),
                   a->out.c_str());
    } else {
      std::vector<sweep::RunRecord> records;
      for (const auto& p : points)
        if (auto r = sweep::read_run_record(std::filesystem::path(a->out) / p.name); r && r->hash == p.hash)
          records.push_back(std::move(*r));  // a folder of the point's name holding another scene's run is not counted
      const std::string tables = a->tables.empty() ? a->out : a->tables;
      sweep::write_tables(tables, records);
      std::fprintf(stderr,
                   "magrains: wrote %s/{results.csv,aggregate.csv,cluster_sizes.csv,series_aggregate.csv} "
                   "(%zu of %zu runs)\n",
                   tables.c_str(), records.size(), points.size());
      refuse_replaced_runs(points, a->out, records.size(), o);
    }
    exit_code = o.interrupted ? kExitInterrupted : 0;
  });
}

}  // namespace mg::cli
