#pragma once
// Ctrl-C and SIGTERM: long work polls this flag and stops cleanly, keeping finished work.

#include <atomic>

namespace mg {
// Installs SIGINT and SIGTERM handlers that set the flag (a second Ctrl-C exits at once).
void install_interrupt_handler();
bool interrupt_requested();
// The flag itself, for code that takes a const std::atomic<bool>*.
const std::atomic<bool>* interrupt_flag();
}  // namespace mg
