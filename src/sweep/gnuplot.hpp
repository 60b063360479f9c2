#pragma once
// Runs gnuplot (pngcairo, pdfcairo or svg terminal) on a figure, writing the figure
// atomically and the plotted data and the script beside it.

#include <filesystem>
#include <functional>
#include <string>

#include "sweep/figures.hpp"

namespace mg::sweep {

// `make(data_name, out_name)` builds the figure. Writes <stem>.dat and <name>.gp (fig3.png.gp) beside
// `out` and then `out` itself, in `format`. Throws RuntimeFailure when gnuplot is missing,
// lacks the format's terminal, or fails (its first error line included).
void render_with_gnuplot(const std::filesystem::path& out, PlotFormat format,
                         const std::function<GnuplotFigure(const std::string&, const std::string&)>& make);

}  // namespace mg::sweep
