#include "render/page/print_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "render/scene_layout.hpp"

namespace mg::render {
namespace {

constexpr int kMinCellPx = 24;  // the smallest cell a fitted page tries

// The options of a picture at print size: its floors of text and lines.
RenderOptions printed(RenderOptions o, const PrintSize& print) {
  o.min_text_px = static_cast<float>(print.min_text_px());
  o.min_line_px = print.min_line_px();
  return o;
}

// The largest cell side in [kMinCellPx, width_px] whose page `trial(cell)` is at most
// width_px wide (a page grows with its cells); InputError when even the smallest is wider.
template <class Trial>
int widest_fitting(const Trial& trial, const PrintSize& print, const std::string& what) {
  const int width_px = print.width_px();
  const int smallest = trial(kMinCellPx).width;
  if (smallest > width_px) {
    char need[32];
    std::snprintf(need, sizeof need, "%.1f", smallest / print.dpi * kCmPerInch);
    throw InputError(what + " need " + need + " cm at 7 pt");
  }
  int lo = kMinCellPx, hi = width_px;  // trial(lo) fits; find the largest that does
  while (lo < hi) {
    const int mid = lo + (hi - lo + 1) / 2;
    if (trial(mid).width <= width_px) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

}  // namespace

int PrintSize::width_px() const { return static_cast<int>(std::lround(width_cm / kCmPerInch * dpi)); }
float PrintSize::min_line_px() const {
  return static_cast<float>(std::ceil(kMinLinePt * px_per_pt() * 100 - 1e-9) / 100);
}
int PrintSize::min_text_px() const { return static_cast<int>(std::ceil(kMinTextPt * px_per_pt() - 1e-9)); }

int smallest_text_px(const DrawList& list) {
  int least = 0;
  for (const TextRun& t : list.texts())
    if (t.glyph_count > 0) least = least == 0 ? t.size_px : std::min(least, t.size_px);
  return least;
}

float thinnest_line_px(const DrawList& list) {
  float least = 0;
  for (const SegmentInstance& s : list.segments())
    if (s.color.a > 0) least = least == 0 ? 2 * s.half_width_px : std::min(least, 2 * s.half_width_px);
  return least;
}

Canvas fit_to_print(FontAtlas& fonts, const PageLayout& layout, const PrintSize& print, bool fit_width,
                    const std::string& what) {
  const std::filesystem::path font_dir = fonts.font_file(FontFace::Regular).parent_path();
  const auto trial = [&](int cell_px) {
    FontAtlas scratch(font_dir);
    return layout(scratch, cell_px);
  };
  Canvas c = layout(fonts, fit_width ? widest_fitting(trial, print, what) : 0);
  if (fit_width) c.width = print.width_px();  // exactly the printed width (a few pixels of margin more)
  // Every text is set at least min_text_px (RenderOptions::min_text_px): held here, not hoped for.
  const int least = smallest_text_px(c.list);
  if (least > 0 && least < print.min_text_px())
    throw RuntimeFailure("print size: a text of " + what + " is " + std::to_string(least) + " px, under 7 pt (" +
                         std::to_string(print.min_text_px()) + " px)");
  return c;
}

Canvas print_state(FontAtlas& fonts, const State& s, const analysis::Analysis* a, const RenderOptions& options,
                   int width_px, int height_px, const PrintSize& print) {
  return fit_to_print(
      fonts,
      [&](FontAtlas& f, int) {
        Canvas c;
        c.width = width_px, c.height = height_px;
        add_scene(c.list, f, s, a, printed(options, print),
                  Rect{0, 0, static_cast<float>(width_px), static_cast<float>(height_px)});
        return c;
      },
      print, false, "the picture");
}

Canvas print_panel(FontAtlas& fonts, const PanelSpec& spec, const std::vector<PanelCell>& cells, const PrintSize& print) {
  PanelSpec s = spec;
  s.cell_options = printed(spec.cell_options, print);
  return fit_to_print(
      fonts,
      [&](FontAtlas& f, int cell_px) {
        s.cell_px = cell_px;
        return layout_panel(f, s, cells);
      },
      print, true, "the panel's labels and title");
}

Canvas print_gallery(FontAtlas& fonts, const GallerySpec& spec, const std::vector<GalleryItem>& items,
                     const PrintSize& print) {
  GallerySpec s = spec;
  const int fit = std::max(1, static_cast<int>(std::floor(print.width_cm / kMinPanelWidth_cm)));
  s.columns = std::max(1, std::min(spec.columns, fit));
  s.cell_options = printed(spec.cell_options, print);
  return fit_to_print(
      fonts,
      [&](FontAtlas& f, int cell_px) {
        s.cell_px = cell_px;
        return layout_gallery(f, s, items);
      },
      print, true, "the gallery's cells and captions");
}

}  // namespace mg::render
