#pragma once
// The one wording of a bad value in every TOML input (scene configs, sweep files, check
// tolerances, panel grids):
//
//   <where>: <key>: <what is wrong> (got <the value as written>)
//
// <where> is "<file>:<line>" (toml_at) or what gave the value instead (a --set flag), and
// the readers of one value that say it so: a number within bounds, an integer within
// bounds, true or false, a string, one of a set of words; and an unknown key or section.

#include <toml++/toml.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mg {

// Throws InputError "<at>: <key>: <what>" (made one line).
[[noreturn]] void toml_fail(const std::string& at, std::string_view key, const std::string& what);

// "unknown key (allowed: A)", or "unknown key (allowed in [SECTION]: A)" when `section` is given.
[[noreturn]] void toml_unknown_key(const std::string& at, std::string_view key, const std::string& allowed,
                                   const std::string& section = "");
// "unknown section (allowed: A)".
[[noreturn]] void toml_unknown_section(const std::string& at, std::string_view name, const std::string& allowed);

// "must be >= LO and <= HI" ("> LO" when `lo_open`): how every reader states a bound (the XYZ
// reader too, limits::must_be).
std::string range_text(double lo, double hi, bool lo_open = false);

// One value being read: where it is, its key as shown, its node.
struct TomlValue {
  std::string at;  // "<file>:<line>", or what gave the value ("--set physics.dt_s")
  std::string key;
  const toml::node& node;

  [[noreturn]] void fail(const std::string& what) const;      // "<at>: <key>: <what>"
  [[noreturn]] void fail_got(const std::string& what) const;  // "<what> (got <value>)"; a [table]: "(got a table)"

  double number() const;  // an integer or a float: "must be a number"
  // A finite number in [lo, hi] ((lo, hi] when `lo_open`): range_text(lo, hi, lo_open).
  double number(double lo, double hi, bool lo_open = false) const;
  std::int64_t integer() const;  // "must be an integer"
  std::int64_t integer(std::int64_t lo, std::int64_t hi) const;  // "must be >= LO and <= HI"
  bool boolean() const;        // "must be true or false"
  std::string string() const;  // "must be a string"
  // One of `allowed`: "must be one of \"a\", \"b\"".
  std::string one_of(const std::vector<std::string>& allowed) const;
};

}  // namespace mg
