#pragma once
// The tolerances of `magrains check` for one folder of scene configs, read from DIR/check.toml
// (docs/check.md "Tolerances"; every key optional, unknown keys rejected). GL-free.

#include <filesystem>
#include <string>
#include <string_view>

namespace mg::check {

struct Tolerances {
  // Picture.
  int image_size_px = 512;         // image_size_px: the rendered picture is N x N pixels
  double yiq_threshold = 0.1;      // yiq_threshold: per-pixel normalised YIQ distance, 0..1
  // A picture fails when its differing pixels exceed the smaller of two limits:
  double max_diff_fraction = 1e-3; // max_diff_fraction: of all pixels (262 px at 512 x 512)
  double max_diff_grain_fraction = 0.5;  // max_diff_grain_fraction: of one grain's area in pixels
  bool include_antialiasing = false;  // include_antialiasing: count anti-aliased edge pixels too
  // Figures of the final state (absolute differences).
  double k1_abs = 1e-6;            // k1_abs: <k_1>, mean contacts of a type-1 grain
  double k2_abs = 1e-6;            // k2_abs: <k_2>
  int cluster_count_abs = 0;       // cluster_count_abs: clusters, monomers included
  int largest_cluster_abs = 0;     // largest_cluster_abs: grains in the largest cluster
  int shape_count_abs = 0;         // shape_count_abs: each shape-class count
};

// The name of the tolerance file inside a check folder.
inline constexpr std::string_view kToleranceFileName = "check.toml";

// Parses TOML text; `source` names it in messages. Throws InputError
// "<source>:<line>: <key>: <what is wrong>" on a syntax error, an unknown key, a wrong type
// or a value out of range.
Tolerances parse_tolerances(std::string_view text, const std::string& source);

// DIR/check.toml when it exists, else the defaults.
Tolerances load_tolerances(const std::filesystem::path& dir);

}  // namespace mg::check
