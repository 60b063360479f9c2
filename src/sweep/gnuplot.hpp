#pragma once
// Runs gnuplot (pngcairo terminal) on a figure, writing the PNG atomically and the
// plotted data and the script beside it.

#include <filesystem>
#include <functional>
#include <string>

#include "sweep/figures.hpp"

namespace mg::sweep {

// `make(data_name, png_name)` builds the figure. Writes <stem>.dat and <stem>.gp beside
// png and then png itself. Throws RuntimeFailure when gnuplot is missing, lacks the
// pngcairo terminal, or fails (its first error line included).
void render_with_gnuplot(const std::filesystem::path& png,
                         const std::function<GnuplotFigure(const std::string&, const std::string&)>& make);

}  // namespace mg::sweep
