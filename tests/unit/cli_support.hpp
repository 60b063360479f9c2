#pragma once
// Running the magrains binary from a test, through the tool's own core/child_process (an
// argument vector, no shell): stdout discarded and stderr captured unless a test says
// otherwise.

#include <string>
#include <vector>

#include "core/child_process.hpp"

namespace mg::cli_test {

// `magrains args...`, stdout to /dev/null, stderr captured.
inline ChildCommand magrains_command(const std::vector<std::string>& args) {
  ChildCommand c;
  c.argv = {MAGRAINS_BINARY};
  c.argv.insert(c.argv.end(), args.begin(), args.end());
  c.out = ChildStream::discard();
  return c;
}

inline ChildResult run_magrains(const std::vector<std::string>& args) { return run_child(magrains_command(args)); }

// The arguments joined by spaces, for a test's failure message.
inline std::string shown(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) s += (s.empty() ? "" : " ") + a;
  return s;
}

}  // namespace mg::cli_test
