#pragma once
// Runs the points of a sweep through the batch runner (run/batch.hpp): N worker threads, one
// single-threaded run each, finished run folders reused. An interrupt stops taking new runs
// and abandons the running ones (their folders stay unfinished and are redone next time).

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "run/batch.hpp"
#include "sweep/sweep_points.hpp"

namespace mg::sweep {

struct SweepOptions {
  int jobs = 1;                                  // worker threads
  bool progress = true;                          // progress line on stderr
  const std::atomic<bool>* interrupt = nullptr;  // stop cleanly when it becomes true
  // Called in the calling thread after each run is written, with its point; for tests.
  std::function<void(const SweepPoint&)> on_run_done;
};

struct SweepOutcome {
  int total = 0;       // points given
  int skipped = 0;     // already finished before this call
  int ran = 0;         // finished by this call
  int abandoned = 0;   // started but interrupted: left unfinished
  int unstable = 0;    // finished with stop reason "unstable"
  bool interrupted = false;
  double wall_s = 0;
  double run_wall_s = 0;  // sum of the wall seconds of the runs done (one thread each)
  double run_cpu_s = 0;   // sum of their CPU seconds (the thread's CPU clock)
};

// The batch job of one point: its run folder under `out_dir`, with point.json and config.hash
// (sweep/run_record.hpp). `magrains panel --from-sweep` runs a sweep's missing points with it.
run::BatchJob sweep_job(const SweepPoint& p, const std::filesystem::path& out_dir);

// The points whose folder under `out_dir` holds a finished run of another scene (the same
// folder name, another config hash: an earlier sweep's, or one running now into the same
// --out). A sweep redoes them, replacing that run; its tables never count it.
std::vector<const SweepPoint*> points_of_other_scenes(const std::vector<SweepPoint>& points,
                                                      const std::filesystem::path& out_dir);

SweepOutcome run_sweep(const std::vector<SweepPoint>& points, const std::filesystem::path& out_dir,
                       const SweepOptions& options);

}  // namespace mg::sweep
