#pragma once
// A polygon grain other than the triangle, drawn from filled triangles (docs/rendering.md):
// the outline ring in the outline colour, the shape moved in by the ring's width in the fill
// colour, the heading as a dot on body +x and the dipole sign as bars, upright. Disks and
// triangles have their own shaders.

#include "render/draw_list.hpp"
#include "scene/shape.hpp"

namespace mg::render {

// `g` gives the centre, screen angle of body +x, colours, outline width and marker; the
// shape is drawn at `px_per_d` pixels per d.
void add_polygon_grain(DrawList& out, const Shape& shape, const GrainInstance& g, double px_per_d);

}  // namespace mg::render
