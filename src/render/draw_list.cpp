#include "render/draw_list.hpp"

namespace mg::render {

void DrawList::add_solid_triangle(const SolidVertex& a, const SolidVertex& b, const SolidVertex& c) {
  push(Kind::Solid, solids_, a);
  push(Kind::Solid, solids_, b);
  push(Kind::Solid, solids_, c);
}

void DrawList::add_rect(const Rect& r, const Rgba& color) { add_gradient_rect(r, color, color); }

void DrawList::add_gradient_rect(const Rect& r, const Rgba& left, const Rgba& right) {
  const SolidVertex tl{r.x, r.y, left}, bl{r.x, r.bottom(), left};
  const SolidVertex tr{r.right(), r.y, right}, br{r.right(), r.bottom(), right};
  add_solid_triangle(tl, tr, br);
  add_solid_triangle(tl, br, bl);
}

void DrawList::add_convex_polygon(const std::vector<SolidVertex>& v) {
  for (std::size_t i = 1; i + 1 < v.size(); ++i) add_solid_triangle(v[0], v[i], v[i + 1]);
}

void DrawList::set_clip(const Rect& r) {
  commands_.push_back({Kind::Clip, static_cast<int>(clips_.size()), 1});
  clips_.push_back(r);
}

void DrawList::reset_clip() { set_clip(Rect{0, 0, -1, -1}); }

void DrawList::clear() {
  clips_.clear();
  disks_.clear();
  triangles_.clear();
  segments_.clear();
  solids_.clear();
  glyphs_.clear();
  texts_.clear();
  commands_.clear();
}

}  // namespace mg::render
