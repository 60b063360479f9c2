#pragma once
// Checks of numeric flags that CLI11's own lack: CLI::Range lets NaN through (every
// comparison with NaN is false), so a floating-point flag is checked here instead.

#include <CLI/CLI.hpp>

namespace mg::cli {

// A finite number in [lo, hi]: "--hold nan" and "--hold inf" are refused like "--hold -1".
CLI::Validator finite_range(double lo, double hi);

// A path flag given as "": refused ("--out ''" would otherwise mean the default, or
// nothing, and fail only after the work).
CLI::Validator non_empty_path();

// Text drawn in a figure (a heading): one line, no control characters (a tab or newline
// would break the gnuplot command that draws it).
CLI::Validator one_line_text();

// A seed: a whole number 0..2^62 (scene.seed's range), written in decimal digits. CLI11
// alone would turn 99999999999999999999 into the largest 64-bit integer without a word.
CLI::Validator seed_check();

// --dpi D (10..10000) of render, panel and gallery: the PNG's pHYs resolution, and the
// PDF/SVG page of pixels / D inches. `dpi` stays 0 (none) when the flag is not given.
CLI::Option* add_dpi_option(CLI::App* cmd, double& dpi);

// --width column|page|LENGTH of render, panel and gallery (core/print_width.hpp): the printed
// width, at which text is at least 7 pt; `width` stays empty when the flag is not given.
CLI::Option* add_print_width_option(CLI::App* cmd, std::string& width);

}  // namespace mg::cli
