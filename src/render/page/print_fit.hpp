#pragma once
// Pictures of the renderer at a printed width (docs/rendering.md, "Print widths"): a single
// state, a panel or a gallery laid out on a canvas of that width at a resolution (300 dpi
// unless given), with every text at least 7 pt and every line at least 0.5 pt there. The
// layouts keep their proportions; a text they would set smaller is set at 7 pt
// (RenderOptions::min_text_px), a label too wide for its cell at 7 pt is broken into lines,
// and the wall and contact lines are widened to 0.5 pt. GL-free.

#include <functional>
#include <string>
#include <vector>

#include "analysis/analysis.hpp"
#include "core/print_width.hpp"
#include "render/draw_list.hpp"
#include "render/font_atlas.hpp"
#include "render/page/gallery.hpp"
#include "render/page/grid_layout.hpp"
#include "render/render_options.hpp"
#include "scene/state.hpp"

namespace mg::render {

struct PrintSize {
  double width_cm = 0;      // the printed width; 0: not at print size (sizes in pixels)
  double dpi = kPrintDpi;   // canvas pixels per inch (the PNG's resolution)
  bool on() const { return width_cm > 0; }
  double px_per_pt() const { return dpi / kPtPerInch; }
  int width_px() const;     // the canvas width: width_cm at dpi, whole pixels
  int min_text_px() const;  // 7 pt at dpi, rounded up to whole pixels (text is set in whole pixels)
  float min_line_px() const;  // 0.5 pt at dpi, rounded up to 0.01 px (what an SVG writes)
};

// The smallest em size of the text of `list`, in whole pixels (0: no text), and the thinnest
// line (segment width, 0: no line).
int smallest_text_px(const DrawList& list);
float thinnest_line_px(const DrawList& list);

// A page laid out for a print size: `layout(fonts, cell_px)` with its options' floors set, at
// the largest cell_px whose page is at most print.width_px() wide when `fit_width` (the page
// is then made exactly that wide). The search lays out trials with atlases of their own, so
// that only the sizes drawn reach `fonts`. InputError "<what> need N cm at 7 pt" when even
// the smallest cell is too wide; RuntimeFailure when a text of the result is under 7 pt.
using PageLayout = std::function<Canvas(FontAtlas& fonts, int cell_px)>;
Canvas fit_to_print(FontAtlas& fonts, const PageLayout& layout, const PrintSize& print, bool fit_width,
                    const std::string& what);

// A state filling a width_px x height_px canvas (the picture of `magrains render`), `options`
// as given, at the print size's resolution: text at least 7 pt, lines at least 0.5 pt.
Canvas print_state(FontAtlas& fonts, const State& s, const analysis::Analysis* a, const RenderOptions& options,
                   int width_px, int height_px, const PrintSize& print);

// A panel (grid_layout.hpp) `print.width_px()` wide: the largest cells that fit, the text
// raised to 7 pt. InputError when its labels and title at 7 pt do not fit that width.
Canvas print_panel(FontAtlas& fonts, const PanelSpec& spec, const std::vector<PanelCell>& cells, const PrintSize& print);

// A gallery (gallery.hpp) `print.width_px()` wide, in at most spec.columns columns and fewer
// when a cell would be narrower than kMinPanelWidth_cm.
Canvas print_gallery(FontAtlas& fonts, const GallerySpec& spec, const std::vector<GalleryItem>& items,
                     const PrintSize& print);

}  // namespace mg::render
