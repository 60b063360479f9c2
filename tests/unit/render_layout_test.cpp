// GL-free tests of scene layout: what a state becomes in a draw list.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "render/draw_list.hpp"
#include "render/font_atlas.hpp"
#include "render/legend.hpp"
#include "render/page/grid_layout.hpp"
#include "render/scene_layout.hpp"

namespace mg::render {
namespace {

Grain make(double x, double y, Shape shape) {
  Grain g;
  g.x_d = x, g.y_d = y, g.shape = shape;
  return g;
}

FontAtlas& fonts() {
  static FontAtlas atlas;
  return atlas;
}

TEST(RenderLayout, OneInstancePerGrainOfItsShapeAndOneWallSegmentPerArenaSide) {
  State s;
  s.grains = {make(0, 0, Shape::disk()), make(2, 0, Shape::triangle()), make(-2, 0, Shape::disk())};
  RenderOptions o;
  o.legend = o.scale_bar = false;
  DrawList list;
  add_scene(list, fonts(), s, nullptr, o, Rect{0, 0, 400, 300});
  EXPECT_EQ(list.disks().size(), 2u);
  EXPECT_EQ(list.triangles().size(), 1u);
  EXPECT_EQ(list.segments().size(), static_cast<std::size_t>(s.arena.sides));
  EXPECT_EQ(list.solids().size(), 3u * (s.arena.sides - 2));  // the floor as a fan
}

// The arena (circumradius 22.5 d) fits the smaller side of the cell, centred: a disk at the
// origin lands on the cell's centre and has radius 0.5 d in pixels.
TEST(RenderLayout, TheArenaFitsTheCellAndGrainsKeepTheirSize) {
  State s;
  s.grains = {make(0, 0, Shape::disk()), make(10, 0, Shape::disk())};
  RenderOptions o;
  o.legend = o.scale_bar = false;
  DrawList list;
  const WorldView v = add_scene(list, fonts(), s, nullptr, o, Rect{0, 0, 800, 600});
  EXPECT_NEAR(list.disks()[0].x_px, 400, 1e-3);
  EXPECT_NEAR(list.disks()[0].y_px, 300, 1e-3);
  EXPECT_LE(2 * (s.arena.circumradius_d + 0.15) * v.px_per_d, 600.0);
  EXPECT_GE(2 * (s.arena.circumradius_d + 0.15) * v.px_per_d, 0.9 * 600.0);
  EXPECT_NEAR(list.disks()[0].size_px, 0.5 * v.px_per_d, 1e-3);
  EXPECT_NEAR(list.disks()[1].x_px - list.disks()[0].x_px, 10 * v.px_per_d, 1e-3);
}

// The legend (top right) and scale bar (bottom left) never cover the arena: the arena's
// circle keeps clear of both boxes even in a square cell.
TEST(RenderLayout, LegendAndScaleBarStayOutsideTheArenaCircle) {
  State s;
  s.grains = {make(0, 0, Shape::disk())};
  s.grains[0].type = 1;
  s.grains.push_back(make(1, 0, Shape::triangle()));
  s.grains[1].type = 2;
  RenderOptions o;
  DrawList list;
  const Rect cell{0, 0, 500, 500};
  const WorldView v = add_scene(list, fonts(), s, nullptr, o, cell);
  const float text = cell_text_px(cell, 1.0);
  const BoxSize legend = add_legend(nullptr, fonts(), s, nullptr, o, 0, 0, text);
  const double r = s.arena.circumradius_d * v.px_per_d;
  // The legend box's corner nearest the arena centre.
  const double lx = cell.w - 0.03 * cell.w - legend.w, ly = 0.03 * cell.h + legend.h;
  EXPECT_GT(std::hypot(lx - v.center_x_px, ly - v.center_y_px), r);
}

TEST(RenderLayout, DrawListRunsOfOneKindMergeIntoOneCommand) {
  DrawList list;
  GrainInstance g;
  list.add_disk(g);
  list.add_disk(g);
  list.add_triangle(g);
  list.add_disk(g);
  ASSERT_EQ(list.commands().size(), 3u);
  EXPECT_EQ(list.commands()[0].count, 2);
  EXPECT_EQ(list.commands()[2].first, 2);
  EXPECT_EQ(list.commands()[2].count, 1);
}

TEST(RenderLayout, TextIsLaidOutOnWholePixelsAndCentredText) {
  DrawList list;
  TextStyle t;
  t.size_px = 20;
  t.align = Align::Center;
  const float w = fonts().add_text(list, "φ₁/φ₂ = 0.333", 100.3f, 50.6f, t);
  ASSERT_FALSE(list.glyphs().empty());
  EXPECT_GT(w, 80);
  float left = 1e9, right = -1e9;
  for (const auto& g : list.glyphs()) {
    EXPECT_EQ(g.x0_px, std::round(g.x0_px));
    EXPECT_EQ(g.y0_px, std::round(g.y0_px));
    left = std::min(left, g.x0_px), right = std::max(right, g.x1_px);
  }
  EXPECT_NEAR(0.5f * (left + right), 100.3f, 3.0f);
  EXPECT_EQ(decode_utf8("μ₁").size(), 2u);
}

TEST(RenderLayout, PanelWithWrongCellCountIsAnInputError) {
  PanelSpec spec;
  spec.row_labels = {"DD", "TT"};
  spec.column_labels = {"a", "b", "c"};
  std::vector<PanelCell> cells(5);
  EXPECT_THROW(layout_panel(fonts(), spec, cells), InputError);
  cells.resize(6);
  const Canvas c = layout_panel(fonts(), spec, cells);
  EXPECT_GT(c.width, 3 * spec.cell_px);
  EXPECT_GT(c.height, 2 * spec.cell_px);
}

// A 10 x 10 grid of small cells is one draw list (one pass), and stays readable: every column
// label and cell caption fits inside its cell and is set at 8 px or more, and the labels
// grow with the cell.
TEST(RenderLayout, TenByTenPanelIsOnePassWithLabelsThatFitTheirCells) {
  State s;
  s.grains = {make(0, 0, Shape::disk()), make(1, 0, Shape::disk())};
  s.arena = Arena{40, 22.5};
  PanelSpec spec;
  spec.title = "DD   φ₁/φ₂ = 1";
  for (int i = 0; i < 10; ++i) {
    spec.row_labels.push_back("P = " + std::to_string(i + 1) + " steps");
    spec.column_labels.push_back("base friction coefficient = 0." + std::to_string(i));
  }
  std::vector<PanelCell> cells(100, PanelCell{&s, nullptr, "⟨k₁⟩ = 1.00 · 10 clusters · seed 4"});
  auto sizes = [&](int cell_px, float& col_px, float& caption_px) {
    spec.cell_px = cell_px;
    const Canvas c = layout_panel(fonts(), spec, cells);
    EXPECT_GE(c.list.disks().size(), 200u) << "every cell in the one list";
    col_px = caption_px = 0;
    int captions = 0;
    for (const TextRun& t : c.list.texts()) {
      const float w = t.x_px.back() - t.x_px.front();
      if (t.utf8.rfind("base friction", 0) == 0) {
        EXPECT_LE(w, 0.95f * cell_px) << t.utf8;
        col_px = static_cast<float>(t.size_px);
      } else if (t.utf8.rfind("⟨k₁⟩", 0) == 0) {
        EXPECT_LE(w, 0.95f * cell_px) << t.utf8;
        caption_px = static_cast<float>(t.size_px);
        ++captions;
      }
    }
    EXPECT_EQ(captions, 100);
    EXPECT_GE(col_px, 8);
    EXPECT_GE(caption_px, 8);
  };
  float small_col, small_caption, large_col, large_caption;
  sizes(160, small_col, small_caption);
  sizes(440, large_col, large_caption);
  EXPECT_GT(large_col, small_col);
  EXPECT_GT(large_caption, small_caption);
}

}  // namespace
}  // namespace mg::render

