// Plots that survive colour-blindness and greyscale (docs/sweeps.md, "Plots"): colour
// distances under Machado et al. (2009) full-severity deuteranopia, protanopia and
// tritanopia and in greyscale (cvd_support.hpp), CIE 1976 Delta E, margin 15.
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

TEST(SweepPlotStyle, PaletteColoursStayApartUnderSimulatedDeficienciesAndGreyscale) {
  for (int i = 0; i < kPaletteColors; ++i)
    for (int j = 0; j < i; ++j) {
      const auto worst = mg::testing::worst_case(mg::testing::linear_rgb(palette_color(i)),
                                                 mg::testing::linear_rgb(palette_color(j)));
      EXPECT_GE(worst.delta_e, kMarginDeltaE) << palette_color(i) << " against " << palette_color(j) << " under "
                                              << worst.vision;
    }
}

// The test's own yardstick: the old Figure 3 colours (matplotlib's tab10 blue, red, green,
// purple) fail it, as the issue measured (DD against TD about 8 under deuteranopia).
TEST(SweepPlotStyle, TheOldFigureColoursFailTheMargin) {
  const auto worst = mg::testing::worst_case(mg::testing::linear_rgb("#1f77b4"), mg::testing::linear_rgb("#9467bd"));
  EXPECT_LT(worst.delta_e, kMarginDeltaE);
}

TEST(SweepPlotStyle, MarkersAndDashesDifferForEverySeriesUpToTheirCount) {
  for (int i = 0; i < kDistinctSeries; ++i)
    for (int j = 0; j < i; ++j) {
      EXPECT_NE(series_style(0, i).point_type, series_style(0, j).point_type);
      EXPECT_NE(series_style(0, i).dash, series_style(0, j).dash);
    }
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
}

TEST(SweepPlotStyle, Figure3SeriesAreDistinctForOneMixtureAndFivePeriods) {
  const CsvTable t = parse_csv(aggregate_rows({"DD"}, {1, 5, 10, 20, 40}), "agg.csv");
  const auto series = titled_series(figure3(t, {}, "f.dat", "f.png").script);
  expect_pairwise_distinct(series, 5);
  EXPECT_EQ(series[1].title, "P = 5 steps");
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
