#include "core/interrupt.hpp"

#include <csignal>
#include <unistd.h>

namespace mg {
namespace {
std::atomic<bool> g_interrupted{false};
extern "C" void on_signal(int sig) {
  if (g_interrupted.exchange(true)) _exit(128 + sig);
  const char msg[] = "\nmagrains: interrupted, finishing cleanly (Ctrl-C again to abort)\n";
  [[maybe_unused]] auto n = ::write(2, msg, sizeof msg - 1);
}
}  // namespace

void install_interrupt_handler() {
  struct sigaction sa{};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}
bool interrupt_requested() { return g_interrupted.load(std::memory_order_relaxed); }
const std::atomic<bool>* interrupt_flag() { return &g_interrupted; }
}  // namespace mg
