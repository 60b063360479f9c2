// Atomic outputs of `magrains movie`: killed with SIGKILL at pseudo-random moments (mg::Rng,
// fixed seed) over the length of an uninterrupted run, the folder holds under the real names
// only a complete movie (it decodes to as many frames as the uninterrupted movie) and a
// complete poster PNG (it reads back at its size), and otherwise only hidden temporaries.

#include <gtest/gtest.h>
#include <signal.h>
#include <time.h>

#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "core/clock.hpp"
#include "core/rng.hpp"
#include "hardening_support.hpp"
#include "render/image/image.hpp"
#include "video/mp4_decoder.hpp"

namespace fs = std::filesystem;
using namespace mg::hardening;

namespace {
constexpr int kKills = 8;

// 20 grains for 8 simulated seconds at 30 fps, 64x48 pixels: about 250 frames.
std::vector<std::string> movie_args(const fs::path& dir) {
  return {"movie", "--set", "scene.n_grains=20", "--set", "stop.t_max_s=8", "--set", "propulsion.t_off_s=8",
          "--size", "64x48", "--out", (dir / "m.mp4").string(), "--poster", (dir / "p.png").string()};
}

void sleep_s(double s) {
  timespec ts{static_cast<time_t>(s), static_cast<long>((s - static_cast<double>(static_cast<time_t>(s))) * 1e9)};
  while (::nanosleep(&ts, &ts) != 0 && errno == EINTR) {
  }
}
}  // namespace

TEST(HardeningAtomic, MovieKilledAtRandomMomentsLeavesOnlyCompleteMovieAndPosterOrHiddenTemporaries) {
  const fs::path root = fresh_dir("kill_movie");
  const fs::path full = root / "full";
  fs::create_directories(full);
  const auto t0 = mg::WallClock::now();
  const Outcome o = run_magrains(movie_args(full));
  const double run_s = mg::seconds_since(t0);
  ASSERT_EQ(o.status, 0) << o.err;
  const int frames = mg::video::probe_mp4(full / "m.mp4").frame_count;
  ASSERT_GT(frames, 100);

  static const std::regex tmp(R"(\.(m\.mp4|p\.png)\.tmp\.[0-9a-z]{10})");
  mg::Rng rng(8);
  int killed = 0, complete = 0, temporaries = 0;
  int k = 0;
  for (; another_kill(k, killed, kKills); ++k) {
    const fs::path dir = root / ("k" + std::to_string(k));
    fs::create_directories(dir);
    const double delay_s = rng.uniform(0.0, 1.1 * run_s);
    mg::ChildProcess child(magrains_command(movie_args(dir)));
    sleep_s(delay_s);
    child.send_signal(SIGKILL);
    killed += outcome_of(child.wait()).status == -1;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (std::regex_match(name, tmp)) {
        ++temporaries;
      } else if (name == "m.mp4") {
        ++complete;
        EXPECT_EQ(mg::video::probe_mp4(e.path()).frame_count, frames) << "kill " << k << " after " << delay_s << " s";
      } else if (name == "p.png") {
        ++complete;
        const mg::render::Image img = mg::render::read_png(e.path());
        EXPECT_EQ(img.width, 64);
        EXPECT_EQ(img.height, 48);
      } else {
        ADD_FAILURE() << "unexpected file " << e.path();
      }
    }
  }
  std::printf("movie kills: %d killed of %d; %d complete files checked, %d temporaries left (run %.2f s)\n", killed,
              k, complete, temporaries, run_s);
  EXPECT_GE(killed, kKills / 2);
  fs::remove_all(root);
}
