// magrains sweep SWEEP.toml [--jobs N] [--out DIR] [--shard I/N]
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/flag_checks.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "sweep/sweep_file.hpp"

namespace mg::cli {

void add_sweep_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("sweep", "Run every point of a sweep file in parallel; resumable and shardable");
  struct Args {
    std::string file, out = "out/sweep", shard, tables;
    int jobs = 0;
    bool dry_run = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("SWEEP_FILE", a->file, "Sweep file (TOML, docs/sweeps.md)")->required();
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
    sweep::SweepRequest request;
    request.file = a->file, request.out = a->out, request.shard = a->shard, request.tables = a->tables;
    request.jobs = a->jobs, request.dry_run = a->dry_run;
    if (!a->dry_run) install_interrupt_handler();
    request.interrupt = interrupt_flag();
    const sweep::SweepFileResult r = sweep::run_sweep_file(request);
    if (a->dry_run)
      for (const auto& p : r.points) std::printf("%s\n", p.name.c_str());
    exit_code = r.outcome.interrupted ? kExitInterrupted : 0;
  });
}

}  // namespace mg::cli
