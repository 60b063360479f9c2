#include "sweep/sweep_runner.hpp"

#include <chrono>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

#include "core/atomic_file.hpp"
#include "core/progress.hpp"
#include "run/run_scene.hpp"
#include "sweep/run_record.hpp"

namespace mg::sweep {

SweepOutcome run_sweep(const std::vector<SweepPoint>& points, const std::filesystem::path& out_dir,
                       const SweepOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  SweepOutcome outcome;
  outcome.total = static_cast<int>(points.size());
  ensure_directory(out_dir);

  std::vector<const SweepPoint*> todo;
  for (const auto& p : points) {
    if (run_finished(out_dir / p.name, p.hash)) ++outcome.skipped;
    else todo.push_back(&p);
  }

  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};  // an error in one worker stops the others
  std::mutex mutex;               // guards outcome, the callback and first_error
  std::exception_ptr first_error;
  int skipped_late = 0;           // found finished when its turn came
  auto stopping = [&] {
    return stop.load() || (options.interrupt && options.interrupt->load(std::memory_order_relaxed));
  };
  // The runs themselves poll this flag: an interrupt or an error abandons them.
  std::atomic<bool> abort_runs{false};

  auto worker = [&] {
    while (!stopping()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= todo.size()) return;
      const SweepPoint& p = *todo[i];
      const auto dir = out_dir / p.name;
      try {
        if (run_finished(dir, p.hash)) {  // finished meanwhile by another sweep sharing the folder
          std::lock_guard lock(mutex);
          ++outcome.skipped;
          ++skipped_late;
          continue;
        }
        ensure_directory(dir);
        clear_run_markers(dir);
        run::RunOptions ro;
        ro.progress = false;
        ro.label = p.name;
        ro.interrupt = &abort_runs;
        const run::RunResult r = run::run_scene(p.config, ro);
        if (r.outcome.reason == physics::StopReason::Interrupted) {
          std::lock_guard lock(mutex);
          ++outcome.abandoned;
          continue;
        }
        run::write_run_folder(dir, r);
        write_file_atomically(dir / kPointFile, point_json(p));
        write_file_atomically(dir / kHashFile, p.hash + "\n");  // last: marks the run finished
        std::lock_guard lock(mutex);
        ++outcome.ran;
        outcome.run_wall_s += r.outcome.wall_s;
        outcome.run_cpu_s += r.outcome.cpu_s;
        if (r.outcome.reason == physics::StopReason::Unstable) ++outcome.unstable;
        if (options.on_run_done) options.on_run_done(p);
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!first_error) first_error = std::current_exception();
        stop = true;
        abort_runs = true;
        return;
      }
    }
  };

  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(std::max<std::size_t>(todo.size(), 1))));
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);

  Progress progress("sweep", "runs", options.progress);
  auto detail = [&] {
    const double minutes = std::chrono::duration<double>(Clock::now() - start).count() / 60.0;
    char buf[160];
    std::lock_guard lock(mutex);
    std::snprintf(buf, sizeof buf, "%.1f runs/min, %d jobs, %d already done of %d", minutes > 0 ? outcome.ran / minutes : 0.0,
                  jobs, outcome.skipped, outcome.total);
    return std::string(buf);
  };
  // The main thread watches: it forwards an interrupt to the runs and draws the progress line.
  while (true) {
    if (stopping()) {
      abort_runs = true;  // abandon the running runs; their folders stay unfinished
      break;
    }
    int ran;
    bool all_done;
    {
      std::lock_guard lock(mutex);
      ran = outcome.ran;
      all_done = static_cast<std::size_t>(outcome.ran + outcome.abandoned + skipped_late) >= todo.size();
    }
    if (all_done) break;
    progress.update(ran, static_cast<double>(todo.size()), detail());
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  for (auto& t : threads) t.join();
  outcome.interrupted = options.interrupt && options.interrupt->load();
  outcome.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  char buf[200];
  std::snprintf(buf, sizeof buf, "%d runs done, %d already done, %d abandoned%s", outcome.ran, outcome.skipped,
                outcome.abandoned, outcome.interrupted ? " (interrupted)" : "");
  progress.finish(buf);
  if (first_error) std::rethrow_exception(first_error);
  return outcome;
}

}  // namespace mg::sweep
