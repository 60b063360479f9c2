#pragma once
// The one number formatter: numbers as text that reads back to the same double, and short
// labels.

#include <string>

namespace mg {

// "%.17g": reads back to exactly v ("0.10000000000000001", "3", "inf").
std::string number_text(double v);
// number_text, with ".0" added when it would read as a TOML integer ("3.0").
std::string toml_float_text(double v);
// "%g": six significant digits, for folder names and labels ("0.333", "1e+06").
std::string short_number_text(double v);
// "%.3g": a ratio as every figure and picture writes it (docs/figures.md), "1", "0.333",
// "0.053", "2.5": mu_1/mu_2 and phi_1/phi_2 in titles, captions, keys and panel headings.
std::string ratio_text(double v);
// The shortest decimal that reads back to exactly v, for axis labels: 0.053 -> "0.053", 1.0 ->
// "1", 1e-300 -> "1e-300" (std::to_chars; never rounded, unlike "%g").
std::string shortest_number_text(double v);

}  // namespace mg
