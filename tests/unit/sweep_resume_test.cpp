#include <gtest/gtest.h>

#include <atomic>
#include <map>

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

// Resume law: a sweep interrupted after a few runs and run again ends with every run
// finished exactly once (no run done twice, none skipped), with 2 worker threads.
TEST(SweepResume, InterruptedSweepRerunDoesEveryRunExactlyOnce) {
  const fs::path out = test::fresh_dir("sweep-resume");
  const auto pts = tiny_points();
  std::map<std::string, int> done_count;
  std::atomic<bool> stop{false};
  bool armed = true;  // the "Ctrl-C" comes in the first call only
  SweepOptions opt;
  opt.jobs = 2;
  opt.progress = false;
  opt.interrupt = &stop;
  opt.on_run_done = [&](const SweepPoint& p) {
    ++done_count[p.name];
    if (armed && done_count.size() >= 4) stop = true;  // "Ctrl-C" after 4 runs
  };
  const SweepOutcome first = run_sweep(pts, out, opt);
  EXPECT_TRUE(first.interrupted);
  EXPECT_GE(first.ran, 4);
  EXPECT_LT(first.ran, 12);
  int finished = 0;
  for (const auto& p : pts) finished += run_finished(out / p.name, p.hash);
  EXPECT_EQ(finished, first.ran);  // nothing half-done counts as finished

  stop = false;
  armed = false;
  const SweepOutcome second = run_sweep(pts, out, opt);
  EXPECT_FALSE(second.interrupted);
  EXPECT_EQ(second.skipped, first.ran);
  EXPECT_EQ(first.ran + second.ran, 12);
  EXPECT_EQ(done_count.size(), 12u);
  for (const auto& [name, n] : done_count) EXPECT_EQ(n, 1) << name << " done " << n << " times";
  for (const auto& p : pts) EXPECT_TRUE(run_finished(out / p.name, p.hash)) << p.name;

  // A third call finds everything done.
  const SweepOutcome third = run_sweep(pts, out, opt);
  EXPECT_EQ(third.ran, 0);
  EXPECT_EQ(third.skipped, 12);
  fs::remove_all(out);
}

// A run whose resolved config changed (a base key edited: same folder name, new hash) is
// redone, never reused; a folder missing its summary.json (killed mid-write) is redone.
TEST(SweepResume, ChangedConfigAndUnfinishedFolderAreRedone) {
  const fs::path out = test::fresh_dir("sweep-redo");
  SweepOptions opt;
  opt.jobs = 2;
  opt.progress = false;
  const auto pts = tiny_points();
  ASSERT_EQ(run_sweep(pts, out, opt).ran, 12);

  fs::remove(out / pts[3].name / "summary.json");  // as if killed before summary.json
  const SweepOutcome again = run_sweep(pts, out, opt);
  EXPECT_EQ(again.ran, 1);
  EXPECT_EQ(again.skipped, 11);

  const auto changed = tiny_points("[stop]\nmin_time_s = 0.06\n");
  ASSERT_EQ(changed[0].name, pts[0].name);
  ASSERT_NE(changed[0].hash, pts[0].hash);
  const SweepOutcome redo = run_sweep(changed, out, opt);
  EXPECT_EQ(redo.ran, 12);
  EXPECT_EQ(redo.skipped, 0);
  const auto rec = read_run_record(out / changed[0].name);
  ASSERT_TRUE(rec.has_value());
  EXPECT_EQ(rec->hash, changed[0].hash);
  EXPECT_GE(rec->simulated_time_s, 0.06);
  fs::remove_all(out);
}

}  // namespace