namespace mg::render {
namespace {

// A panel's shared key shows each type in the shapes its cells hold: a disks-only panel has
// no triangle anywhere in its draw list (the key showed one per type), a panel with a
// triangle of type 1 in one cell has exactly one key triangle beside its grain.
TEST(RenderLayout, APanelKeyShowsOnlyTheShapesItsCellsHold) {
  State disks;
  disks.arena = Arena{40, 5};
  disks.grains = {make(0, 0, Shape::disk()), make(1, 0, Shape::disk())};
  disks.grains[0].type = 1, disks.grains[1].type = 2;
  PanelSpec spec;
  spec.row_labels = {"DD"};
  spec.column_labels = {"a", "b"};
  std::vector<PanelCell> cells(2, PanelCell{&disks, nullptr, ""});
  EXPECT_EQ(layout_panel(fonts(), spec, cells).list.triangles().size(), 0u);
  State mixed = disks;
  mixed.grains[0].shape = Shape::triangle();  // a type-1 triangle in the second cell
  cells[1].state = &mixed;
  EXPECT_EQ(layout_panel(fonts(), spec, cells).list.triangles().size(), 2u) << "the grain and its key swatch";
}

}  // namespace
}  // namespace mg::render

#include "analysis/analysis.hpp"
#include "render/page/gallery.hpp"

