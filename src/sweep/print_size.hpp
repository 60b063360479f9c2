#pragma once
// The printed size of a plot (docs/figures.md, "Print sizes"): a width on the page, a journal
// column (8.5 cm) or a page (17.5 cm), at which text is at least 7 pt and lines at least
// 0.5 pt; PDF and SVG carry that page size, PNG is that size at 300 dpi.

#include <string>

namespace mg::sweep {

inline constexpr double kColumnWidth_cm = 8.5;
inline constexpr double kPageWidth_cm = 17.5;
inline constexpr double kMinTextPt = 7;     // the smallest text at print size
inline constexpr double kFigureTextPt = 9;  // every text of a plot; its sub- and superscripts are 0.8 of it, 7.2 pt
inline constexpr double kPngDpi = 300;      // PNG pixels per inch at print size

struct PrintPage {
  double width_cm = 0, height_cm = 0;  // 0 x 0: not set (the figure's own default)
};

// "column", "page", or a length with its unit, "12cm", "120mm", "3.35in" (1 to 50 cm);
// InputError "<option> <text>: ..." otherwise.
double parse_print_width_cm(const std::string& text, const std::string& option = "--width");
// A page `width_cm` wide and `aspect` (height / width) times as high.
PrintPage print_page(double width_cm, double aspect);

// A figure of `panels` plots laid out at the printed width: at most `max_columns` columns,
// fewer when a panel would be narrower than kMinPanelWidth_cm (a journal column takes two
// panels abreast, a page four); each panel `panel_aspect` times as high as wide, and a strip
// of kTitleStrip_cm on top for the figure's heading.
inline constexpr double kMinPanelWidth_cm = 4.2;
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
