#include "run/batch.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "core/clock.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "run/config_hash.hpp"
#include "run/folder_lock.hpp"
#include "run/run_folder.hpp"

namespace mg::run {
namespace {

// A job's end, handed from a worker to the calling thread.
struct Ended {
  std::size_t job = 0;
  std::optional<RunResult> result;
  std::string error;
};

[[noreturn]] void rethrow_labelled(const std::exception_ptr& e, const std::string& label) {
  try {
    std::rethrow_exception(e);
  } catch (const InputError& x) {
    throw InputError(label + ": " + x.what());
  } catch (const RuntimeFailure& x) {
    throw RuntimeFailure(label + ": " + x.what());
  } catch (const std::exception& x) {
    throw RuntimeFailure(label + ": " + x.what());
  }
}

}  // namespace

void refuse_symlinked_run_folder(const std::filesystem::path& dir) {
  if (std::error_code ec; !dir.empty() && std::filesystem::is_symlink(dir, ec))
    throw RuntimeFailure(dir.string() + ": is a symlink, not a run folder of its own (not written through)");
}

int default_jobs() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

bool job_finished(const BatchJob& job) {
  if (job.dir.empty() || !run_folder_finished(job.dir, config_hash(job.config))) return false;
  for (const auto& [name, content] : job.extra_files)
    if (!std::filesystem::exists(job.dir / name)) return false;
  return true;
}

BatchOutcome run_batch(const std::vector<BatchJob>& jobs, const BatchOptions& options) {
  const auto start = WallClock::now();
  BatchOutcome outcome;
  outcome.total = static_cast<int>(jobs.size());

  std::mutex mutex;  // guards ended, outcome's counters, first_error
  std::condition_variable wake;
  std::deque<Ended> ended;
  std::exception_ptr first_error;
  std::string first_error_label;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> abort_runs{false};  // the runs poll it: an interrupt or an error abandons them
  auto interrupted = [&] { return options.interrupt && options.interrupt->load(std::memory_order_relaxed); };
  auto hand_out = [&](Ended e) {
    std::lock_guard lock(mutex);
    ended.push_back(std::move(e));
    wake.notify_one();
  };

  // A run folder that is a symlink would have another folder's files replaced (or reused):
  // refused before anything runs.
  for (const BatchJob& job : jobs) refuse_symlinked_run_folder(job.dir);
  // A finished folder found now is reused without starting a worker for it.
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (options.reuse && job_finished(jobs[i])) {
      ++outcome.reused;
      hand_out({i, std::nullopt, ""});
    } else {
      todo.push_back(i);
    }
  }
  int workers_done = 0;
  auto worker = [&] {
    while (!abort_runs && !interrupted()) {
      const std::size_t k = next.fetch_add(1);
      if (k >= todo.size()) break;
      const std::size_t i = todo[k];
      const BatchJob& job = jobs[i];
      try {
        // Held while the job runs: another process sharing the folder waits, then finds it done.
        std::optional<FolderLock> folder_lock;
        if (!job.dir.empty()) folder_lock.emplace(job.dir, [&] { return abort_runs || interrupted(); });
        if (abort_runs || interrupted()) break;
        if (options.reuse && job_finished(job)) {  // finished meanwhile by another process sharing it
          { std::lock_guard lock(mutex); ++outcome.reused; }
          hand_out({i, std::nullopt, ""});
          continue;
        }
        if (!job.dir.empty() && !job.replace_other_scene && run_folder_finished(job.dir))
          throw InputError(job.dir.string() + ": another process has just written a run of another scene here (two " +
                           "sweeps of different scenes into one --out?); give each its own --out");
        if (!job.dir.empty()) begin_run_folder(job.dir);
        RunOptions ro;
        ro.progress = false;
        ro.label = job.label;
        ro.interrupt = &abort_runs;
        ro.on_step = job.on_step;
        ro.record_series = job.record_series;
        // output.trajectory_every_steps: the run's trajectory.xyz, streamed into its folder.
        if (!job.dir.empty() && job.config.trajectory_every_steps > 0) ro.trajectory_path = job.dir / "trajectory.xyz";
        RunResult r = run_scene(job.config, ro);
        const bool complete = r.outcome.reason != physics::StopReason::Interrupted;
        if (complete && !job.dir.empty()) write_run_folder(job.dir, r, job.extra_files);
        {
          std::lock_guard lock(mutex);
          if (complete) {
            ++outcome.ran;
            outcome.run_wall_s += r.outcome.wall_s;
            outcome.run_cpu_s += r.outcome.cpu_s;
            if (r.outcome.reason == physics::StopReason::Unstable) ++outcome.unstable;
          } else {
            ++outcome.abandoned;
          }
        }
        hand_out({i, std::move(r), ""});
      } catch (const std::exception& e) {
        if (!options.stop_on_error) {
          { std::lock_guard lock(mutex); ++outcome.failed; }
          hand_out({i, std::nullopt, e.what()});
          continue;
        }
        std::lock_guard lock(mutex);
        if (!first_error) first_error = std::current_exception(), first_error_label = job.label;
        abort_runs = true;
        break;
      }
    }
    std::lock_guard lock(mutex);
    ++workers_done;
    wake.notify_one();
  };

  outcome.workers = std::clamp(options.jobs, 1, static_cast<int>(std::max<std::size_t>(todo.size(), 1)));
  std::vector<std::thread> threads;
  if (!todo.empty())
    for (int j = 0; j < outcome.workers; ++j) threads.emplace_back(worker);
  const int n_threads = static_cast<int>(threads.size());

  // The calling thread hands out what ended, forwards an interrupt to the runs and draws
  // the progress line, until every worker has stopped and nothing is left to hand out.
  Progress progress(options.progress_label, "runs", !options.progress_label.empty());
  try {
    for (;;) {
      std::unique_lock lock(mutex);
      wake.wait_for(lock, std::chrono::milliseconds(100), [&] { return !ended.empty() || workers_done == n_threads; });
      if (interrupted()) abort_runs = true;
      std::deque<Ended> batch;
      batch.swap(ended);
      const bool all_stopped = workers_done == n_threads;
      const int ran = outcome.ran, reused = outcome.reused;
      lock.unlock();
      for (Ended& e : batch)
        if (options.on_done) options.on_done(e.job, e.result ? &*e.result : nullptr, e.error);
      if (all_stopped && batch.empty()) break;
      const double minutes = seconds_since(start) / 60.0;
      char detail[160];
      std::snprintf(detail, sizeof detail, "%.1f runs/min, %d jobs, %d already done of %d",
                    minutes > 0 ? ran / minutes : 0.0, outcome.workers, reused, outcome.total);
      progress.set_not_timed(reused);
      progress.update(ran + reused, outcome.total, detail);
    }
  } catch (...) {  // on_done threw: stop the workers before the exception leaves
    abort_runs = true;
    for (auto& t : threads) t.join();
    throw;
  }
  for (auto& t : threads) t.join();
  outcome.interrupted = interrupted();
  outcome.wall_s = seconds_since(start);
  char buf[200];
  std::snprintf(buf, sizeof buf, "%d runs done, %d already done, %d abandoned%s", outcome.ran, outcome.reused,
                outcome.abandoned, outcome.interrupted ? " (interrupted)" : "");
  progress.finish(buf);
  if (first_error) rethrow_labelled(first_error, first_error_label);
  return outcome;
}

}  // namespace mg::run
