#include "sweep/print_size.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/error.hpp"

namespace mg::sweep {

double parse_print_width_cm(const std::string& text, const std::string& option) {
  if (text == "column") return kColumnWidth_cm;
  if (text == "page") return kPageWidth_cm;
  const auto bad = [&](const std::string& why) {
    return InputError(option + " " + excerpt(one_line(text)) + ": " + why);
  };
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str()) throw bad("expected column, page or a width such as 12cm or 3.35in");
  const std::string unit(end);
  const double per_unit_cm = unit == "cm" ? 1.0 : unit == "mm" ? 0.1 : unit == "in" ? 2.54 : 0.0;
  if (per_unit_cm == 0) throw bad("give the unit: cm, mm or in (e.g. 8.5cm)");
  const double cm = value * per_unit_cm;
  if (!std::isfinite(cm) || cm < 1 || cm > 50) throw bad("must be between 1 and 50 cm");
  return cm;
}

PrintPage print_page(double width_cm, double aspect) { return {width_cm, width_cm * aspect}; }

PanelGrid panel_grid(double width_cm, int panels, int max_columns, double panel_aspect) {
  PanelGrid g;
  const int fit = std::max(1, static_cast<int>(std::floor(width_cm / kMinPanelWidth_cm)));
  g.columns = std::max(1, std::min({max_columns, fit, panels}));
  g.rows = (panels + g.columns - 1) / g.columns;
  const double panel_w = width_cm / g.columns;
  g.page = {width_cm, g.rows * panel_w * panel_aspect + kTitleStrip_cm};
  return g;
}

int png_pixels(double length_cm) { return static_cast<int>(std::lround(length_cm / 2.54 * kPngDpi)); }

}  // namespace mg::sweep
