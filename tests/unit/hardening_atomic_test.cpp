// Atomic outputs: a `magrains run` killed with SIGKILL at any moment leaves, under each real
// name, either nothing or a complete file (config.toml and trajectory.xyz parse, final.xyz
// reads with read_xyz_file, summary.json is JSON with the run's figures, series.csv is a
// series table with rows), and otherwise only
// hidden temporary files ".NAME.tmp.XXXXXXXXXX". The kill moments are pseudo-random (mg::Rng, fixed
// seed) over the whole length of an uninterrupted run, measured first, so they fall in the
// simulation, the trajectory stream and the final writes. Runs alternate between a fresh folder
// and one holding a finished run, where a rename must replace a complete file by a complete file.

#include <gtest/gtest.h>
#include <signal.h>
#include <time.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/clock.hpp"
#include "core/rng.hpp"
#include "hardening_support.hpp"

namespace fs = std::filesystem;
using namespace mg::hardening;

namespace {
constexpr int kKills = 16;

// 100 grains in a 20 d arena for 1 s, a trajectory frame every 20 steps (~1.3 MB).
std::vector<std::string> run_args(const fs::path& out) {
  return {"run", "--set", "scene.n_grains=100", "--set", "scene.arena_diameter_d=20.0", "--set",
          "propulsion.t_off_s=0.5", "--set", "stop.t_max_s=0.8", "--set", "output.trajectory_every_steps=20",
          "--out", out.string()};
}

void sleep_s(double s) {
  timespec ts{static_cast<time_t>(s), static_cast<long>((s - static_cast<double>(static_cast<time_t>(s))) * 1e9)};
  while (::nanosleep(&ts, &ts) != 0 && errno == EINTR) {
  }
}
}  // namespace

TEST(HardeningAtomic, RunKilledAtRandomMomentsLeavesOnlyCompleteFilesOrHiddenTemporaries) {
  const fs::path root = fresh_dir("kill");

  // The length of an uninterrupted run sets the range of kill moments.
  const fs::path finished = root / "finished";
  const auto t0 = mg::WallClock::now();
  const Outcome full = run_magrains(run_args(finished));
  const double run_s = mg::seconds_since(t0);
  ASSERT_EQ(full.status, 0) << full.err;
  for (const auto& name : run_file_names()) ASSERT_EQ(incomplete_reason(finished / name), "") << name;

  mg::Rng rng(20261212);
  int killed = 0, finished_anyway = 0, temporaries = 0, complete_files = 0;
  for (int k = 0; another_kill(k, killed, kKills); ++k) {
    const fs::path out = k % 2 == 0 ? root / ("fresh" + std::to_string(k)) : finished;
    const double delay_s = rng.uniform(0.0, 1.1 * run_s);
    mg::ChildProcess child(magrains_command(run_args(out)));
    sleep_s(delay_s);
    const bool sent = child.send_signal(SIGKILL);
    const Outcome o = outcome_of(child.wait());
    (o.status == -1 && sent ? killed : finished_anyway)++;
    if (!fs::exists(out)) continue;
    for (const auto& e : fs::directory_iterator(out)) {
      const std::string name = e.path().filename().string();
      if (is_temporary_name(name)) {
        ++temporaries;
        continue;
      }
      ++complete_files;
      EXPECT_EQ(incomplete_reason(e.path()), "") << "kill " << k << " after " << delay_s << " s: " << e.path();
    }
  }
  std::printf("kills: %d killed, %d finished first; %d complete files checked, %d temporaries left (run %.2f s)\n",
              killed, finished_anyway, complete_files, temporaries, run_s);
  // The kill moments span the run: most land before its end.
  EXPECT_GE(killed, kKills / 2);
  fs::remove_all(root);
}
