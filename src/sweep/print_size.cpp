#include "sweep/print_size.hpp"

#include <algorithm>
#include <cmath>

namespace mg::sweep {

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
