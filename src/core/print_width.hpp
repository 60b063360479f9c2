#pragma once
// The printed width of a figure (docs/figures.md, "Print sizes"), shared by the plots
// (sweep/print_size.hpp) and the pictures drawn by the renderer (render/page/print_fit.hpp):
// a journal column (8.5 cm), a page (17.5 cm) or a length with its unit, at which text is at
// least 7 pt and lines at least 0.5 pt; PDF and SVG carry that page size, PNG is that width at
// 300 dpi (or the resolution given).

#include <string>

namespace mg {

inline constexpr double kColumnWidth_cm = 8.5;
inline constexpr double kPageWidth_cm = 17.5;
inline constexpr double kMinPrintWidth_cm = 1, kMaxPrintWidth_cm = 50;
inline constexpr double kMinTextPt = 7;    // the smallest text at print size
inline constexpr double kMinLinePt = 0.5;  // the thinnest line at print size
inline constexpr double kPrintDpi = 300;   // PNG pixels per inch at print size, unless given
inline constexpr double kCmPerInch = 2.54, kPtPerInch = 72;
// A figure of several panels or cells puts as many abreast as give each at least this width
// (a journal column takes two, a page four).
inline constexpr double kMinPanelWidth_cm = 4.2;

// "column", "page", or a length with its unit, "12cm", "120mm", "3.35in" (1 to 50 cm): the
// width in cm, or (cm 0) what is wrong with the text, for the caller's message.
struct PrintWidthText {
  double cm = 0;
  std::string problem;  // empty: `cm` is the width
};
PrintWidthText read_print_width(const std::string& text);

// The same, InputError "<option> <text>: <problem>" when the text is not a width.
double parse_print_width_cm(const std::string& text, const std::string& option = "--width");

}  // namespace mg
