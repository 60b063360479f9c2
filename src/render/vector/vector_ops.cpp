#include "render/vector/vector_ops.hpp"

#include <algorithm>
#include <cmath>

namespace mg::render {
namespace {

constexpr float kThirdTurn_rad = 2.0943951f;

// The colour of the dipole sign and heading mark over a fill: white on dark fills,
// near-black on light ones, at 92 % (shaders/grain.frag).
Rgba mark_color(const Rgba& fill) {
  const float luma = 0.299f * fill.r + 0.587f * fill.g + 0.114f * fill.b;
  return luma > 0.62f ? Rgba{0.12f, 0.12f, 0.12f, 0.92f} : Rgba{1, 1, 1, 0.92f};
}

VectorOp circle(float x, float y, float r, const Rgba& c) {
  VectorOp op;
  op.kind = VectorOp::Kind::Circle;
  op.points = {{x, y}};
  op.radius = r;
  op.color = c;
  return op;
}

// Appends a ring: the rectangle of half extents (along, across) about (x, y), turned by `angle`.
void add_box(VectorOp& op, float x, float y, float along, float across, float angle) {
  const float c = std::cos(angle), s = std::sin(angle);
  for (auto [u, v] : {std::pair{-along, -across}, {along, -across}, {along, across}, {-along, across}})
    op.points.push_back({x + u * c - v * s, y + u * s + v * c});
  op.ring_sizes.push_back(4);
}

// Vertex j of a triangle of circumradius r at screen angle `angle` (grain.vert's order).
VectorPoint triangle_vertex(const GrainInstance& g, float r, int j) {
  const float a = g.angle_rad - kThirdTurn_rad * static_cast<float>(j);
  return {g.x_px + r * std::cos(a), g.y_px + r * std::sin(a)};
}

VectorOp triangle(const GrainInstance& g, float r, const Rgba& c) {
  VectorOp op;
  op.color = c;
  for (int j = 0; j < 3; ++j) op.points.push_back(triangle_vertex(g, r, j));
  op.ring_sizes = {3};
  return op;
}

void add_grain(std::vector<VectorOp>& ops, const GrainInstance& g, bool is_disk) {
  const float inradius = 0.5f * g.size_px;  // triangle
  if (is_disk) {
    ops.push_back(circle(g.x_px, g.y_px, g.size_px, g.outline));
    ops.push_back(circle(g.x_px, g.y_px, std::max(0.0f, g.size_px - g.outline_px), g.fill));
  } else {
    // The fill is the triangle whose edges lie outline_px inside the grain's.
    ops.push_back(triangle(g, g.size_px, g.outline));
    ops.push_back(triangle(g, g.size_px * std::max(0.0f, inradius - g.outline_px) / inradius, g.fill));
  }
  const Rgba ink = mark_color(g.fill);
  if (g.marker != 0) {
    const float half_len = is_disk ? 0.38f * g.size_px : 0.5f * inradius;
    const float half_thick = std::max(0.17f * half_len, 0.6f);
    VectorOp sign;
    sign.color = ink;
    add_box(sign, g.x_px, g.y_px, half_len, half_thick, 0);
    if (g.marker > 0) add_box(sign, g.x_px, g.y_px, half_thick, half_len, 0);
    ops.push_back(std::move(sign));
  }
  if (g.heading != 0) {
    const float c = std::cos(g.angle_rad), s = std::sin(g.angle_rad);
    // A dot on the axis: disk 0.68 R out, radius 0.13 R; triangle 0.55 circumradii out
    // (toward vertex 0), radius 0.1 circumradii.
    const float r = g.size_px, at = is_disk ? 0.68f : 0.55f, size = is_disk ? 0.13f : 0.1f;
    ops.push_back(circle(g.x_px + at * r * c, g.y_px + at * r * s, size * r, ink));
  }
}

// Consecutive triangles of one colour become one polygon (no seams between them); a
// triangle with colours varying along x (add_gradient_rect) becomes a shaded one.
void add_solids(std::vector<VectorOp>& ops, const std::vector<SolidVertex>& v, int first, int count) {
  VectorOp* open = nullptr;
  for (int t = first; t + 2 < first + count; t += 3) {
    const SolidVertex* tri = &v[static_cast<std::size_t>(t)];
    const bool uniform = tri[0].color == tri[1].color && tri[1].color == tri[2].color;
    if (uniform && open && open->color == tri[0].color && !open->gradient) {
      for (int k = 0; k < 3; ++k) open->points.push_back({tri[k].x_px, tri[k].y_px});
      open->ring_sizes.push_back(3);
      continue;
    }
    VectorOp op;
    op.color = tri[0].color;
    for (int k = 0; k < 3; ++k) op.points.push_back({tri[k].x_px, tri[k].y_px});
    op.ring_sizes = {3};
    if (!uniform) {
      const auto [lo, hi] = std::minmax_element(tri, tri + 3, [](const SolidVertex& a, const SolidVertex& b) {
        return a.x_px < b.x_px;
      });
      op.gradient = true;
      op.gradient_x0 = lo->x_px;
      op.gradient_x1 = hi->x_px;
      op.color = lo->color;
      op.color_right = hi->color;
    }
    ops.push_back(std::move(op));
    open = uniform ? &ops.back() : nullptr;
  }
}

}  // namespace

std::vector<VectorOp> vector_ops(const DrawList& list) {
  std::vector<VectorOp> ops;
  std::size_t next_text = 0;
  const auto& texts = list.texts();
  for (const DrawList::Command& c : list.commands()) {
    switch (c.kind) {
      case DrawList::Kind::Disk:
      case DrawList::Kind::Triangle: {
        const bool is_disk = c.kind == DrawList::Kind::Disk;
        const auto& grains = is_disk ? list.disks() : list.triangles();
        for (int i = c.first; i < c.first + c.count; ++i) add_grain(ops, grains[static_cast<std::size_t>(i)], is_disk);
        break;
      }
      case DrawList::Kind::Segment:
        for (int i = c.first; i < c.first + c.count; ++i) {
          const SegmentInstance& s = list.segments()[static_cast<std::size_t>(i)];
          VectorOp op;
          op.kind = VectorOp::Kind::Line;
          op.points = {{s.x0_px, s.y0_px}, {s.x1_px, s.y1_px}};
          op.radius = s.half_width_px;
          op.color = s.color;
          ops.push_back(std::move(op));
        }
        break;
      case DrawList::Kind::Solid:
        add_solids(ops, list.solids(), c.first, c.count);
        break;
      case DrawList::Kind::Glyph:
        // The text runs whose quads this command draws.
        while (next_text < texts.size() && texts[next_text].first_glyph < c.first + c.count) {
          const TextRun& t = texts[next_text++];
          if (t.glyph_count == 0 || t.first_glyph < c.first) continue;
          VectorOp op;
          op.kind = VectorOp::Kind::Text;
          op.text = &t;
          op.color = t.color;
          ops.push_back(std::move(op));
        }
        break;
      case DrawList::Kind::Clip: {
        VectorOp op;
        op.kind = VectorOp::Kind::Clip;
        op.clip = list.clips()[static_cast<std::size_t>(c.first)];
        ops.push_back(std::move(op));
        break;
      }
    }
  }
  std::erase_if(ops, [](const VectorOp& op) {
    return op.kind != VectorOp::Kind::Clip && op.color.a <= 0 && (!op.gradient || op.color_right.a <= 0);
  });
  return ops;
}

}  // namespace mg::render
