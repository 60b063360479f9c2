// Weak answers of the hostile pass: a CRLF state file reads as written (a regression), a
// message quoting binary input shows its bytes escaped ("\x8b"), never raw, keeping UTF-8,
// and an infinite number in a table is refused naming its line (nan, an undefined spread,
// is what the tables write and stays accepted).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "io/xyz.hpp"
#include "sweep/csv_table.hpp"

namespace {

mg::State two_frame_state() {
  mg::State s;
  s.arena.sides = 40;
  s.arena.circumradius_d = 22.5;
  s.time_s = 0.25;
  s.step = 250;
  mg::Grain g;
  g.x_d = 1.5, g.y_d = -2, g.angle_rad = 0.5;
  s.grains = {g, g};
  s.grains[1].x_d = -3;
  return s;
}

TEST(HardeningWeak, CrlfStateFileReadsTheSameStateAsLf) {
  std::ostringstream lf;
  mg::io::write_xyz_frame(lf, two_frame_state());
  std::string crlf;
  for (const char c : lf.str()) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const mg::State a = mg::io::read_xyz_text(lf.str(), "lf.xyz");
  mg::State b;
  ASSERT_NO_THROW(b = mg::io::read_xyz_text(crlf, "crlf.xyz"));
  EXPECT_EQ(b.arena.circumradius_d, 22.5);
  ASSERT_EQ(b.grains.size(), a.grains.size());
  for (std::size_t i = 0; i < a.grains.size(); ++i) {
    EXPECT_EQ(b.grains[i].x_d, a.grains[i].x_d);
    EXPECT_EQ(b.grains[i].angle_rad, a.grains[i].angle_rad);
  }
}

TEST(HardeningWeak, BinaryBytesInAMessageAreEscapedAndUtf8IsKept) {
  EXPECT_EQ(mg::one_line("got \"\x1f\x8b\x08\""), "got \"\\x1f\\x8b\\x08\"");
  EXPECT_EQ(mg::one_line("\xff\xfe[scene]"), "\\xff\\xfe[scene]");
  EXPECT_EQ(mg::one_line("\xc3\x28"), "\\xc3(");     // a truncated two-byte character
  EXPECT_EQ(mg::one_line("\xc0\xaf"), "\\xc0\\xaf");  // an overlong '/'
  EXPECT_EQ(mg::one_line("μ₁/μ₂ = 1 ⟨k₁⟩"), "μ₁/μ₂ = 1 ⟨k₁⟩");
  const std::string once = mg::one_line("\x8b\n\xe2\x82");
  EXPECT_EQ(mg::one_line(once), once);  // idempotent
}

TEST(HardeningWeak, InfiniteNumberInATableIsRefusedNamingItsLineNanIsNot) {
  const auto t = mg::sweep::parse_csv("x,y\n1,nan\ninf,2\n-1e999,3\n", "agg.csv");
  EXPECT_TRUE(std::isnan(t.number(0, 1)));
  try {
    (void)t.number(1, 0);
    ADD_FAILURE() << "inf was taken";
  } catch (const mg::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "agg.csv:3: x: not a finite number (inf)");
  }
  EXPECT_THROW((void)t.number(2, 0), mg::InputError);
}

}  // namespace
