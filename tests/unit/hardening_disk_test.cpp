// A full disk or an unwritable output folder: one clear line ("magrains: cannot ... PATH:
// REASON"), exit status 1, and no file under its real name that is incomplete.
// Root ignores permission bits, so the read-only folder is a read-only tmpfs mount and the
// full disk a 64 KiB tmpfs; both tests skip, saying why, where mounting is not permitted.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hardening_support.hpp"

namespace fs = std::filesystem;
using namespace mg::hardening;

namespace {
// About 0.3 s of simulated time; 200 grains make final.xyz ~37 KB and summary.json ~71 KB.
std::vector<std::string> short_run(const fs::path& out, int n_grains) {
  return {"run", "--set", "scene.n_grains=" + std::to_string(n_grains), "--set", "stop.t_max_s=0.3",
          "--set", "propulsion.t_off_s=0.2", "--out", out.string()};
}

// Every entry of `dir` is a complete run file; temporary files are counted in `temporaries`.
void expect_only_complete_files(const fs::path& dir, int& temporaries) {
  temporaries = 0;
  if (!fs::exists(dir)) return;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (is_temporary_name(name)) {
      ++temporaries;
      continue;
    }
    EXPECT_EQ(incomplete_reason(e.path()), "") << e.path();
  }
}
}  // namespace

// A read-only folder: the run refuses with "Read-only file system" (or "Permission denied"
// for a non-root user on a 0555 folder) naming the path, exit 1, and writes nothing.
TEST(HardeningDisk, ReadOnlyFolderGivesOneLineExitOneAndNoFile) {
  const fs::path ro = fresh_dir("readonly");
  std::unique_ptr<TmpfsMount> mount;
  if (::geteuid() == 0) {
    mount = std::make_unique<TmpfsMount>(ro, "size=64k", MS_RDONLY);
    if (!mount->ok()) GTEST_SKIP() << "root ignores permissions and a read-only mount failed: " << mount->error;
  } else {
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                            fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  }
  for (const fs::path& out : {ro, ro / "sub"}) {
    const Outcome o = run_magrains(short_run(out, 20));
    EXPECT_EQ(o.status, 1) << o.err;
    EXPECT_EQ(o.last_line.rfind("magrains: cannot ", 0), 0u) << o.last_line;
    EXPECT_NE(o.last_line.find(out.string()), std::string::npos) << o.last_line;
    const bool reason = o.last_line.find("Read-only file system") != std::string::npos ||
                        o.last_line.find("Permission denied") != std::string::npos;
    EXPECT_TRUE(reason) << o.last_line;
  }
  EXPECT_TRUE(fs::is_empty(ro));
  mount.reset();
  fs::permissions(ro, fs::perms::owner_all);
  fs::remove_all(ro);
}

// A full disk (64 KiB tmpfs): config.toml and final.xyz fit, summary.json does not. The
// tool says "No space left on device" naming summary.json, exits 1, and leaves the files it
// finished complete, the one it could not finish absent, and no temporary file.
TEST(HardeningDisk, FullDiskGivesOneLineExitOneAndNoHalfWrittenFile) {
  const fs::path dir = fresh_dir("fulldisk");
  TmpfsMount mount(dir, "size=64k");
  if (!mount.ok()) GTEST_SKIP() << "cannot make a small disk: " << mount.error;
  const fs::path out = dir / "run";
  const Outcome o = run_magrains(short_run(out, 200));
  EXPECT_EQ(o.status, 1) << o.err;
  EXPECT_EQ(o.last_line, "magrains: cannot write " + (out / "summary.json").string() + ": No space left on device");
  int temporaries = -1;
  expect_only_complete_files(out, temporaries);
  EXPECT_EQ(temporaries, 0);
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

// The same with a trajectory: the stream fills the disk while the scene runs.
TEST(HardeningDisk, FullDiskDuringTrajectoryNamesReasonAndLeavesNoTemporary) {
  const fs::path dir = fresh_dir("fulltraj");
  TmpfsMount mount(dir, "size=64k");
  if (!mount.ok()) GTEST_SKIP() << "cannot make a small disk: " << mount.error;
  const fs::path out = dir / "run";
  std::vector<std::string> args = short_run(out, 200);
  args.insert(args.end(), {"--set", "output.trajectory_every_steps=10"});
  const Outcome o = run_magrains(args);
  EXPECT_EQ(o.status, 1) << o.err;
  EXPECT_EQ(o.last_line, "magrains: cannot write " + (out / "trajectory.xyz").string() + ": No space left on device");
  int temporaries = -1;
  expect_only_complete_files(out, temporaries);
  EXPECT_EQ(temporaries, 0);
}

// --out below a regular file, or naming one: "Not a directory" / "in the way", exit 1.
TEST(HardeningDisk, OutPathThroughOrOntoARegularFileGivesOneLineExitOne) {
  const fs::path dir = fresh_dir("notdir");
  const fs::path file = dir / "plain.txt";
  mg::write_file_atomically(file, "not a folder\n");
  for (const fs::path& out : {file / "run", file}) {
    const Outcome o = run_magrains(short_run(out, 20));
    EXPECT_EQ(o.status, 1) << o.err;
    EXPECT_EQ(o.last_line.rfind("magrains: cannot create folder " + out.string() + ": ", 0), 0u) << o.last_line;
  }
  EXPECT_EQ(slurp(file), "not a folder\n");
  fs::remove_all(dir);
}
