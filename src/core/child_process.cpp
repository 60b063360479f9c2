#include "core/child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <ctime>

extern char** environ;

namespace mg {
namespace {

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

// This process's environment with `env` set in it, as "NAME=value" strings.
std::vector<std::string> environment_with(const std::vector<std::pair<std::string, std::string>>& env) {
  std::vector<std::string> out;
  for (char** e = environ; e && *e; ++e) {
    const std::string entry(*e);
    bool replaced = false;
    for (const auto& [name, value] : env) replaced = replaced || entry.rfind(name + "=", 0) == 0;
    if (!replaced) out.push_back(entry);
  }
  for (const auto& [name, value] : env) out.push_back(name + "=" + value);
  return out;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> p;
  for (auto& s : strings) p.push_back(s.data());
  p.push_back(nullptr);
  return p;
}

// Sets up child stream `fd` (1 or 2) as `s` says; `pipe_fds` receives a pipe for Capture.
// Returns 0, or the errno of a failure.
int plan_stream(posix_spawn_file_actions_t& actions, int fd, const ChildStream& s, int pipe_fds[2]) {
  switch (s.to) {
    case ChildStream::To::Capture:
      if (::pipe2(pipe_fds, O_CLOEXEC) != 0) return errno;
      return posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], fd);
    case ChildStream::To::Discard:
      return posix_spawn_file_actions_addopen(&actions, fd, "/dev/null", O_WRONLY, 0);
    case ChildStream::To::Inherit: return 0;
    case ChildStream::To::File:
      return posix_spawn_file_actions_addopen(&actions, fd, s.file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    case ChildStream::To::SameAsOut: return posix_spawn_file_actions_adddup2(&actions, 1, fd);
  }
  return EINVAL;
}

// Writing to a child that has already exited raises SIGPIPE, which would end this process:
// blocked (for this thread) while we write, and a SIGPIPE raised meanwhile is taken back.
class SigpipeBlocked {
 public:
  SigpipeBlocked() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    was_pending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
  }
  ~SigpipeBlocked() {
    if (!was_pending_) {
      const timespec zero{};
      while (sigtimedwait(&pipe_, nullptr, &zero) == SIGPIPE) {
      }
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  SigpipeBlocked(const SigpipeBlocked&) = delete;
  SigpipeBlocked& operator=(const SigpipeBlocked&) = delete;

 private:
  sigset_t pipe_, old_;
  bool was_pending_ = false;
};

}  // namespace

ChildProcess::ChildProcess(const ChildCommand& command) {
  if (command.argv.empty()) {
    start_error_ = EINVAL;
    return;
  }
  int in[2] = {-1, -1}, out[2] = {-1, -1}, err[2] = {-1, -1};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  int e = 0;
  if (command.input) {
    if (::pipe2(in, O_CLOEXEC) != 0) e = errno;
    else e = posix_spawn_file_actions_adddup2(&actions, in[0], 0);
  } else {
    e = posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  }
  if (!e) e = plan_stream(actions, 1, command.out, out);
  if (!e) e = plan_stream(actions, 2, command.err, err);
  if (!e) {
    std::vector<std::string> args = command.argv, env = environment_with(command.env);
    std::vector<char*> argv = pointers(args), envp = pointers(env);
    e = posix_spawnp(&pid_, argv[0], &actions, nullptr, argv.data(), envp.data());
  }
  posix_spawn_file_actions_destroy(&actions);
  // The child's ends are its own now (or no child was made).
  close_fd(in[0]), close_fd(out[1]), close_fd(err[1]);
  in_fd_ = in[1], out_fd_ = out[0], err_fd_ = err[0];
  if (e) {
    pid_ = -1;
    start_error_ = e;
    close_fd(in_fd_), close_fd(out_fd_), close_fd(err_fd_);
    return;
  }
  if (command.input) {
    input_ = *command.input;
    ::fcntl(in_fd_, F_SETFL, ::fcntl(in_fd_, F_GETFL) | O_NONBLOCK);
  }
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !waited_) {
    ::kill(pid_, SIGKILL);
    int ws = 0;
    while (::waitpid(pid_, &ws, 0) < 0 && errno == EINTR) {
    }
  }
  close_fd(in_fd_), close_fd(out_fd_), close_fd(err_fd_);
}

bool ChildProcess::send_signal(int sig) const { return pid_ > 0 && !waited_ && ::kill(pid_, sig) == 0; }

ChildResult ChildProcess::wait() {
  ChildResult r;
  r.start_error = start_error_;
  if (pid_ <= 0 || waited_) return r;
  {
    SigpipeBlocked no_sigpipe;
    std::size_t written = 0;
    if (in_fd_ >= 0 && input_.empty()) close_fd(in_fd_);
    while (in_fd_ >= 0 || out_fd_ >= 0 || err_fd_ >= 0) {
      pollfd fds[3];
      int n = 0;
      if (in_fd_ >= 0) fds[n++] = {in_fd_, POLLOUT, 0};
      if (out_fd_ >= 0) fds[n++] = {out_fd_, POLLIN, 0};
      if (err_fd_ >= 0) fds[n++] = {err_fd_, POLLIN, 0};
      if (::poll(fds, n, -1) < 0) {
        if (errno == EINTR) continue;
        break;
      }
      for (int i = 0; i < n; ++i) {
        if (!fds[i].revents) continue;
        if (fds[i].fd == in_fd_) {
          const ssize_t k = ::write(in_fd_, input_.data() + written, input_.size() - written);
          if (k > 0) written += static_cast<std::size_t>(k);
          if ((k < 0 && errno != EAGAIN && errno != EINTR) || written == input_.size()) close_fd(in_fd_);
          continue;
        }
        int& fd = fds[i].fd == out_fd_ ? out_fd_ : err_fd_;
        std::string& into = fds[i].fd == out_fd_ ? r.out : r.err;
        char buf[4096];
        const ssize_t k = ::read(fd, buf, sizeof buf);
        if (k > 0) into.append(buf, static_cast<std::size_t>(k));
        else if (k == 0 || (errno != EINTR && errno != EAGAIN)) close_fd(fd);
      }
    }
  }
  close_fd(in_fd_), close_fd(out_fd_), close_fd(err_fd_);
  int ws = 0;
  while (::waitpid(pid_, &ws, 0) < 0 && errno == EINTR) {
  }
  waited_ = true;
  if (WIFEXITED(ws)) r.status = WEXITSTATUS(ws);
  if (WIFSIGNALED(ws)) r.signal = WTERMSIG(ws);
  return r;
}

ChildResult run_child(const ChildCommand& command) { return ChildProcess(command).wait(); }

}  // namespace mg
