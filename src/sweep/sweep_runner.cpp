#include "sweep/sweep_runner.hpp"

#include <algorithm>

#include "core/atomic_file.hpp"
#include "run/batch.hpp"
#include "run/run_folder.hpp"
#include "sweep/run_record.hpp"

namespace mg::sweep {

run::BatchJob sweep_job(const SweepPoint& p, const std::filesystem::path& out_dir) {
  return {p.config, p.name, out_dir / p.name, {{kPointFile, point_json(p)}, {kHashFile, p.hash + "\n"}}, {},
          /*record_series=*/true};
}

std::vector<const SweepPoint*> points_of_other_scenes(const std::vector<SweepPoint>& points,
                                                      const std::filesystem::path& out_dir) {
  std::vector<const SweepPoint*> other;
  for (const SweepPoint& p : points)
    if (run::run_folder_finished(out_dir / p.name) && !run_finished(out_dir / p.name, p.hash)) other.push_back(&p);
  return other;
}

SweepOutcome run_sweep(const std::vector<SweepPoint>& points, const std::filesystem::path& out_dir,
                       const SweepOptions& options) {
  ensure_directory(out_dir);
  std::vector<run::BatchJob> jobs;
  jobs.reserve(points.size());
  // A finished run of another scene is redone only where it was found now (and warned of,
  // cmd_sweep.cpp); one written meanwhile by another process is refused, not replaced.
  const auto other = points_of_other_scenes(points, out_dir);
  for (const SweepPoint& p : points) {
    jobs.push_back(sweep_job(p, out_dir));
    jobs.back().replace_other_scene = std::find(other.begin(), other.end(), &p) != other.end();
  }
  run::BatchOptions bo;
  bo.jobs = options.jobs;
  bo.interrupt = options.interrupt;
  bo.progress_label = options.progress ? "sweep" : "";
  bo.on_done = [&](std::size_t i, const run::RunResult* r, const std::string&) {
    if (r && r->outcome.reason != physics::StopReason::Interrupted && options.on_run_done) options.on_run_done(points[i]);
  };
  const run::BatchOutcome b = run::run_batch(jobs, bo);
  SweepOutcome o;
  o.total = b.total;
  o.skipped = b.reused;
  o.ran = b.ran;
  o.abandoned = b.abandoned;
  o.unstable = b.unstable;
  o.interrupted = b.interrupted;
  o.wall_s = b.wall_s;
  o.run_wall_s = b.run_wall_s;
  o.run_cpu_s = b.run_cpu_s;
  return o;
}

}  // namespace mg::sweep
