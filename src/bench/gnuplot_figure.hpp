#pragma once
// Draws a bench figure with gnuplot: DIR/STEM.gp is saved (a script that draws DIR/STEM.png,
// to rerun by hand), and DIR/STEM.png is drawn under a temporary name (core/atomic_file)
// and renamed into place only when gnuplot succeeds, so a PNG under its name is always whole.

#include <filesystem>
#include <functional>
#include <string>

namespace mg::bench {

// `script(png)` is the gnuplot script that draws the file named `png`. False, with a message
// on stderr, when gnuplot is missing or fails (DIR/STEM.png is then left as it was).
bool run_gnuplot_figure(const std::filesystem::path& dir, const std::string& stem,
                        const std::function<std::string(const std::string& png)>& script);

}  // namespace mg::bench
