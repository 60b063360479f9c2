#pragma once
// Shared by the fuzz targets: what counts as a finding.
//
// A reader may accept an input or refuse it with mg::InputError (one line naming the
// source); any other exception, a crash, a hang or a sanitizer report is a bug. When a
// reader accepts an input, what it returns must survive its own writer unchanged
// (write, read back, write again: same text), since the tool relies on that.

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "core/error.hpp"

namespace mg::fuzz {

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

// An InputError message must be one line (the user sees exactly one).
inline void check_one_line(const InputError& e) {
  const std::string m = e.what();
  if (m.empty()) finding("empty InputError message");
  if (m.find('\n') != std::string::npos) finding("InputError message spans several lines: " + m);
}

}  // namespace mg::fuzz
