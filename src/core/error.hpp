#pragma once
// Errors that reach the user as one clear line and an exit status.

#include <stdexcept>
#include <string>
#include <string_view>

namespace mg {

// A bad input: config, flag or data file. The message is the whole line the user sees,
// naming the file, key or line and what is wrong. Exit status 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A failure of the environment (unwritable path, full disk, missing GL). Exit status 1.
class RuntimeFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A message is one line: control characters quoted from the input (a "\n" in a TOML string
// or key, the raw character toml++ quotes in a syntax error) are shown escaped ("\n",
// "\x1b"), and so are bytes that are not UTF-8 (binary input: "\x8b"). A line above
// kMaxMessageBytes is cut there and says how much was left out. Idempotent.
std::string one_line(std::string_view s);
// Whether `s` holds a control character (below 0x20, or 0x7f): what one_line escapes, and what
// a label, a CSV cell or a gnuplot string must not hold.
bool has_control_character(std::string_view s);
inline constexpr std::size_t kMaxMessageBytes = 1000;

// A value quoted in a message: up to `max_bytes` of it, then "... (N bytes)" when longer, so
// a 1 MB string in a config gives a short line.
std::string excerpt(std::string_view s, std::size_t max_bytes = 80);

inline constexpr int kExitInputError = 2;
inline constexpr int kExitRuntimeFailure = 1;
inline constexpr int kExitInterrupted = 130;

}  // namespace mg
