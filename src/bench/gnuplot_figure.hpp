#pragma once
// Runs gnuplot on DIR/STEM.gp, a script that draws DIR/.STEM.png.tmp; the picture is renamed
// to DIR/STEM.png only when gnuplot succeeds, so a PNG under its name is always whole.

#include <filesystem>
#include <string>

namespace mg::bench {

// False, with a message on stderr, when gnuplot is missing or fails.
bool run_gnuplot_figure(const std::filesystem::path& dir, const std::string& stem);

}  // namespace mg::bench
