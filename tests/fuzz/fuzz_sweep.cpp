// libFuzzer target: the sweep-file reader, mg::sweep::parse_sweep, and the expansion of a
// small sweep into validated points, mg::sweep::expand_points (which runs parse_config on
// the base scene with every axis value as an override).
//
// Inputs naming sweep.base are skipped: that key reads a file, and a fuzzer must not read
// arbitrary paths (/dev/zero). Sweeps of more than kMaxPoints points are parsed only.
// Criterion: accepted or InputError (one line); no crash, no sanitizer report.
// Messages quoting input show its control characters escaped, so every InputError is
// checked to be one line.

#include <toml++/toml.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "sweep/sweep_points.hpp"
#include "sweep/sweep_spec.hpp"

namespace {
constexpr std::size_t kMaxPoints = 64;

// sweep.base is set: skip the input (that key reads a file).
bool names_a_base_file(std::string_view text) {
  try {
    const toml::table root = toml::parse(text);
    const auto* sweep = root["sweep"].as_table();
    return sweep && sweep->contains("base");
  } catch (const toml::parse_error&) {
    return false;
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  if (names_a_base_file(input)) return 0;
  try {
    const mg::sweep::SweepSpec spec = mg::sweep::parse_sweep(input, "fuzz-sweep.toml", "/nonexistent-fuzz-dir");
    std::size_t points = spec.seeds.size();
    for (const auto& a : spec.axes) {
      if (a.values.empty()) mg::fuzz::finding("an accepted sweep has an empty axis " + a.key);
      if (points > kMaxPoints) break;
      points *= a.values.size();
    }
    if (spec.seeds.empty()) mg::fuzz::finding("an accepted sweep has no seeds");
    if (points <= kMaxPoints) {
      const auto pts = mg::sweep::expand_points(spec);
      if (pts.size() != points) mg::fuzz::finding("expand_points gave " + std::to_string(pts.size()) +
                                                  " points, expected " + std::to_string(points));
    }
  } catch (const mg::InputError& e) {
    mg::fuzz::check_one_line(e);
  }
  return 0;
}
