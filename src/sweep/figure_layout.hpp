#pragma once
// The layout of a multi-panel plot at its printed width (docs/figures.md, "Print sizes"):
// panels in a grid (print_size.hpp), the heading on top, one key for the whole figure in a
// strip at the bottom (no key over the data), axis labels on the outer panels only, and
// at most five tick labels up an axis. Produces gnuplot commands; pure text.

#include <string>
#include <vector>

#include "sweep/plot_style.hpp"
#include "sweep/print_size.hpp"

namespace mg::sweep {

struct KeyEntry {
  std::string title;  // already quoted for gnuplot (gp_quote / gnuplot_string)
  SeriesStyle style;
  std::string with = "linespoints lw 1.5 ps 0.5";  // how the curve is drawn
};

class FigureLayout {
 public:
  // `panels` plots at `width_cm`, at most `max_columns` abreast, each `panel_aspect` times
  // as high as wide, under `heading` (wrapped to the width), with a key of `key_entries`
  // entries (and a title line when `key_titled`): in the grid's first empty cell when it has
  // one, else in a strip below the panels.
  FigureLayout(double width_cm, int panels, int max_columns, double panel_aspect, const std::string& heading,
               int key_entries, bool key_titled);

  const PrintPage& page() const { return page_; }
  int rows() const { return grid_.rows; }
  int columns() const { return grid_.columns; }
  // "set origin ...\nset size ...\n" for panel `index` (row by row), with its axis labels:
  // `xlabel` on the bottom panel of each column, `ylabel` on the first of each row (quoted).
  std::string place(int index, const std::string& xlabel, const std::string& ylabel) const;
  // The key strip: a plot of nothing but the key's entries, centred, as many abreast as fit.
  std::string key(const std::vector<KeyEntry>& entries, const std::string& key_title = "") const;
  // The heading as a gnuplot string expression, broken at spaces into lines that fit the
  // printed width.
  std::string heading() const;

 private:
  PanelGrid grid_;
  PrintPage page_;
  int panels_ = 1;
  std::vector<std::string> heading_lines_;
  double heading_cm_ = 0;  // the heading's strip
  double panel_cm_ = 0;    // the height of a panel
  bool key_in_cell_ = false;
  double key_cm_ = 0;
  int key_columns_ = 1;
};

// "set ytics STEP\n" for an axis from 0 to `top`: a step of 1, 2, 2.5 or 5 times a power of
// ten giving at most five labels.
std::string ytics_for(double top);

}  // namespace mg::sweep
