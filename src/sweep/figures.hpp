#pragma once
// Figure 3 of the paper and a cluster-size figure, as gnuplot data + script text (pure
// functions of the tables; gnuplot.hpp runs them).
//
// Figure 3: one panel per phi_1/phi_2 (a, b, c for 0.053, 0.333, 1), <k_1> against
// mu_1/mu_2, one curve per mixture (and per extra-axis value) with a shaded band of
// +-1 sd over seeds or +-1 standard error of the mean.

#include <string>
#include <vector>

#include "sweep/csv_table.hpp"
#include "sweep/print_size.hpp"

namespace mg::sweep {

enum class Band { Sd, Se };
// How the spread is drawn: a shaded band, error bars, or not at all.
enum class Spread { Band, Bars, None };
// The file written: PNG (pngcairo), PDF (pdfcairo) or SVG (svg), by the extension.
enum class PlotFormat { Png, Pdf, Svg };

// From the extension of `out` (.png, .pdf, .svg, any case); InputError naming `option` and
// the file otherwise.
PlotFormat plot_format(const std::string& out, const std::string& option = "--out");
// "set terminal ..." for a figure printed at `page` with text of `font_pt` points at that
// size, the same layout in every format: PDF of that page size; SVG of 1 user unit a point
// (render_with_gnuplot gives it the page size in cm); PNG of that size at kPngDpi.
std::string terminal_line(PlotFormat format, const PrintPage& page, double font_pt = kFigureTextPt);
// gnuplot's name of the terminal: pngcairo, pdfcairo or svg.
std::string terminal_name(PlotFormat format);

struct Figure3Options {
  Band band = Band::Se;  // the paper's Figure 3: "standard deviation of the mean"
  Spread spread = Spread::Band;
  PlotFormat format = PlotFormat::Png;
  // Put before the figure's own heading ("HEADING: ⟨k_1⟩ against μ_1/μ_2 (...)"), to name the
  // model or sweep when two figures are set side by side; empty: the heading alone.
  std::string heading = {};
  // The top of every panel's ⟨k_1⟩ axis; 0: each panel its own, from its highest band with
  // head room (a third of the height in the panel with the key, else a tenth), rounded up to
  // a half. Give the same to two figures that are to be compared by eye.
  double ymax = 0;
  // The printed width (print_size.hpp); the height follows the figure's layout.
  double width_cm = kPageWidth_cm;
};

struct GnuplotFigure {
  std::string data;    // the plotted numbers, blocks separated by two blank lines
  std::string script;  // gnuplot script reading `data_name` and writing `out_name`
  PrintPage page{};    // its printed size
};

// From aggregate.csv. Throws InputError when a column is missing or no row is usable.
GnuplotFigure figure3(const CsvTable& aggregate, const Figure3Options& options, const std::string& data_name,
                      const std::string& out_name);

// Shared by the figures of the tables (this file and series_figure.hpp):
// the extra-axis columns (between mix_ratio and point_hash) that take more than one value
// (a one-value axis labels nothing), and their values in row `row` as a reader says them
// ("P = 5 steps, base_friction = seed");
std::vector<int> extra_columns(const CsvTable& t);
std::string extras_label(const CsvTable& t, std::size_t row, const std::vector<int>& cols);
// gnuplot enhanced text with each literal underscore escaped ("_{" stays a subscript);
std::string literal(const std::string& s);

// From cluster_sizes.csv: rows phi_1/phi_2, columns mixtures; fraction of grains in
// clusters of size s against s, one curve per mu_1/mu_2 (and extra-axis value).
// Each row of panels has its own y range; one key, in the first panel. `heading` as in
// Figure3Options (words before the figure's own heading; empty: none).
// The style sheet of docs/figures.md: every mark of the plots, each mixture's style and six
// levels of a second variable, drawn by the style code itself (sweep/plot_style.hpp).
GnuplotFigure style_sheet_figure(PlotFormat format, const std::string& data_name, const std::string& out_name,
                                 double width_cm = kPageWidth_cm);

GnuplotFigure cluster_size_figure(const CsvTable& sizes, PlotFormat format, const std::string& data_name,
                                  const std::string& out_name, const std::string& heading = "",
                                  double width_cm = kPageWidth_cm);

}  // namespace mg::sweep
