#pragma once
// One visual grammar for every plot (docs/figures.md), written once here:
// - a mixture has one style in every figure: its colour, a filled marker and a dash
//   (DD black circles solid, TT wine squares dashed, DT green triangles dotted, TD ochre
//   diamonds dash-dotted). The four colours are Paul Tol's high-contrast scheme with its blue
//   and red, which would read as the two dipole types of the snapshots, replaced by his wine
//   and green of the same lightness; they stay apart in greyscale and under simulated colour-
//   vision deficiency (tests/unit/sweep_plot_style_test.cpp);
// - any second variable (mu_1/mu_2, P, seeds, an extra sweep axis) is told apart by levels:
//   a grey ramp from dark to light, an open marker and a dash per level, never a mixture's
//   or a type's colour;
// - the type colours (blue and vermillion, render/color.hpp) are for types alone.

#include <string>

namespace mg::sweep {

struct SeriesStyle {
  std::string color;  // "#RRGGBB"
  int point_type;     // gnuplot `pt`
  std::string dash;   // gnuplot `dt`: a number or a "(on, off, ...)" pattern
};

inline constexpr int kMixtureStyles = 4;   // DD, TT, DT, TD; any other mixture takes DD's
inline constexpr int kDistinctLevels = 6;  // levels with their own marker and dash (then they repeat)

// The style of a mixture, the same in every figure (paper order DD, TT, DT, TD).
SeriesStyle mixture_style(const std::string& mixture);
// Level k (0-based) of `count` levels of a second variable: grey from CIE L* 15 (k = 0) to
// 70 (k = count - 1), an open marker and a dash of its own (repeating after kDistinctLevels).
SeriesStyle level_style(int k, int count);
// A mixture's colour with level k's marker and dash: a figure with several mixtures and
// several values of a second variable.
SeriesStyle mixture_level_style(const std::string& mixture, int k);
// The gnuplot words of a style: "lc rgb '#882255' pt 5 dt (10,5)".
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
