// Pictures of the renderer at print size (render/page/print_fit.hpp, docs/rendering.md,
// "Print widths"): a panel, a gallery and a single state, drawn as SVG at a journal column
// (8.5 cm) and a page (17.5 cm), have every text at least 7 pt and every line at least
// 0.5 pt, measured in the SVG itself (its width in points against its viewBox), are exactly
// that wide, and their PDF pages are that size. The same pictures at their pixel sizes (no
// print width) do not all pass, so the measurement can fail.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "analysis/analysis.hpp"
#include "core/error.hpp"
#include "core/print_width.hpp"
#include "render/font_atlas.hpp"
#include "render/page/print_fit.hpp"
#include "render/page/text_fit.hpp"
#include "render/vector/cairo_canvas.hpp"
#include "render/vector/svg_writer.hpp"

namespace mg::render {
namespace {
namespace fs = std::filesystem;

FontAtlas& fonts() {
  static FontAtlas atlas;
  return atlas;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A state of `n` grains of both types and shapes, in chains of four that touch.
State chains(int n, double x0, double y0) {
  State s;
  s.arena = Arena{40, 22.5};
  for (int k = 0; k < n; ++k) {
    Grain g;
    g.x_d = x0 + (k % 4) * 1.0 + (k / 4 % 3) * 6.0;
    g.y_d = y0 + (k / 12) * 5.0 + (k / 4 % 3) * 1.5;
    g.shape = k % 5 == 0 ? Shape::triangle() : Shape::disk();
    g.type = k % 2 ? 2 : 1;
    g.mu = g.type == 1 ? 1.0 : -1.0;
    g.angle_rad = 0.3 * k;
    s.grains.push_back(g);
  }
  return s;
}

// The printed size of an SVG's text and lines: the root's width (pt) over its viewBox width
// gives the points per canvas pixel.
struct PrintedSizes {
  double width_pt = 0, height_pt = 0;
  std::set<double> text_pt, line_pt;
};

PrintedSizes measure_svg(const std::string& svg) {
  PrintedSizes m;
  std::smatch w, vb;
  const std::string head = svg.substr(0, 400);
  if (!std::regex_search(head, w, std::regex("width=\"([0-9.]+)pt\" height=\"([0-9.]+)pt\"")) ||
      !std::regex_search(head, vb, std::regex("viewBox=\"0 0 ([0-9.]+) ([0-9.]+)\"")))
    return m;
  m.width_pt = std::stod(w[1]);
  m.height_pt = std::stod(w[2]);
  const double pt_per_px = m.width_pt / std::stod(vb[1]);
  const std::regex font("font-size=\"([0-9.]+)\""), stroke("stroke-width=\"([0-9.]+)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), font); it != std::sregex_iterator(); ++it)
    m.text_pt.insert(std::stod((*it)[1]) * pt_per_px);
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), stroke); it != std::sregex_iterator(); ++it)
    m.line_pt.insert(std::stod((*it)[1]) * pt_per_px);
  return m;
}

// The pictures: a 4 x 3 panel of 60-grain states with captions as `magrains panel` writes
// them, a gallery of six cells (one "none found") with two-line details, and a single state
// with title, legend, caption and contacts.
struct Pictures {
  std::vector<State> states;
  std::vector<analysis::Analysis> analyses;
  Pictures() {
    for (int k = 0; k < 12; ++k) states.push_back(chains(60, -15 + k % 3, -12 + k % 4));
    for (const State& s : states) analyses.push_back(analysis::analyse(s));
  }
  PanelSpec panel_spec() const {
    PanelSpec spec;
    spec.title = "μ₁/μ₂ = 1";
    spec.row_labels = {"DD", "TT", "DT", "TD"};
    spec.column_labels = {"φ₁/φ₂ = 0.053", "φ₁/φ₂ = 0.333", "φ₁/φ₂ = 1"};
    return spec;
  }
  std::vector<PanelCell> panel_cells() const {
    std::vector<PanelCell> cells;
    for (std::size_t k = 0; k < states.size(); ++k)
      cells.push_back({&states[k], &analyses[k], "⟨k₁⟩ = 3.53 · 18 clusters, 13 monomers · seed 1"});
    return cells;
  }
  GallerySpec gallery_spec() const {
    GallerySpec spec;
    spec.title = "Cluster structures";
    spec.cell_options.contacts = true;
    return spec;
  }
  std::vector<GalleryItem> gallery_items() const {
    std::vector<GalleryItem> items;
    const char* names[] = {"globular", "linear", "branched", "square arrangement", "triangular arrangement"};
    for (int k = 0; k < 5; ++k)
      items.push_back({&states[k], &analyses[k], 0, names[k], "DD · μ₁/μ₂ = 5 · φ₁/φ₂ = 0.053\n7 grains · ψ₆ = 1.00"});
    items.push_back({nullptr, nullptr, -1, "TD triangle", "none found in these states"});
    return items;
  }
  RenderOptions single() const {
    RenderOptions o;
    o.contacts = true;
    o.title = "DT   μ₁/μ₂ = 5   φ₁/φ₂ = 1";
    o.caption = "t = 11.47 s";
    return o;
  }
};

TEST(RenderPrintSize, PanelGalleryAndRenderHaveTextOfAtLeast7ptAndLinesOfAtLeastHalfAPointAtColumnAndPageWidth) {
  const Pictures p;
  const fs::path dir = fs::temp_directory_path() / ("mg_print_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (double width_cm : {kColumnWidth_cm, kPageWidth_cm}) {
    const PrintSize print{width_cm, kPrintDpi};
    const int w = print.width_px();
    const std::vector<std::pair<std::string, Canvas>> pictures = {
        {"panel", print_panel(fonts(), p.panel_spec(), p.panel_cells(), print)},
        {"gallery", print_gallery(fonts(), p.gallery_spec(), p.gallery_items(), print)},
        {"render", print_state(fonts(), p.states[0], &p.analyses[0], p.single(), w, w * 3 / 4, print)}};
    for (const auto& [name, canvas] : pictures) {
      const std::string what = name + " at " + std::to_string(width_cm) + " cm";
      const std::string svg = svg_document(canvas.list, canvas.width, canvas.height, palette::background(), print.dpi);
      const PrintedSizes m = measure_svg(svg);
      // The width, to the whole pixel of the canvas (half a pixel: 0.12 pt at 300 dpi).
      EXPECT_NEAR(m.width_pt, width_cm / kCmPerInch * kPtPerInch, 0.5 / print.px_per_pt()) << what;
      ASSERT_FALSE(m.text_pt.empty()) << what;
      EXPECT_GE(*m.text_pt.begin(), kMinTextPt) << what << ": the smallest text";
      ASSERT_FALSE(m.line_pt.empty()) << what;
      EXPECT_GE(*m.line_pt.begin(), kMinLinePt) << what << ": the thinnest line";
      // The PDF's page is the printed size (MediaBox in points; cairo writes whole points).
      const fs::path pdf = dir / (name + ".pdf");
      write_pdf(pdf, canvas.list, canvas.width, canvas.height, palette::background(), fonts(), print.dpi);
      std::smatch box;
      const std::string bytes = slurp(pdf);
      ASSERT_TRUE(std::regex_search(bytes, box, std::regex("/MediaBox \\[ ?0 0 ([0-9.]+) ([0-9.]+) ?\\]"))) << what;
      EXPECT_NEAR(std::stod(box[1]), m.width_pt, 1.0) << what;
      EXPECT_NEAR(std::stod(box[2]), m.height_pt, 1.0) << what;
    }
  }
  fs::remove_all(dir);
}

// The measurement can fail: the same panel and gallery at their pixel sizes, printed at a
// column's width, have text under 7 pt.
TEST(RenderPrintSize, ThePixelLayoutsPrintedAtAColumnHaveTextUnder7pt) {
  const Pictures p;
  const Canvas panel = layout_panel(fonts(), p.panel_spec(), p.panel_cells());
  const Canvas gallery = layout_gallery(fonts(), p.gallery_spec(), p.gallery_items());
  for (const Canvas* c : {&panel, &gallery}) {
    const double dpi = c->width / (kColumnWidth_cm / kCmPerInch);  // the canvas printed a column wide
    const PrintedSizes m = measure_svg(svg_document(c->list, c->width, c->height, palette::background(), dpi));
    ASSERT_FALSE(m.text_pt.empty());
    EXPECT_LT(*m.text_pt.begin(), kMinTextPt);
  }
}

// A panel's labels that do not fit the width at 7 pt are refused, with the width they need.
TEST(RenderPrintSize, APanelWhoseLabelsDoNotFitTheWidthIsRefused) {
  const Pictures p;
  PanelSpec spec = p.panel_spec();
  spec.title = std::string(400, 'M');
  try {
    print_panel(fonts(), spec, p.panel_cells(), PrintSize{kColumnWidth_cm, kPrintDpi});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cm at 7 pt"), std::string::npos) << e.what();
  }
}

// A caption wider than its cell is broken at " · ", then at spaces; its own lines kept.
TEST(RenderPrintSize, CaptionsAreBrokenAtTheirSeparatorsThenAtSpaces) {
  TextStyle t;
  t.size_px = 20;
  const float one = fonts().measure("⟨k₁⟩ = 3.53 · 18 clusters", t);
  EXPECT_EQ(wrap_text(fonts(), "⟨k₁⟩ = 3.53 · 18 clusters · seed 1", t, one + 1),
            (std::vector<std::string>{"⟨k₁⟩ = 3.53 · 18 clusters", "seed 1"}));
  EXPECT_EQ(wrap_text(fonts(), "triangular arrangement", t, fonts().measure("arrangement", t) + 1),
            (std::vector<std::string>{"triangular", "arrangement"}));
  EXPECT_EQ(wrap_text(fonts(), "a\nb", t, 1000), (std::vector<std::string>{"a", "b"}));
}

}  // namespace
}  // namespace mg::render
