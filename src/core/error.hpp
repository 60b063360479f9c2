#pragma once
// Errors that reach the user as one clear line and an exit status.

#include <stdexcept>
#include <string>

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

inline constexpr int kExitInputError = 2;
inline constexpr int kExitRuntimeFailure = 1;
inline constexpr int kExitInterrupted = 130;

}  // namespace mg
