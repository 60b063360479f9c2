// core/child_process: a program started from an argument vector (no shell: a quote or a
// space in an argument is that character), its stdin fed, stdout and stderr captured apart
// or together or sent to a file, its exit status or the signal that ended it.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/child_process.hpp"

namespace mg {
namespace {

ChildCommand sh(const std::string& script) {
  ChildCommand c;
  c.argv = {"/bin/sh", "-c", script};
  return c;
}

TEST(ChildProcess, ArgumentsReachTheProgramAsTheyAreAndTheExitStatusComesBack) {
  ChildCommand c = sh("printf '%s|' \"$@\"; exit 3");
  c.argv.insert(c.argv.end(), {"sh", "a b", "it's", "$HOME", ""});
  const ChildResult r = run_child(c);
  EXPECT_EQ(r.status, 3);
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.out, "a b|it's|$HOME||");
}

TEST(ChildProcess, InputIsFedAndBothStreamsAreCapturedApartOrTogether) {
  // 1 MB each way: more than a pipe holds, so a helper that wrote before reading would hang.
  const std::string big(1 << 20, 'x');
  ChildCommand c = sh("cat; echo oops >&2");
  c.input = big;
  ChildResult r = run_child(c);
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, big);
  EXPECT_EQ(r.err, "oops\n");
  c = sh("echo out; echo err >&2");
  c.err = ChildStream::same_as_out();
  r = run_child(c);
  EXPECT_EQ(r.out, "out\nerr\n");
  EXPECT_EQ(r.err, "");
}

TEST(ChildProcess, AChildThatIgnoresItsInputDoesNotEndThisProcess) {
  ChildCommand c = sh("exit 0");  // stdin closed unread: writing to it raises SIGPIPE here
  c.input = std::string(1 << 20, 'x');
  EXPECT_EQ(run_child(c).status, 0);
}

TEST(ChildProcess, WithoutInputStdinIsEmpty) {
  const ChildResult r = run_child(sh("wc -c"));
  EXPECT_EQ(std::stoi(r.out), 0);
}

TEST(ChildProcess, AStreamGoesToAFileOrNowhere) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("mg_child_process_" + std::to_string(::getpid()) + ".txt");
  ChildCommand c = sh("echo to-file >&2; echo gone");
  c.err = ChildStream::into(file);
  c.out = ChildStream::discard();
  const ChildResult r = run_child(c);
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "");
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "to-file\n");
  std::filesystem::remove(file);
}

TEST(ChildProcess, EnvironmentIsAddedOrReplaced) {
  ChildCommand c = sh("echo \"$MG_CHILD_TEST_VAR:$HOME\"");
  c.env = {{"MG_CHILD_TEST_VAR", "set here"}, {"HOME", "/nowhere"}};
  EXPECT_EQ(run_child(c).out, "set here:/nowhere\n");
}

TEST(ChildProcess, AMissingProgramIsAStartErrorNotAnExitStatus) {
  ChildCommand c;
  c.argv = {"magrains-no-such-program"};
  const ChildResult r = run_child(c);
  EXPECT_EQ(r.start_error, ENOENT);
  EXPECT_EQ(r.status, -1);
}

TEST(ChildProcess, ASignalSentToARunningChildIsWhatEndedIt) {
  ChildProcess child(sh("exec sleep 30"));  // exec: no grandchild holding the captured streams open
  ASSERT_GT(child.pid(), 0);
  EXPECT_TRUE(child.send_signal(SIGKILL));
  const ChildResult r = child.wait();
  EXPECT_EQ(r.status, -1);
  EXPECT_EQ(r.signal, SIGKILL);
  EXPECT_FALSE(child.send_signal(SIGKILL)) << "reaped: no signal goes to a pid that may be reused";
}

}  // namespace
}  // namespace mg
