#pragma once
// The printed size of a plot (docs/figures.md, "Print sizes"): a width on the page, a journal
// column (8.5 cm) or a page (17.5 cm), at which text is at least 7 pt and lines at least
// 0.5 pt; PDF and SVG carry that page size, PNG is that size at 300 dpi.


#include "core/print_width.hpp"

namespace mg::sweep {

// The widths, the smallest text and the parser are core/print_width.hpp's, shared with the
// pictures of the renderer.
using mg::kColumnWidth_cm;
using mg::kMinTextPt;
using mg::kPageWidth_cm;
using mg::parse_print_width_cm;
inline constexpr double kFigureTextPt = 9;  // every text of a plot; its sub- and superscripts are 0.8 of it, 7.2 pt
inline constexpr double kPngDpi = kPrintDpi;  // PNG pixels per inch at print size

struct PrintPage {
  double width_cm = 0, height_cm = 0;  // 0 x 0: not set (the figure's own default)
};

// A page `width_cm` wide and `aspect` (height / width) times as high.
PrintPage print_page(double width_cm, double aspect);

// A figure of `panels` plots laid out at the printed width: at most `max_columns` columns,
// fewer when a panel would be narrower than kMinPanelWidth_cm (a journal column takes two
// panels abreast, a page four); each panel `panel_aspect` times as high as wide, and a strip
// of kTitleStrip_cm on top for the figure's heading.
using mg::kMinPanelWidth_cm;
inline constexpr double kTitleStrip_cm = 0.8;
struct PanelGrid {
  int rows = 1, columns = 1;
  PrintPage page{};
};
PanelGrid panel_grid(double width_cm, int panels, int max_columns, double panel_aspect);
// The pixels of a PNG of `page` at kPngDpi, and the factor that takes gnuplot's pngcairo
// (which sets text as if at 96 dpi) to true point sizes at that resolution.
int png_pixels(double length_cm);
inline constexpr double kPngCairoScale = kPngDpi / 96.0;

}  // namespace mg::sweep
