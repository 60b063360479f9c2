// core/atomic_file's streaming form (TemporaryFile): written piece by piece or by another
// opener of its path, it appears under the target's name only on commit(), whole; dropped
// without a commit, it leaves nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace mg {
namespace {
namespace fs = std::filesystem;

fs::path fresh_dir() {
  const fs::path d = fs::temp_directory_path() / ("mg_atomic_file_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int entries(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFile, StreamedPiecesAppearUnderTheNameOnlyOnCommit) {
  const fs::path dir = fresh_dir(), target = dir / "t.xyz";
  {
    TemporaryFile f(target);
    EXPECT_EQ(f.path().parent_path(), dir);
    EXPECT_EQ(f.path().filename().string().rfind(".t.xyz.tmp.", 0), 0u) << f.path();
    f.write("first ");
    f.write("second\n");
    EXPECT_FALSE(fs::exists(target));
    f.commit();
    EXPECT_THROW(f.commit(), RuntimeFailure) << "committed once";
  }
  EXPECT_EQ(slurp(target), "first second\n");
  EXPECT_EQ(entries(dir), 1) << "no temporary left";
  fs::remove_all(dir);
}

TEST(AtomicFile, AFileWrittenByAnotherOpenerOfItsPathIsCommittedToo) {
  const fs::path dir = fresh_dir(), target = dir / "m.mp4";
  TemporaryFile f(target);
  f.close();  // a library opens the path itself
  std::ofstream(f.path(), std::ios::binary) << "by name";
  f.commit();
  EXPECT_EQ(slurp(target), "by name");
  EXPECT_EQ(entries(dir), 1);
  fs::remove_all(dir);
}

TEST(AtomicFile, WithoutACommitNothingIsLeftAndTheTargetKeepsItsContent) {
  const fs::path dir = fresh_dir(), target = dir / "a.png";
  std::ofstream(target) << "old";
  {
    TemporaryFile f(target);
    f.write("half a picture");
  }  // an exception on the way out, say
  EXPECT_EQ(slurp(target), "old");
  EXPECT_EQ(entries(dir), 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mg
