#include <gtest/gtest.h>

#include <regex>

#include "core/error.hpp"
#include "sweep/csv_table.hpp"
#include "sweep/figures.hpp"

namespace {
using namespace mg::sweep;

const char* kAggregate =
    "point,mixture,dipole_ratio,mix_ratio,point_hash,n,k1_mean,k1_sd,k1_se\n"
    "a,DD,1,0.053,h1,4,3.0,0.4,0.2\n"
    "b,DD,5,0.053,h2,4,4.5,0.2,0.1\n"
    "c,TD,1,1,h3,4,1.5,0.6,0.3\n";

// Figure 3 layout: one panel per phi_1/phi_2 (a = 0.053, b = 1), one curve per
// mixture; the band is mean -+ sd (or se) exactly as in the table.
TEST(SweepFigures, Figure3PanelsCurvesAndBandValues) {
  const CsvTable t = parse_csv(kAggregate, "agg.csv");
  const GnuplotFigure sd = figure3(t, {Band::Sd}, "f.dat", "f.png");
  // Two panels abreast on a page, placed by hand, and one key below them (figure_layout.hpp).
  EXPECT_NE(sd.script.find("set origin 0,"), std::string::npos);
  EXPECT_NE(sd.script.find("set origin 0.5,"), std::string::npos);
  EXPECT_NE(sd.script.find("set key center center horizontal"), std::string::npos);
  EXPECT_NE(sd.script.find("(a) φ_1/φ_2 = 0.053"), std::string::npos);
  EXPECT_NE(sd.script.find("(b) φ_1/φ_2 = 1"), std::string::npos);
  EXPECT_NE(sd.script.find("4 seeds per point; shaded: mean ± 1 sd over seeds"), std::string::npos);
  EXPECT_NE(sd.data.find("\n1 3 2.6 3.4 0.4 0.2 4\n5 4.5 4.3 4.7 0.2 0.1 4\n"), std::string::npos) << sd.data;
  EXPECT_NE(sd.data.find("\n1 1.5 0.9 2.1 0.6 0.3 4\n"), std::string::npos) << sd.data;
  const GnuplotFigure se = figure3(t, {Band::Se}, "f.dat", "f.png");
  EXPECT_NE(se.data.find("\n1 3 2.8 3.2 0.4 0.2 4\n"), std::string::npos) << se.data;
  EXPECT_NE(se.script.find("standard error"), std::string::npos);
}

// Two figures to be compared: a heading names the model before the figure's own heading,
// underscores kept literal, and a control character (a newline would end the gnuplot
// command) is refused before gnuplot runs; each panel's y axis follows its own data (its
// highest band times 1.1, up to a half; the key is below the panels) unless a top is given
// for all; the default band is the standard error of the mean (the paper's caption).
TEST(SweepFigures, HeadingAndYAxisTopForFiguresSetSideBySide) {
  const CsvTable t = parse_csv(kAggregate, "agg.csv");
  Figure3Options options;
  options.heading = "authors_lean model";
  const GnuplotFigure f = figure3(t, options, "f.dat", "f.png");
  // The heading, its lines joined again (it is broken at spaces to fit the printed width).
  const std::string joined = std::regex_replace(f.script, std::regex("'\\.\"\\\\n\"\\.'"), " ");
  EXPECT_NE(joined.find("title 'authors\\_lean model: ⟨k_1⟩ against μ_1/μ_2 (4 seeds per point;"), std::string::npos)
      << f.script;
  EXPECT_EQ(figure3(t, {Band::Sd}, "f.dat", "f.png").script.find(": ⟨k_1⟩ against"), std::string::npos);
  EXPECT_NE(joined.find("shaded: mean ± 1 standard error of the mean"), std::string::npos) << "the default band";
  const auto a = f.script.find("(a) φ_1/φ_2 = 0.053"), b = f.script.find("(b) φ_1/φ_2 = 1");
  ASSERT_LT(a, b);
  EXPECT_EQ(f.script.find("set yrange [0:5.5]\n", a), f.script.find("set yrange", a))
      << "panel (a): 1.1 x (4.5 + 0.1) = 5.06, up to a half";
  EXPECT_EQ(f.script.find("set yrange [0:2]\n", b), f.script.find("set yrange", b))
      << "panel (b): 1.1 x (1.5 + 0.3) = 1.98, up to a half";
  options.ymax = 9;
  EXPECT_NE(figure3(t, options, "f.dat", "f.png").script.find("set yrange [0:9]\n"), std::string::npos);
  options.heading = "two\nlines";
  EXPECT_THROW(figure3(t, options, "f.dat", "f.png"), mg::InputError);
}

TEST(SweepFigures, MissingColumnIsAnInputError) {
  const CsvTable t = parse_csv("point,mixture\nx,DD\n", "bad.csv");
  EXPECT_THROW(figure3(t, {Band::Sd}, "f.dat", "f.png"), mg::InputError);
}

}  // namespace

namespace {
// A mean or an axis value of nan is refused naming the file, line and column (it was drawn
// as a gap); a spread of nan, what a one-seed point has, is drawn without its band.
TEST(SweepFigures, ANanMeanIsRefusedANanSpreadIsNot) {
  using namespace mg::sweep;
  const char* header = "point,mixture,dipole_ratio,mix_ratio,point_hash,n,k1_mean,k1_sd,k1_se\n";
  const CsvTable bad = parse_csv(std::string(header) + "a,DD,1,0.053,h1,1,nan,nan,nan\n", "agg.csv");
  try {
    figure3(bad, {}, "f.dat", "f.png");
    ADD_FAILURE() << "a nan mean was drawn";
  } catch (const mg::InputError& e) {
    EXPECT_STREQ(e.what(), "agg.csv:2: k1_mean: not a finite number (nan)");
  }
  const CsvTable one_seed = parse_csv(std::string(header) + "a,DD,1,0.053,h1,1,3,nan,nan\n", "agg.csv");
  EXPECT_NO_THROW(figure3(one_seed, {}, "f.dat", "f.png"));
}
}  // namespace
