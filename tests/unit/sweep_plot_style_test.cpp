// One visual grammar for the plots (sweep/plot_style.hpp, docs/figures.md), and plots that
// survive colour-blindness and greyscale: colour distances under Machado et al. (2009)
// full-severity deuteranopia, protanopia and tritanopia and in greyscale (cvd_support.hpp),
// CIE 1976 Delta E, margin 15.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>
#include <vector>

#include "cvd_support.hpp"
#include "sweep/csv_table.hpp"
#include "sweep/figures.hpp"
#include "sweep/plot_style.hpp"

namespace mg::sweep {
namespace {

// Delta E 15: two colours a reader names differently at a glance (2.3 is a just noticeable
// difference); the palette's closest pair measures 20.3 (blue against red, in greyscale).
constexpr double kMarginDeltaE = 15;

struct Series {
  std::string title, color, dash;
  int point_type;
};

// The titled curves of a gnuplot script ("... lc rgb '#...' pt N dt D title '...'").
std::vector<Series> titled_series(const std::string& script) {
  const std::regex re("lc rgb '(#[0-9A-Fa-f]{6})' pt ([0-9]+) dt ([^ ]+) title '([^']*)'");
  std::vector<Series> out;
  std::set<std::string> seen;
  for (auto it = std::sregex_iterator(script.begin(), script.end(), re); it != std::sregex_iterator(); ++it)
    if (seen.insert((*it)[4]).second) out.push_back({(*it)[4], (*it)[1], (*it)[3], std::stoi((*it)[2])});
  return out;
}

// Every two series differ by the colour margin in all four visions, or in marker and dash.
void expect_pairwise_distinct(const std::vector<Series>& series, std::size_t expected_count) {
  ASSERT_EQ(series.size(), expected_count);
  for (std::size_t i = 0; i < series.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const Series &a = series[i], &b = series[j];
      const auto worst = mg::testing::worst_case(mg::testing::linear_rgb(a.color), mg::testing::linear_rgb(b.color));
      const bool shapes_differ = a.point_type != b.point_type && a.dash != b.dash;
      EXPECT_TRUE(worst.delta_e >= kMarginDeltaE || shapes_differ)
          << a.title << " against " << b.title << ": Delta E " << worst.delta_e << " under " << worst.vision
          << ", pt " << a.point_type << "/" << b.point_type << ", dt " << a.dash << "/" << b.dash;
    }
}

const std::vector<std::string> kMixtures4 = {"DD", "TT", "DT", "TD"};

TEST(SweepPlotStyle, MixtureColoursStayApartUnderSimulatedDeficienciesAndGreyscale) {
  for (std::size_t i = 0; i < kMixtures4.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const std::string a = mixture_style(kMixtures4[i]).color, b = mixture_style(kMixtures4[j]).color;
      const auto worst = mg::testing::worst_case(mg::testing::linear_rgb(a), mg::testing::linear_rgb(b));
      EXPECT_GE(worst.delta_e, kMarginDeltaE) << a << " against " << b << " under " << worst.vision;
    }
}

// The type colours (blue #0072B2, vermillion #D55E00 of the snapshots) are for types alone:
// every mixture colour is at least the margin away from both in normal vision.
TEST(SweepPlotStyle, NoMixtureWearsATypeColour) {
  for (const auto& m : kMixtures4)
    for (const std::string type : {"#0072B2", "#D55E00"}) {
      const double d = mg::testing::delta_e(mg::testing::linear_rgb(mixture_style(m).color), mg::testing::linear_rgb(type));
      EXPECT_GE(d, kMarginDeltaE) << m << " " << mixture_style(m).color << " against type colour " << type;
    }
}

// Levels of a second variable: greys (no hue), lighter with every level, neighbours at least
// Delta E 10 apart for up to 6 levels (L* 15 to 70 in 5 steps of 11), each with its own open
// marker and dash, none a mixture's marker.
TEST(SweepPlotStyle, LevelsAreGreysThatLightenWithMarkersAndDashesOfTheirOwn) {
  for (int n = 2; n <= kDistinctLevels; ++n)
    for (int k = 0; k < n; ++k) {
      const SeriesStyle s = level_style(k, n);
      EXPECT_EQ(s.color.substr(1, 2), s.color.substr(3, 2)) << s.color;
      EXPECT_EQ(s.color.substr(1, 2), s.color.substr(5, 2)) << s.color;
      for (const auto& m : kMixtures4) EXPECT_NE(s.point_type, mixture_style(m).point_type);
      if (k == 0) continue;
      const SeriesStyle prev = level_style(k - 1, n);
      EXPECT_GE(mg::testing::delta_e(mg::testing::linear_rgb(s.color), mg::testing::linear_rgb(prev.color)), 10)
          << prev.color << " -> " << s.color << " (" << n << " levels)";
      EXPECT_GT(s.color, prev.color);
      for (int j = 0; j < k; ++j) {
        EXPECT_NE(s.point_type, level_style(j, n).point_type);
        EXPECT_NE(s.dash, level_style(j, n).dash);
      }
    }
}

// The test's own yardstick: the old Figure 3 colours (matplotlib's tab10 blue, red, green,
// purple) fail it, as measured when these colours were replaced (DD against TD about 8 under deuteranopia).
TEST(SweepPlotStyle, TheOldFigureColoursFailTheMargin) {
  const auto worst = mg::testing::worst_case(mg::testing::linear_rgb("#1f77b4"), mg::testing::linear_rgb("#9467bd"));
  EXPECT_LT(worst.delta_e, kMarginDeltaE);
}

std::string aggregate_rows(const std::vector<std::string>& mixtures, const std::vector<int>& periods) {
  std::string csv = "point,mixture,dipole_ratio,mix_ratio,propulsion.period_steps,point_hash,n,k1_mean,k1_sd,k1_se\n";
  int id = 0;
  for (const auto& m : mixtures)
    for (int p : periods)
      for (int mu : {1, 5}) {
        const std::string i = std::to_string(id++);
        csv += "p" + i + "," + m + "," + std::to_string(mu) + ",0.333," + std::to_string(p) + ",h" + i +
               ",4,2.0,0.2,0.1\n";
      }
  return csv;
}

TEST(SweepPlotStyle, Figure3SeriesAreDistinctForFourMixtures) {
  const CsvTable t = parse_csv(aggregate_rows({"DD", "TT", "DT", "TD"}, {5}), "agg.csv");
  const auto series = titled_series(figure3(t, {}, "f.dat", "f.png").script);
  expect_pairwise_distinct(series, 4);
  EXPECT_EQ(series[2].title, "DT (disk + triangle)");  // the legend explains the code
  for (std::size_t k = 0; k < 4; ++k) {  // each mixture in its own style
    const SeriesStyle want = mixture_style(kMixtures4[k]);
    EXPECT_EQ(series[k].color, want.color);
    EXPECT_EQ(series[k].point_type, want.point_type);
    EXPECT_EQ(series[k].dash, want.dash);
  }
}

// A mixture looks the same in every figure: TT alone with DT is drawn as TT among all four
// (its colour, marker and dash do not depend on which curves share the figure).
TEST(SweepPlotStyle, AMixtureHasOneStyleWhateverElseIsInTheFigure) {
  const auto two = titled_series(figure3(parse_csv(aggregate_rows({"TT", "DT"}, {5}), "agg.csv"), {}, "f.dat", "f.png").script);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].title, "TT (triangle + triangle)");
  EXPECT_EQ(two[0].color, mixture_style("TT").color);
  EXPECT_EQ(two[0].point_type, mixture_style("TT").point_type);
  EXPECT_EQ(two[0].dash, mixture_style("TT").dash);
}

