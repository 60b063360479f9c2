// XYZ states with any shapes (docs/file-formats.md): regular polygons and sized disks by
// their shape name and radius, other convex polygons by their vertex columns; the paper's
// grains keep exactly the columns of before.
#include <gtest/gtest.h>

#include <sstream>

#include "core/error.hpp"
#include "io/xyz.hpp"

using namespace mg;

namespace {
State mixed_state() {
  State s;
  s.arena = Arena{40, 22.5};
  const std::vector<geometry::Vec2> quad = {{0, 0}, {1, 0}, {1.2, 0.6}, {0, 0.8}};
  const Shape shapes[] = {Shape::disk(1.4), Shape::regular(4), Shape::regular_circumradius(6, 0.7), Shape::polygon(quad),
                          Shape::triangle()};
  int i = 0;
  for (const Shape& sh : shapes) {
    Grain g;
    g.type = 1 + i % 3;
    g.shape = sh;
    g.x_d = 2.0 * i, g.y_d = -1.5, g.angle_rad = 0.3 * i, g.mu = i % 2 ? -1.5 : 2;
    s.grains.push_back(g);
    ++i;
  }
  return s;
}
}  // namespace

// Every shape reads back: disks and regular polygons exactly (name and circumradius), the
// quadrilateral's vertices within 1e-12 d (recentred on its centroid), types 1 to 3.
TEST(XyzShapes, EveryShapeReadsBack) {
  const State s = mixed_state();
  std::ostringstream os;
  io::write_xyz_frame(os, s);
  EXPECT_NE(os.str().find("vertex_x:R:8:vertex_y:R:8"), std::string::npos);
  EXPECT_NE(os.str().find(" polygon4 "), std::string::npos);
  const State back = io::read_xyz_text(os.str(), "mixed.xyz");
  ASSERT_EQ(back.grains.size(), s.grains.size());
  for (std::size_t i = 0; i < s.grains.size(); ++i) {
    const Shape &a = s.grains[i].shape, &b = back.grains[i].shape;
    EXPECT_EQ(back.grains[i].type, s.grains[i].type);
    EXPECT_EQ(b.sides(), a.sides()) << i;
    EXPECT_EQ(b.is_regular(), a.is_regular()) << i;
    EXPECT_NEAR(b.circumradius_d(), a.circumradius_d(), 1e-12) << i;
    EXPECT_NEAR(b.area_d2(), a.area_d2(), 1e-12) << i;
    for (int j = 0; j < a.sides(); ++j) {
      EXPECT_NEAR(b.vertex_d(j).x, a.vertex_d(j).x, 1e-12) << i << " " << j;
      EXPECT_NEAR(b.vertex_d(j).y, a.vertex_d(j).y, 1e-12) << i << " " << j;
    }
  }
  // The paper's grains are their own unit shapes, bit for bit.
  EXPECT_EQ(back.grains[4].shape, Shape::triangle());
}

// A state of disks and triangles only has the columns of before, no vertex columns.
TEST(XyzShapes, PaperGrainsKeepTheOldColumns) {
  State s = mixed_state();
  s.grains = {s.grains[4]};
  std::ostringstream os;
  io::write_xyz_frame(os, s);
  EXPECT_NE(os.str().find("Properties=id:I:1:type:S:1:pos:R:3:orientation:R:4:radius:R:1:shape:S:1:mu:R:1:cluster:I:1:"
                          "degree:I:1:velo:R:3:omega:R:1:angle:R:1 "),
            std::string::npos);
}

// polygon<n> without vertex columns, and vertex columns that are not a polygon, are refused.
TEST(XyzShapes, PolygonsNeedTheirVertices) {
  const std::string head =
      "1\nLattice=\"45 0 0 0 45 0 0 0 1\" Properties=type:S:1:pos:R:3:shape:S:1:mu:R:1:angle:R:1 Time=0 step=0 "
      "arena_sides=40 arena_circumradius_d=22.5\n";
  EXPECT_THROW(io::read_xyz_text(head + "type1 0 0 0 polygon4 1 0\n", "x.xyz"), InputError);
  try {
    io::read_xyz_text(head + "type9 0 0 0 disk 1 0\n", "x.xyz");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("type1 to type8"), std::string::npos);
  }
}
