#include "video/interrupt.hpp"

#include <atomic>
#include <csignal>

namespace mg::video {

namespace {
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the flag is set from a signal handler");
struct sigaction g_previous {};
bool g_installed = false;

extern "C" void on_sigint(int) {
  if (g_interrupted.exchange(true)) {
    std::signal(SIGINT, SIG_DFL);  // second Ctrl-C: give up at once
    std::raise(SIGINT);
  }
}
}  // namespace

void install_interrupt_flag() {
  g_interrupted = false;
  if (g_installed) return;
  struct sigaction sa {};
  sa.sa_handler = on_sigint;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &g_previous);
  g_installed = true;
}

bool interrupted() { return g_interrupted.load(std::memory_order_relaxed); }

void raise_interrupt_flag() { g_interrupted = true; }

void remove_interrupt_flag() {
  if (g_installed) sigaction(SIGINT, &g_previous, nullptr);
  g_installed = false;
  g_interrupted = false;
}

}  // namespace mg::video
