// Inputs that are not regular files: a FIFO where a file is expected is refused at once (it
// is opened non-blocking, never waited on), a device such as /dev/zero is refused rather than
// read until memory runs out, and a file above its cap is refused by its size.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "core/clock.hpp"
#include "core/error.hpp"
#include "core/text_file.hpp"
#include "hardening_support.hpp"
#include "render/font_atlas.hpp"
#include "render/image/image.hpp"

namespace mg::hardening {
namespace {

// Seconds `f` took: a FIFO with no writer would block open() or read() forever.
template <class F>
double seconds_of(F&& f) {
  const auto t0 = WallClock::now();
  f();
  return seconds_since(t0);
}

TEST(HardeningFifo, FifoAsAnInputFileIsRefusedInOneLineWithoutWaiting) {
  const fs::path dir = fresh_dir("fifo");
  const fs::path fifo = dir / "config.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const double s = seconds_of([&] {
    try {
      read_text_file(fifo, "config file", kMaxTomlBytes);
      ADD_FAILURE() << "a FIFO was read";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), fifo.string() + ": not a regular file (a config file must be one)");
    }
  });
  EXPECT_LT(s, 5.0);
  std::string problem;
  EXPECT_FALSE(read_whole_file(fifo, kMaxRunRecordBytes, &problem));
  EXPECT_EQ(problem, "not a regular file");
  // A golden PNG and a font are read the same way.
  EXPECT_THROW(render::read_png(fifo), InputError);
  EXPECT_THROW(render::read_font_file(fifo), RuntimeFailure);
  fs::remove_all(dir);
}

TEST(HardeningFifo, DeviceIsRefusedNotReadUntilMemoryRunsOut) {
  std::string problem;
  EXPECT_FALSE(read_whole_file("/dev/zero", kMaxRunFileBytes, &problem));
  EXPECT_EQ(problem, "not a regular file");
  EXPECT_THROW(read_text_file("/dev/zero", "state file", kMaxRunFileBytes), InputError);
}

TEST(HardeningFifo, RunFolderFileAboveItsCapIsRefusedAndAMissingOneSaysMissing) {
  const fs::path dir = fresh_dir("cap");
  std::ofstream(dir / "summary.json") << std::string(2000, ' ');
  std::string problem;
  EXPECT_FALSE(read_whole_file(dir / "summary.json", 1000, &problem));
  EXPECT_EQ(problem, "larger than 1000 bytes");
  EXPECT_EQ(read_whole_file(dir / "summary.json", 2000).value().size(), 2000u);
  EXPECT_FALSE(read_whole_file(dir / "absent.json", 1000, &problem));
  EXPECT_EQ(problem, "missing");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mg::hardening
