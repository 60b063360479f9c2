#pragma once
// A sweep file run as `magrains sweep` runs it, for the command and the Python module alike:
// its points (or one shard of them) checked, run in parallel into their run folders, then
// the tables of every finished run written (docs/sweeps.md). Progress and warnings go to
// stderr.

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include "sweep/sweep_points.hpp"
#include "sweep/sweep_runner.hpp"

namespace mg::sweep {

struct SweepRequest {
  std::string file;              // the sweep file (TOML)
  std::string out = "out/sweep"; // one run folder per point below it
  std::string shard;             // "I/N": only shard I of N (no tables: `magrains collect` merges); empty: all
  std::string tables;            // where the tables go; empty: `out`
  int jobs = 0;                  // runs in parallel; 0: the number of cores
  bool dry_run = false;          // check and list the points, run nothing
  const std::atomic<bool>* interrupt = nullptr;  // stop cleanly when it becomes true
};

struct SweepFileResult {
  std::vector<SweepPoint> points;  // the points of this call (its shard's)
  SweepOutcome outcome;            // empty for a dry run
  std::filesystem::path tables;    // the folder of the tables written; empty when none (dry run, shard)
  std::size_t runs_in_tables = 0;
};

// Every point that cannot run is found before any runs (InputError). A run of this sweep
// replaced meanwhile by another sweep's is a RuntimeFailure after the tables are written.
SweepFileResult run_sweep_file(const SweepRequest& request);

}  // namespace mg::sweep
