#pragma once
// The one way the tool (and its tests) start another program: an argument vector, never a
// shell (so nothing to quote), optional text on its stdin, each output stream captured,
// discarded, inherited or written to a file, and how it ended: its exit status or the
// signal that killed it.

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mg {

// Where one output stream of a child goes.
struct ChildStream {
  enum class To {
    Capture,    // into ChildResult::out or err
    Discard,    // /dev/null
    Inherit,    // this process's own stream
    File,       // `file`, created or truncated
    SameAsOut,  // stderr only: wherever stdout goes (a shell's 2>&1)
  };
  To to = To::Capture;
  std::filesystem::path file;

  static ChildStream capture() { return {}; }
  static ChildStream discard() { return {To::Discard, {}}; }
  static ChildStream inherit() { return {To::Inherit, {}}; }
  static ChildStream into(std::filesystem::path f) { return {To::File, std::move(f)}; }
  static ChildStream same_as_out() { return {To::SameAsOut, {}}; }
};

struct ChildCommand {
  std::vector<std::string> argv;  // argv[0]: a path, or a program name looked up on PATH
  std::vector<std::pair<std::string, std::string>> env;  // set in its environment (added or replaced)
  std::optional<std::string> input;  // written to its stdin, then closed; none: stdin is /dev/null
  ChildStream out, err;              // both captured unless said otherwise
};

struct ChildResult {
  int status = -1;       // the exit status; -1 when a signal ended it or it never started
  int signal = 0;        // the signal that ended it, 0 when it exited
  int start_error = 0;   // errno when it could not be started (ENOENT: no such program)
  std::string out, err;  // what was captured (empty for streams not captured)
};

// A running child. Captured output is read by wait(): a child that writes more than a
// pipe holds (64 kB) to a captured stream blocks until then. wait() reads a captured stream
// to its end, which comes when every process holding it has closed it: the child's own
// children too.
class ChildProcess {
 public:
  explicit ChildProcess(const ChildCommand& command);  // starts it (see start_error())
  ~ChildProcess();  // a child not waited for is killed (SIGKILL) and reaped
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }  // -1 when it did not start
  int start_error() const { return start_error_; }
  // Sends `sig` to the child (while it has not been waited for); false when that fails.
  bool send_signal(int sig) const;
  // Writes the input, reads the captured streams to their end and reaps the child. Once.
  ChildResult wait();

 private:
  pid_t pid_ = -1;
  int start_error_ = 0;
  int in_fd_ = -1, out_fd_ = -1, err_fd_ = -1;  // our ends of the pipes
  std::string input_;
  bool waited_ = false;
};

// Starts `command` and waits for it.
ChildResult run_child(const ChildCommand& command);

}  // namespace mg
