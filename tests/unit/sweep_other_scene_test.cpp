// Runs of another scene are never taken as this one's: a finished run of another config
// in a point's folder is listed (points_of_other_scenes, warned of), redone only where it was
// found at the start, and refused when it appears meanwhile (another process); a run folder
// is locked while a run is done into it, so a second process waits for it.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "core/clock.hpp"
#include "core/error.hpp"
#include "run/batch.hpp"
#include "run/folder_lock.hpp"
#include "run/run_folder.hpp"
#include "sweep/run_record.hpp"
#include "sweep/sweep_points.hpp"
#include "sweep/sweep_runner.hpp"
#include "sweep/sweep_spec.hpp"
#include "sweep_support.hpp"

namespace {
using namespace mg;
using namespace mg::sweep;
namespace fs = std::filesystem;

using test::tiny_points;

SweepOptions quiet() {
  SweepOptions opt;
  opt.jobs = 2;
  opt.progress = false;
  return opt;
}

TEST(SweepOtherScene, FinishedRunsOfAnotherSceneAreListedAndRedoneWhenFoundAtTheStart) {
  const fs::path out = test::fresh_dir("sweep-other");
  const auto pts = tiny_points();
  const auto other = tiny_points("[stop]\nmin_time_s = 0.06\n");  // same folder names, other hashes
  ASSERT_EQ(run_sweep(pts, out, quiet()).ran, 12);
  EXPECT_TRUE(points_of_other_scenes(pts, out).empty());
  EXPECT_EQ(points_of_other_scenes(other, out).size(), 12u);
  EXPECT_EQ(run_sweep(other, out, quiet()).ran, 12);
  EXPECT_TRUE(points_of_other_scenes(other, out).empty());
  fs::remove_all(out);
}

TEST(SweepOtherScene, RunOfAnotherSceneWrittenMeanwhileIsRefusedNotReplaced) {
  const fs::path out = test::fresh_dir("sweep-meanwhile");
  const auto pts = tiny_points();
  const auto other = tiny_points("[stop]\nmin_time_s = 0.06\n");
  ASSERT_EQ(run_sweep({other[0]}, out, quiet()).ran, 1);  // "the other sweep", done meanwhile
  run::BatchJob job = sweep_job(pts[0], out);
  job.replace_other_scene = false;  // not there when this sweep started
  run::BatchOptions bo;
  try {
    run::run_batch({job}, bo);
    ADD_FAILURE() << "another scene's run was replaced";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find((out / pts[0].name).string() + ": another process has just written a run of another scene"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(run_finished(out / other[0].name, other[0].hash)) << "the other scene's run was touched";
  fs::remove_all(out);
}

TEST(SweepOtherScene, RunFolderThatIsASymlinkIsRefusedBeforeAnythingRuns) {
  const fs::path out = test::fresh_dir("sweep-symlink");
  const auto pts = tiny_points();
  fs::create_directories(out / "elsewhere");
  fs::create_directory_symlink("elsewhere", out / pts[0].name);
  EXPECT_THROW(run_sweep(pts, out, quiet()), RuntimeFailure);
  EXPECT_TRUE(fs::is_empty(out / "elsewhere"));
  EXPECT_FALSE(fs::exists(out / pts[1].name)) << "a run started before the refusal";
  fs::remove_all(out);
}

TEST(SweepOtherScene, LockedRunFolderMakesASecondLockWaitUntilReleased) {
  const fs::path dir = test::fresh_dir("folder-lock") / "run";
  {
    run::FolderLock first(dir, [] { return false; });
    EXPECT_FALSE(first.waited());
    std::atomic<bool> stop{false};
    std::thread giver([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      stop = true;
    });
    const auto t0 = WallClock::now();
    run::FolderLock second(dir, [&] { return stop.load(); });  // gives up when `stop` is set
    const double waited_s = seconds_since(t0);
    giver.join();
    EXPECT_TRUE(second.waited());
    EXPECT_GE(waited_s, 0.25);
  }
  run::FolderLock third(dir, [] { return true; });  // the first is gone: no wait
  EXPECT_FALSE(third.waited());
  fs::remove_all(dir.parent_path());
}

}  // namespace

namespace {

// trajectory.xyz is in the run folder's manifest when the run streamed it; a rerun into the
// folder that streams none removes it, so an earlier run's trajectory is never drawn as this
// one's (render --time refuses one the manifest does not list).
TEST(SweepOtherScene, TrajectoryIsInTheManifestAndAnEarlierRunsIsRemoved) {
  const fs::path dir = test::fresh_dir("trajectory-manifest") / "run";
  const std::vector<std::string> fast = {"--set", "scene.n_grains=12", "--set", "stop.t_max_s=0.2",
                                         "--set", "propulsion.t_off_s=0.1", "--out", dir.string()};
  std::vector<std::string> with_trajectory = {"run", "--set", "output.trajectory_every_steps=20"}, without = {"run"};
  with_trajectory.insert(with_trajectory.end(), fast.begin(), fast.end());
  without.insert(without.end(), fast.begin(), fast.end());
  ASSERT_EQ(test::run_binary(with_trajectory).status, 0);
  ASSERT_TRUE(fs::exists(dir / "trajectory.xyz"));
  EXPECT_NE(test::read_text(dir / "summary.json").find("\"trajectory.xyz\": \""), std::string::npos);
  EXPECT_FALSE(run::unlisted_reason(dir, run::kTrajectoryFile));
  ASSERT_EQ(test::run_binary(without).status, 0);  // no trajectory this time
  EXPECT_FALSE(fs::exists(dir / "trajectory.xyz")) << "the earlier run's trajectory was left beside this run's files";
  test::write_text(dir / "trajectory.xyz", "put there\n");
  const auto why = run::unlisted_reason(dir, run::kTrajectoryFile);
  ASSERT_TRUE(why);
  EXPECT_EQ(why->rfind("trajectory.xyz is not in the manifest of summary.json", 0), 0u) << *why;
  fs::remove_all(dir.parent_path());
}

}  // namespace