namespace mg::render {
namespace {

// A gallery draws each cluster zoomed to its own cell: a dimer's disks come out larger than
// those of a 12-grain chain beside it (one scale for all made a 7-grain cluster fill 5% of
// its cell); a category with no cluster gets a cell saying so; the key beneath names the
// types in the shapes drawn (disks only here: no triangle anywhere).
TEST(RenderLayout, AGalleryZoomsEachClusterToItsCellAndSaysWhatItDidNotFind) {
  State s;
  s.arena = Arena{40, 22.5};
  for (int k = 0; k < 12; ++k) s.grains.push_back(make(-10 + k, -10, Shape::disk()));
  s.grains.push_back(make(10, 10, Shape::disk()));
  s.grains.push_back(make(11, 10, Shape::disk()));
  for (std::size_t k = 0; k < s.grains.size(); ++k) s.grains[k].type = k % 2 ? 2 : 1;
  const analysis::Analysis a = analysis::analyse(s);
  ASSERT_EQ(a.clusters.size(), 2u);
  GallerySpec spec;
  const std::vector<GalleryItem> items = {{&s, &a, 0, "linear", "12 grains"},
                                          {&s, &a, 1, "dimer", "2 grains"},
                                          {nullptr, nullptr, -1, "square arrangement", "none found in these states"}};
  const Canvas c = layout_gallery(fonts(), spec, items);
  ASSERT_EQ(c.list.disks().size(), 14u + 2u) << "the grains, and a disk swatch per type in the key";
  float chain_px = 0, dimer_px = 0;
  for (const GrainInstance& g : c.list.disks()) {
    if (g.x_px < spec.cell_px + 20) chain_px = std::max(chain_px, g.size_px);              // first cell
    else if (g.x_px < 2 * spec.cell_px + 40) dimer_px = std::max(dimer_px, g.size_px);   // second cell
  }
  EXPECT_GT(dimer_px, 2 * chain_px) << "each cluster zoomed to its own cell";
  EXPECT_EQ(c.list.triangles().size(), 0u);
  bool said = false, keyed = false;
  for (const TextRun& t : c.list.texts()) {
    said = said || t.utf8 == "none found in these states";
    keyed = keyed || t.utf8.rfind("type 1", 0) == 0;
  }
  EXPECT_TRUE(said);
  EXPECT_TRUE(keyed);
}

}  // namespace
}  // namespace mg::render

namespace mg::render {
namespace {
// A polygon other than the triangle is drawn as filled triangles: the outline and the inset
// fill, each n - 2 triangles of a fan; its vertices land where the body frame puts them.
TEST(RenderLayout, PolygonsAreDrawnAsFilledOutlineAndFill) {
  State s;
  s.grains = {make(0, 0, Shape::regular(6))};
  RenderOptions o;
  o.legend = o.scale_bar = false;
  o.dipole_markers = o.headings = false;
  DrawList list;
  const WorldView v = add_scene(list, fonts(), s, nullptr, o, Rect{0, 0, 800, 600});
  const std::size_t floor = 3u * (s.arena.sides - 2);
  ASSERT_EQ(list.solids().size(), floor + 2 * 3u * 4u);
  // The heading adds a dot (a 12-gon fan of 10 triangles).
  o.headings = true;
  DrawList with_heading;
  add_scene(with_heading, fonts(), s, nullptr, o, Rect{0, 0, 800, 600});
  EXPECT_EQ(with_heading.solids().size(), list.solids().size() + 3u * 10u);
  EXPECT_TRUE(list.disks().empty() && list.triangles().empty());
  // Vertex 0 of the outline fan is the hexagon's vertex 0, on body +x at R.
  const SolidVertex& p = list.solids()[floor];
  EXPECT_NEAR(p.x_px - v.center_x_px, Shape::regular(6).circumradius_d() * v.px_per_d, 1e-3);
  EXPECT_NEAR(p.y_px, v.center_y_px, 1e-3);
}

// The type legend keys every type present, 1 to 3 here, each with its shapes.
TEST(RenderLayout, TypeLegendKeysEveryType) {
  State s;
  s.grains = {make(0, 0, Shape::disk()), make(2, 0, Shape::regular(4)), make(4, 0, Shape::regular(6))};
  for (int i = 0; i < 3; ++i) s.grains[static_cast<std::size_t>(i)].type = i + 1;
  s.grains[2].mu = 2;
  RenderOptions o;
  DrawList two, three;
  State paper = s;
  paper.grains.pop_back();
  const BoxSize b2 = add_legend(&two, fonts(), paper, nullptr, o, 0, 0, 14);
  const BoxSize b3 = add_legend(&three, fonts(), s, nullptr, o, 0, 0, 14);
  EXPECT_NEAR(b3.h / b2.h, 1.5, 1e-6);  // one row per type
}
}  // namespace
}  // namespace mg::render
