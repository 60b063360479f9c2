#pragma once
// Many scenes run at once: the one home of "run many scenes" (sweep, check, panel, bench).
// Configs in; worker threads, one single-threaded run each; Ctrl-C; the first error; run
// folders written as a whole, and reused by one content test (run_folder_finished: the hash
// of the resolved config and a complete, valid summary); results out, in the calling thread.

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "run/run_scene.hpp"

namespace mg::run {

struct BatchJob {
  SceneConfig config;
  std::string label;                   // names the job in messages and progress ("DD_mu1_phi1_seed01")
  std::filesystem::path dir;           // its run folder; empty: none, the result is only handed out
  std::vector<std::pair<std::string, std::string>> extra_files;  // (name, content) written with the run
  std::function<void(const physics::Simulation&)> on_step;       // after every step, in the worker
  bool record_series = false;  // keep the run's series (RunOptions::record_series): series.csv in its folder
  // Whether a finished run of another scene in `dir` may be redone (replaced). false: one
  // found there once this job's turn comes (another process wrote it meanwhile) is refused.
  bool replace_other_scene = true;
};

struct BatchOptions {
  int jobs = 1;                                  // worker threads
  const std::atomic<bool>* interrupt = nullptr;  // stop taking jobs and abandon the running ones
  bool reuse = true;                             // a job whose folder is finished is not run again
  bool stop_on_error = true;                     // the first error stops the batch and is rethrown;
                                                 // false: each error is handed to on_done
  std::string progress_label;                    // a progress line on stderr ("sweep"); empty: none
  // In the calling thread, in the order jobs end: a finished or interrupted run (`result`),
  // a reused folder (result null, error empty), or, without stop_on_error, a failed job
  // (`error`, the exception's message). Jobs never started (after an interrupt or an error)
  // are not handed out.
  std::function<void(std::size_t job, const RunResult* result, const std::string& error)> on_done;
};

struct BatchOutcome {
  int total = 0;       // jobs given
  int reused = 0;      // finished run folders found, not run again
  int ran = 0;         // runs finished (and written) by this call
  int abandoned = 0;   // started but interrupted: nothing written
  int failed = 0;      // threw (only without stop_on_error)
  int unstable = 0;    // finished with stop reason "unstable"
  bool interrupted = false;
  int workers = 0;     // threads used
  double wall_s = 0;
  double run_wall_s = 0;  // sum of the wall seconds of the runs done (one thread each)
  double run_cpu_s = 0;   // sum of their CPU seconds (the thread's CPU clock)
};

// Throws RuntimeFailure "DIR: is a symlink, not a run folder of its own" when `dir` is a
// symlink: a run into it would replace (or reuse) another folder's files. run_batch refuses
// such a job before anything runs; a command that prints first calls it earlier.
void refuse_symlinked_run_folder(const std::filesystem::path& dir);

// Runs the jobs. With stop_on_error, the first exception of a job is rethrown (its label
// prefixed, InputError and RuntimeFailure keeping their kind) after every worker stopped.
BatchOutcome run_batch(const std::vector<BatchJob>& jobs, const BatchOptions& options);

// Whether the folder of `job` holds its finished run: run_folder_finished for the hash of its
// config, and each of its extra files present.
bool job_finished(const BatchJob& job);

// One per hardware thread (at least 1).
int default_jobs();

}  // namespace mg::run
