#pragma once
// How every plot tells its series apart (docs/sweeps.md, "Plots"): one palette, Paul Tol's
// high-contrast scheme (black, blue, red, yellow: distinct in greyscale and under simulated
// colour-vision deficiency, tests/unit/sweep_plot_style_test.cpp), and a different marker
// and dash pattern for every series, so that series sharing a colour differ in both.

#include <string>

namespace mg::sweep {

struct SeriesStyle {
  std::string color;  // "#RRGGBB"
  int point_type;     // gnuplot `pt`
  std::string dash;   // gnuplot `dt`: a number or a "(on, off, ...)" pattern
};

inline constexpr int kPaletteColors = 4;   // colours before they repeat
inline constexpr int kDistinctSeries = 8;  // markers and dashes before they repeat

// The palette's colour k (repeating after kPaletteColors).
std::string palette_color(int k);
// Colour `color_index`, marker and dash `variant` (each repeating after kDistinctSeries).
SeriesStyle series_style(int color_index, int variant);
// The gnuplot words of a style: "lc rgb '#004488' pt 7 dt 1".
std::string gnuplot_style(const SeriesStyle& s);

// A string in a gnuplot script, single-quoted (a quote doubled). A control character is
// refused (InputError): a line break would end the command and start another one, and
// gnuplot's `system` runs shell commands. Every string of a generated script goes through here.
std::string gnuplot_string(const std::string& s);

// A mixture code explained for a key: "DT (disk + triangle)"; other codes unchanged.
std::string mixture_label(const std::string& mixture);
// Paper order of the mixtures (DD, TT, DT, TD = 0..3; anything else 4).
int mixture_rank(const std::string& mixture);

}  // namespace mg::sweep
