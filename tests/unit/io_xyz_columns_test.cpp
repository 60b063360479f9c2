// The XYZ reader finds a state's columns by name (docs/file-formats.md): another program's
// column order and extra columns read the same state; angle comes from the quaternion when
// only that is given; a missing or mistyped needed column is one line naming it.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "io/xyz.hpp"

namespace {
const std::string kComment = " Time=0.5 step=500 arena_sides=40 arena_circumradius_d=5\n";

std::string message_of(const std::string& text) {
  try {
    mg::io::read_xyz_text(text, "s.xyz");
  } catch (const mg::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(XyzColumns, AnotherOrderWithForeignColumnsReadsTheSameState) {
  mg::State s;
  s.arena.sides = 40;
  s.arena.circumradius_d = 5;
  s.time_s = 0.5;
  s.step = 500;
  mg::Grain g;
  g.type = 2, g.shape = mg::Shape::triangle(), g.mu = -1, g.x_d = 1.25, g.y_d = -0.5, g.angle_rad = 0.75;
  g.vx_dps = 0.125, g.vy_dps = -2, g.omega_radps = 3;
  s.grains = {g};
  std::ostringstream own;
  mg::io::write_xyz_frame(own, s, {{4}, {2}});
  // As ASE writes it: species and pos first, then the rest, with a column of its own.
  const std::string ase = "1\nProperties=species:S:1:pos:R:3:masses:R:1:velo:R:3:shape:S:1:angle:R:1:mu:R:1:"
                          "cluster:I:1:degree:I:1:omega:R:1" + kComment +
                          "type2 1.25 -0.5 0 7 0.125 -2 0 triangle 0.75 -1 4 2 3\n";
  mg::io::GrainLabels a, b;
  const mg::State x = mg::io::read_xyz_text(own.str(), "own.xyz", &a);
  const mg::State y = mg::io::read_xyz_text(ase, "ase.xyz", &b);
  ASSERT_EQ(y.grains.size(), 1u);
  const mg::Grain &p = x.grains[0], &q = y.grains[0];
  EXPECT_EQ(p.type, q.type);
  EXPECT_EQ(p.shape, q.shape);
  EXPECT_EQ(p.mu, q.mu);
  EXPECT_EQ(p.x_d, q.x_d);
  EXPECT_EQ(p.y_d, q.y_d);
  EXPECT_EQ(p.angle_rad, q.angle_rad);
  EXPECT_EQ(p.vx_dps, q.vx_dps);
  EXPECT_EQ(p.vy_dps, q.vy_dps);
  EXPECT_EQ(p.omega_radps, q.omega_radps);
  EXPECT_EQ(a.cluster, b.cluster);
  EXPECT_EQ(a.degree, b.degree);
  EXPECT_EQ(y.step, 500);
}

TEST(XyzColumns, OnlyTheNeededColumnsAndAQuaternion) {
  const double angle = 2.5;
  std::ostringstream line;
  line.precision(17);
  line << "type1 0 0 0 0 0 " << std::sin(angle / 2) << " " << std::cos(angle / 2) << " disk 3\n";
  mg::io::GrainLabels labels;
  const mg::State s = mg::io::read_xyz_text(
      "1\nProperties=species:S:1:pos:R:3:orientation:R:4:shape:S:1:mu:R:1" + kComment + line.str(), "s.xyz", &labels);
  EXPECT_NEAR(s.grains[0].angle_rad, angle, 1e-12);
  EXPECT_EQ(s.grains[0].vx_dps, 0);
  EXPECT_EQ(labels.cluster, std::vector<int>{-1});
  EXPECT_EQ(labels.degree, std::vector<int>{0});
}

TEST(XyzColumns, AMissingOrMistypedColumnIsNamed) {
  EXPECT_EQ(message_of("1\nProperties=species:S:1:pos:R:3:shape:S:1:mu:R:1" + kComment + "type1 0 0 0 disk 3\n"),
            "s.xyz:2: Properties= lacks angle:R:1 or orientation:R:4 (a magrains state needs type, pos, shape, "
            "mu and angle or orientation; docs/file-formats.md)");
  EXPECT_EQ(message_of("1\nProperties=species:S:1:pos:R:2:shape:S:1:mu:R:1:angle:R:1" + kComment),
            "s.xyz:2: Properties= column pos must be pos:R:3, got pos:R:2");
  EXPECT_EQ(message_of("1\nProperties=species:S:1:pos:R" + kComment),
            "s.xyz:2: Properties= must be name:type:count triples, got \"species:S:1:pos:R\"");
  EXPECT_EQ(message_of("1\nProperties=species:S:1:pos:Q:3" + kComment),
            "s.xyz:2: Properties= entry pos:Q:3 is not name:R|I|S|L:count");
  // A column named twice is refused: the last pos used to win silently.
  EXPECT_EQ(message_of("1\nProperties=species:S:1:pos:R:3:pos:R:3:shape:S:1:mu:R:1:angle:R:1" + kComment),
            "s.xyz:2: Properties= names column pos twice");
}

// The grain type is the `type` column, which magrains writes (ASE reads it as a plain array,
// OVITO maps it to Particle Type). A file ASE writes back carries its chemical symbols in
// `species` ("X") beside it: type wins. Files of before, with type1/type2 in `species`, still read.
TEST(XyzColumns, TypeColumnIsTheGrainTypeAndOldSpeciesFilesStillRead) {
  mg::State s;
  s.arena.sides = 40;
  s.arena.circumradius_d = 5;
  mg::Grain g;
  g.type = 2, g.shape = mg::Shape::disk(), g.mu = -1;
  s.grains = {g};
  std::ostringstream own;
  mg::io::write_xyz_frame(own, s);
  EXPECT_NE(own.str().find("Properties=id:I:1:type:S:1:pos:R:3:"), std::string::npos) << own.str();
  EXPECT_EQ(own.str().find("species"), std::string::npos) << own.str();
  const std::string by_ase = "1\nProperties=species:S:1:pos:R:3:type:S:1:shape:S:1:mu:R:1:angle:R:1" + kComment +
                             "X 0 0 0 type2 disk -1 0\n";
  EXPECT_EQ(mg::io::read_xyz_text(by_ase, "ase.xyz").grains.at(0).type, 2);
  const std::string old = "1\nProperties=species:S:1:pos:R:3:shape:S:1:mu:R:1:angle:R:1" + kComment +
                          "type2 0 0 0 disk -1 0\n";
  EXPECT_EQ(mg::io::read_xyz_text(old, "old.xyz").grains.at(0).type, 2);
  EXPECT_EQ(message_of("1\nProperties=species:S:1:pos:R:3:type:S:1:shape:S:1:mu:R:1:angle:R:1" + kComment +
                       "type1 0 0 0 X disk -1 0\n"),
            "s.xyz:3: type must be type1 to type8, got \"X\"");
}
