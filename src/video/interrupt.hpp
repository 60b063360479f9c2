#pragma once
// Ctrl-C for long runs: a SIGINT handler that only sets a flag, which loops check between
// frames so they can finish a valid file instead of dying mid-write. A second Ctrl-C
// restores the default action (the process ends at once; temporary files stay hidden).

namespace mg::video {

// Installs the handler (idempotent) and clears the flag.
void install_interrupt_flag();
// True once SIGINT arrived after install_interrupt_flag().
bool interrupted();
// For tests: sets the flag as the handler would.
void raise_interrupt_flag();
// Restores the previous SIGINT action and clears the flag.
void remove_interrupt_flag();

}  // namespace mg::video
