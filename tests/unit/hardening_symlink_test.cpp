// Writes through planted symlinks: every temporary file is created exclusively under an
// unpredictable name (TemporaryFile), so a symlink planted in the output folder, at the
// target's old temporary name or at the target itself, never has its target written; a set
// of tables is replaced as one.
#include <gtest/gtest.h>
#include <unistd.h>

#include <regex>
#include <set>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "hardening_support.hpp"

namespace mg::hardening {
namespace {

// A victim file outside the output folder, and its content, which no write may change.
struct Victim {
  fs::path path;
  explicit Victim(const fs::path& dir) : path(dir / "victim.txt") { std::ofstream(path) << "precious\n"; }
  bool intact() const { return slurp(path) == "precious\n"; }
};

TEST(HardeningSymlink, TemporaryNamesAreHiddenRandomAndDifferEveryTime) {
  const fs::path dir = fresh_dir("tmpnames");
  std::set<std::string> names;
  for (int i = 0; i < 20; ++i) {
    TemporaryFile t(dir / "results.csv");
    const std::string name = t.path().filename().string();
    EXPECT_TRUE(std::regex_match(name, std::regex(R"(\.results\.csv\.tmp\.[0-9a-z]{10})"))) << name;
    EXPECT_EQ(name.find(std::to_string(::getpid())), std::string::npos) << "the PID makes it predictable: " << name;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), 20u);
  EXPECT_TRUE(fs::is_empty(dir)) << "a discarded temporary file was left";
  fs::remove_all(dir);
}

TEST(HardeningSymlink, SymlinkAtTheOldPredictableNameIsNotWrittenThrough) {
  const fs::path dir = fresh_dir("oldname"), out = dir / "out";
  fs::create_directories(out);
  const Victim victim(dir);
  // The name every writer used before: ".NAME.tmp.PID".
  fs::create_symlink(victim.path, out / (".a.png.tmp." + std::to_string(::getpid())));
  fs::create_symlink(victim.path, out / (".probe.tmp." + std::to_string(::getpid())));
  write_file_atomically(out / "a.png", "new\n");
  check_directory_writable(out);
  EXPECT_TRUE(victim.intact());
  EXPECT_EQ(slurp(out / "a.png"), "new\n");
  fs::remove_all(dir);
}

TEST(HardeningSymlink, SymlinkAtTheTargetIsReplacedByTheFileNotFollowed) {
  const fs::path dir = fresh_dir("target");
  const Victim victim(dir);
  fs::create_symlink(victim.path, dir / "report.html");
  write_file_atomically(dir / "report.html", "<html>\n");
  EXPECT_TRUE(victim.intact());
  EXPECT_FALSE(fs::is_symlink(dir / "report.html"));
  EXPECT_EQ(slurp(dir / "report.html"), "<html>\n");
  // A writer that opens the temporary path itself (Cairo, gnuplot, libavformat) gets one
  // created exclusively: a regular, empty file of this process.
  produce_file_atomically(dir / "figure.pdf", [](const fs::path& tmp) {
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(tmp)));
    EXPECT_EQ(fs::file_size(tmp), 0u);
    std::ofstream(tmp) << "%PDF\n";
  });
  EXPECT_EQ(slurp(dir / "figure.pdf"), "%PDF\n");
  fs::remove_all(dir);
}

TEST(HardeningSymlink, ProbeOfAWritableFolderLeavesNothingAndTruncatesNothing) {
  const fs::path dir = fresh_dir("probe");
  const Victim victim(dir);
  for (int i = 0; i < 50; ++i) check_directory_writable(dir);
  EXPECT_TRUE(victim.intact());
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1) << "the probe was left";
  fs::remove_all(dir);
}

TEST(HardeningSymlink, SetOfTablesWhoseLastCannotBeWrittenLeavesEveryOldOne) {
  const fs::path dir = fresh_dir("tableset");
  std::ofstream(dir / "results.csv") << "old results\n";
  std::ofstream(dir / "aggregate.csv") << "old aggregate\n";
  // The last of the set fails while being written (its folder is missing): nothing changes.
  EXPECT_THROW(write_files_atomically({{dir / "results.csv", "new results\n"},
                                       {dir / "aggregate.csv", "new aggregate\n"},
                                       {dir / "missing" / "series_aggregate.csv", "new series\n"}}),
               RuntimeFailure);
  EXPECT_EQ(slurp(dir / "results.csv"), "old results\n");
  EXPECT_EQ(slurp(dir / "aggregate.csv"), "old aggregate\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2) << "a temporary file was left";
  write_files_atomically({{dir / "results.csv", "new results\n"}, {dir / "aggregate.csv", "new aggregate\n"}});
  EXPECT_EQ(slurp(dir / "results.csv"), "new results\n");
  EXPECT_EQ(slurp(dir / "aggregate.csv"), "new aggregate\n");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mg::hardening
