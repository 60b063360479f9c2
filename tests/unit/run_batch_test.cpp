// The batch runner (run/batch.hpp): finished run folders are reused by one content test (a
// complete manifest for the job's exact config), anything less is redone; the first error
// stops the batch and names the job; without stop_on_error each error is handed out.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "io/xyz.hpp"
#include "run/batch.hpp"
#include "run/run_folder.hpp"
#include "core/error.hpp"
#include "scene/config.hpp"
#include "sweep_support.hpp"

namespace {
using namespace mg;
namespace fs = std::filesystem;

run::BatchJob small_job(const fs::path& dir, std::uint64_t seed) {
  run::BatchJob j;
  j.config = default_config({"scene.n_grains=20", "stop.t_max_s=0.2", "propulsion.t_off_s=0.1"});
  j.config.seed = seed;
  j.label = "seed" + std::to_string(seed);
  j.dir = dir;
  j.extra_files = {{"note.txt", "seed " + std::to_string(seed) + "\n"}};
  return j;
}

TEST(RunBatch, ReusesOnlyCompleteFoldersOfTheSameConfig) {
  const fs::path out = sweep::test::fresh_dir("run-batch-reuse");
  std::vector<run::BatchJob> jobs;
  for (std::uint64_t s = 1; s <= 4; ++s) {
    fs::path dir = out / "r";
    dir += std::to_string(s);  // r1 .. r4
    jobs.push_back(small_job(dir, s));
  }
  run::BatchOptions o;
  o.jobs = 2;
  const run::BatchOutcome first = run::run_batch(jobs, o);
  EXPECT_EQ(first.ran, 4);
  for (const auto& j : jobs) EXPECT_TRUE(run::job_finished(j)) << j.label;

  // Damage three folders: a truncated summary, a final.xyz of another run, a missing extra file.
  const std::string summary = sweep::test::read_text(out / "r1" / "summary.json");
  std::ofstream(out / "r1" / "summary.json") << summary.substr(0, summary.size() / 2);
  std::ofstream(out / "r2" / "final.xyz", std::ios::app) << "\n";
  fs::remove(out / "r3" / "note.txt");
  // And ask r4's folder for another config: it is not reused either.
  jobs[3].config.seed = 99;

  std::set<std::size_t> redone;
  o.on_done = [&](std::size_t i, const run::RunResult* r, const std::string&) {
    if (r) redone.insert(i);
  };
  const run::BatchOutcome second = run::run_batch(jobs, o);
  EXPECT_EQ(second.reused, 0);
  EXPECT_EQ(second.ran, 4);
  EXPECT_EQ(redone, (std::set<std::size_t>{0, 1, 2, 3}));
  for (const auto& j : jobs) EXPECT_TRUE(run::job_finished(j)) << j.label;
  const run::BatchOutcome third = run::run_batch(jobs, o);
  EXPECT_EQ(third.reused, 4);
  EXPECT_EQ(third.ran, 0);
  fs::remove_all(out);
}

TEST(RunBatch, FirstErrorNamesTheJobAndKeepsItsKind) {
  const fs::path out = sweep::test::fresh_dir("run-batch-error");
  std::vector<run::BatchJob> jobs = {small_job(out / "ok", 1), small_job(out / "dense", 2)};
  jobs[1].config.n_grains = 3000;  // cannot be placed in the default arena
  run::BatchOptions o;
  o.jobs = 1;
  try {
    run::run_batch(jobs, o);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("seed2: scene.n_grains: cannot place 3000 grains", 0), 0u) << e.what();
  }
  EXPECT_FALSE(run::run_folder_finished(out / "dense"));

  o.stop_on_error = false;
  std::string error;
  o.on_done = [&](std::size_t i, const run::RunResult*, const std::string& e) {
    if (i == 1) error = e;
  };
  const run::BatchOutcome b = run::run_batch(jobs, o);
  EXPECT_EQ(b.failed, 1);
  EXPECT_EQ(b.reused, 1);
  EXPECT_EQ(error.rfind("scene.n_grains: cannot place 3000 grains", 0), 0u) << error;
  fs::remove_all(out);
}

}  // namespace

// output.trajectory_every_steps reaches every run of a batch (so a sweep's and a panel's):
// each run folder gets trajectory.xyz with one frame every K steps from step 0 (0.2 s at
// dt 1 ms and K = 50: steps 0, 50, ..., 200, 5 frames), its last frame the final state.
TEST(RunBatch, TrajectoryEveryStepsWritesEachRunsTrajectory) {
  const fs::path out = sweep::test::fresh_dir("run-batch-trajectory");
  std::vector<run::BatchJob> jobs;
  for (std::uint64_t s = 1; s <= 2; ++s) {
    run::BatchJob j = small_job(out / ("r" + std::to_string(s)), s);
    j.config.trajectory_every_steps = 50;
    j.config.min_time_s = 0.2;  // no stop at rest before t_max
    jobs.push_back(j);
  }
  run::BatchOptions o;
  o.jobs = 2;
  EXPECT_EQ(run::run_batch(jobs, o).ran, 2);
  for (const auto& j : jobs) {
    const auto frames = io::read_xyz_frames(j.dir / "trajectory.xyz");
    const State final_state = io::read_xyz_file(j.dir / "final.xyz");
    ASSERT_EQ(final_state.step, 200) << j.label;  // stopped at t_max = 0.2 s
    ASSERT_EQ(frames.size(), 5u) << j.label;
    for (std::size_t k = 0; k < frames.size(); ++k) EXPECT_EQ(frames[k].step, static_cast<long long>(50 * k));
    EXPECT_EQ(frames.back().grains.at(3).x_d, final_state.grains.at(3).x_d) << j.label;
    EXPECT_TRUE(run::job_finished(j)) << j.label;
  }
}