TEST(SweepPlotStyle, Figure3SeriesAreDistinctForOneMixtureAndFivePeriods) {
  const CsvTable t = parse_csv(aggregate_rows({"DD"}, {1, 5, 10, 20, 40}), "agg.csv");
  const auto series = titled_series(figure3(t, {}, "f.dat", "f.png").script);
  expect_pairwise_distinct(series, 5);
  EXPECT_EQ(series[0].title, "P = 1 step");
  EXPECT_EQ(series[1].title, "P = 5 steps");
  for (std::size_t k = 0; k < series.size(); ++k)  // a second variable in levels, not mixture colours
    EXPECT_EQ(series[k].color, level_style(static_cast<int>(k), 5).color) << series[k].title;
}

TEST(SweepPlotStyle, Figure3SeriesAreDistinctForTwoMixturesAndThreePeriods) {
  const CsvTable t = parse_csv(aggregate_rows({"TT", "DT"}, {1, 5, 10}), "agg.csv");
  expect_pairwise_distinct(titled_series(figure3(t, {}, "f.dat", "f.png").script), 6);
}

TEST(SweepPlotStyle, ClusterSizeSeriesAreDistinctForFiveDipoleRatios) {
  std::string csv = "mixture,dipole_ratio,mix_ratio,point_hash,size,grain_fraction,clusters_per_run,n\n";
  for (int mu = 1; mu <= 5; ++mu)
    for (int size : {1, 2, 3}) csv += "DD," + std::to_string(mu) + ",1,h,"  + std::to_string(size) + ",0.1,2,4\n";
  const CsvTable t = parse_csv(csv, "sizes.csv");
  expect_pairwise_distinct(titled_series(cluster_size_figure(t, PlotFormat::Png, "s.dat", "s.png").script), 5);
  // A heading names the model before the figure's own (as for Figure 3).
  EXPECT_NE(cluster_size_figure(t, PlotFormat::Png, "s.dat", "s.png", "clean model").script.find(
                "title 'clean model: Fraction of grains in clusters of size s"),
            std::string::npos);
}

}  // namespace
}  // namespace mg::sweep
