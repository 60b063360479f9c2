// The series of a sweep point over its seeds (sweep/series_aggregate.hpp, docs/sweeps.md
// "Series over seeds"): the common grid, a run that stopped early held at its final state,
// mean, sd and standard error by hand, independence of the order of the runs, bad
// series.csv files named by line, and the figure's blocks and bands. Hand-built series, no
// simulation.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "core/units.hpp"
#include "sweep/csv_table.hpp"
#include "sweep/series_aggregate.hpp"
#include "sweep/series_figure.hpp"
#include "sweep_support.hpp"

namespace {
using namespace mg::sweep;
namespace fs = std::filesystem;

// A run's series where every metric at row i is `base + i` (kinetic energy: base / (i + 1)).
RunSeries series(std::vector<double> t, double base) {
  RunSeries s;
  s.t_s = t;
  for (std::size_t i = 0; i < t.size(); ++i) {
    SeriesValues v{};
    for (double& x : v) x = base + static_cast<double>(i);
    v[0] = base / static_cast<double>(i + 1);
    s.values.push_back(v);
  }
  return s;
}

// Run A stops at 0.25 s, run B at 0.4 s, both sampled every 0.1 s. The grid is the union of
// their times; at 0.3 and 0.4 s A is held at its final row (not running), B is its own.
// Two values a, b: mean (a + b) / 2, sd |a - b| / sqrt 2, se |a - b| / 2 (1e-12).
TEST(SweepSeriesAggregate, CommonGridHoldsAStoppedRunAtItsFinalState) {
  const RunSeries a = series({0, 0.1, 0.2, 0.25}, 1.0), b = series({0, 0.1, 0.2, 0.3, 0.4}, 3.0);
  const auto rows = aggregate_series({a, b});
  ASSERT_EQ(rows.size(), 6u);
  const double grid[] = {0, 0.1, 0.2, 0.25, 0.3, 0.4};
  const int running[] = {2, 2, 2, 2, 1, 1};
  // k1_mean (metric 1) of A at its rows 0..3 is 1..4, held at 4; of B at 0.2 is 5, then
  // 5 at 0.25 (its row at 0.2 is its latest), 6 at 0.3, 7 at 0.4.
  const double a_k1[] = {1, 2, 3, 4, 4, 4}, b_k1[] = {3, 4, 5, 5, 6, 7};
  for (std::size_t r = 0; r < rows.size(); ++r) {
    EXPECT_EQ(rows[r].t_s, grid[r]);
    EXPECT_EQ(rows[r].n, 2);
    EXPECT_EQ(rows[r].n_running, running[r]) << r;
    const SampleStats& s = rows[r].stats[1];
    EXPECT_NEAR(s.mean, (a_k1[r] + b_k1[r]) / 2, 1e-12) << r;
    EXPECT_NEAR(s.sd, std::abs(a_k1[r] - b_k1[r]) / std::sqrt(2.0), 1e-12) << r;
    EXPECT_NEAR(s.se, std::abs(a_k1[r] - b_k1[r]) / 2, 1e-12) << r;
  }
  // The held run keeps its final kinetic energy too (1 / 4 J), not zero.
  EXPECT_NEAR(rows[5].stats[0].mean, (1.0 / 4 + 3.0 / 5) / 2, 1e-12);
}

// Determinism: the order in which the runs are given changes nothing, bit for bit (values
// not exact in binary, whose sums would differ in the last bit in another order); a run
// without rows is ignored.
TEST(SweepSeriesAggregate, OrderOfRunsDoesNotMatter) {
  const RunSeries a = series({0, 0.1, 0.17}, 0.1), b = series({0, 0.1, 0.2, 0.3}, 0.7), c = series({0, 0.1}, 1.0 / 3);
  const auto x = aggregate_series({a, b, c}), y = aggregate_series({c, RunSeries{}, b, a});
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t r = 0; r < x.size(); ++r) {
    EXPECT_EQ(x[r].t_s, y[r].t_s);
    EXPECT_EQ(x[r].n, 3);
    EXPECT_EQ(y[r].n, 3);
    for (std::size_t m = 0; m < kSeriesMetrics.size(); ++m) {
      EXPECT_EQ(std::abs(x[r].stats[m].mean - y[r].stats[m].mean), 0.0) << r << " " << m;
      EXPECT_EQ(std::abs(x[r].stats[m].sd - y[r].stats[m].sd), 0.0) << r << " " << m;
    }
  }
}

// A run folder without series.csv has no series (nullopt); a bad cell or times that go
// back are an InputError naming the file and its line.
TEST(SweepSeriesAggregate, ReadRunSeriesNamesTheBadLine) {
  const fs::path dir = test::fresh_dir("series-read");
  EXPECT_FALSE(read_run_series(dir));
  const std::string head = "t_s,kinetic_energy_J,k1_mean,k_mean,clusters,monomers,largest_cluster,monomer_fraction\n";
  test::write_text(dir / "series.csv", head + "0,0,0,0,0,6,1,1\n0.1,2e-3,0.5,0.5,1,4,2,0.8\n");
  const auto s = read_run_series(dir);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->t_s.size(), 2u);
  EXPECT_EQ(s->values[1][1], 0.5);  // k1_mean
  auto message = [&](const std::string& text) {
    test::write_text(dir / "series.csv", text);
    try {
      read_run_series(dir);
    } catch (const mg::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string file = (dir / "series.csv").string();
  EXPECT_EQ(message(head + "0,0,0,0,0,6,1,1\n0.1,x,0,0,0,6,1,1\n"),
            file + ":3: kinetic_energy_J: not a number (x)");
  EXPECT_EQ(message(head + "0.2,0,0,0,0,6,1,1\n0.1,0,0,0,0,6,1,1\n"),
            file + ":3: t_s: not finite or earlier than the row before");
  EXPECT_EQ(message("t_s,k1_mean\n0,1\n"), file + ": missing column kinetic_energy_J");
  fs::remove_all(dir);
}

// The figure: one data block per point, a shaded band per curve and panel (4 panels x 2
// points = 8 filledcurves), the kinetic energy on a log scale with a band edge at or below
// 0 written as NaN, and the band named in the title.
TEST(SweepSeriesAggregate, FigureHasOneBlockPerPointAndItsBand) {
  std::string text = "point,mixture,dipole_ratio,mix_ratio,point_hash,t_s,n,n_running";
  for (const char* m : kSeriesMetrics) text += std::string(",") + m + "_mean," + m + "_sd," + m + "_se";
  text += "\n";
  for (const char* p : {"TD_mu5_phi1,TD,5,1,h2", "DD_mu5_phi1,DD,5,1,h1"})  // TD first: sorted to the paper's order
    for (int k = 0; k < 3; ++k) {
      text += std::string(p) + "," + std::to_string(0.1 * k) + ",3,3";
      for (std::size_t m = 0; m < kSeriesMetrics.size(); ++m) text += ",1,2,0.5";  // mean 1, sd 2, se 0.5
      text += "\n";
    }
  const CsvTable t = parse_csv(text, "series_aggregate.csv");
  ASSERT_TRUE(is_series_aggregate_table(t));
  EXPECT_FALSE(is_series_table(t));
  Figure3Options o;
  o.band = Band::Sd;
  const GnuplotFigure f = series_aggregate_figure(t, o, "d.dat", "f.png");
  auto count = [](const std::string& s, const std::string& what) {
    int n = 0;
    for (std::size_t i = s.find(what); i != std::string::npos; i = s.find(what, i + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count(f.data, "\n\n\n"), 2);  // two blocks, each ended by two blank lines
  EXPECT_EQ(count(f.script, "filledcurves"), 8);
  EXPECT_EQ(count(f.script, "\nset logscale y"), 1);  // one log axis (the others unset it)
  // DD and TD at the same mu_1/mu_2 = 5, phi_1/phi_2 = 1: what they share is the key's title,
  // once; each entry names its mixture alone, in the paper's order (DD before TD).
  EXPECT_EQ(count(f.script, "set key title 'μ_{1}/μ_{2} = 5, φ_{1}/φ_{2} = 1'"), 1) << f.script;
  EXPECT_LT(f.script.find("title 'DD (disk + disk)'"), f.script.find("title 'TD (triangle + disk)'"));
  EXPECT_NE(f.script.find("± 1 sd over seeds"), std::string::npos);
  // Rows: t, then mean, mean - sd, mean + sd per panel: 1 -1 3 on a linear axis; on the
  // log axis (the last three) the edge -1 is NaN.
  EXPECT_NE(f.data.find("\n0 1 -1 3 1 -1 3 1 -1 3 1 nan 3\n"), std::string::npos) << f.data;
  o.band = Band::Se;
  EXPECT_NE(series_aggregate_figure(t, o, "d.dat", "f.png").data.find("\n0 1 0.5 1.5 "), std::string::npos);
  // A table written before the kinetic_energy_fwd columns: the energy in J, said so.
  EXPECT_NE(f.script.find("E_{kin} (J)"), std::string::npos);
}

// The kinetic energy in F_w d, the unit of the progress line and the stop rule: from the
// kinetic_energy_fwd columns of series_aggregate.csv (not the J ones), and for a run's
// series.csv from the J column over the run's F_w d.
TEST(SweepSeriesAggregate, KineticEnergyIsDrawnInFwd) {
  std::string text = "point,mixture,dipole_ratio,mix_ratio,point_hash,t_s,n,n_running";
  for (const char* m : kSeriesMetrics) text += std::string(",") + m + "_mean," + m + "_sd," + m + "_se";
  text += ",kinetic_energy_fwd_mean,kinetic_energy_fwd_sd,kinetic_energy_fwd_se\n";
  text += "DD_mu5_phi1,DD,5,1,h1,0,3,3";
  for (std::size_t m = 0; m < kSeriesMetrics.size(); ++m) text += ",1,2,0.5";
  text += ",7,0.5,0.25\n";
  Figure3Options o;
  const GnuplotFigure f = series_aggregate_figure(parse_csv(text, "series_aggregate.csv"), o, "d.dat", "f.png");
  EXPECT_NE(f.script.find("E_{kin} (F_w d)"), std::string::npos);
  EXPECT_EQ(f.script.find("(J)"), std::string::npos);
  EXPECT_NE(f.data.find(" 7 6.75 7.25\n"), std::string::npos) << f.data;  // mean, mean -+ se of the F_w d columns

  const CsvTable run = parse_csv("t_s,kinetic_energy_J,k1_mean,k_mean,clusters,monomers,largest_cluster\n"
                                 "0,6,1,1,0,0,1\n", "series.csv");
  const GnuplotFigure g = series_figure(run, "r", PlotFormat::Png, "d.dat", "f.png", kPageWidth_cm, 2.0);
  EXPECT_NE(g.script.find("E_{kin} (F_w d)"), std::string::npos);
  EXPECT_NE(g.data.find(" 3\n"), std::string::npos) << g.data;  // 6 J at F_w d = 2 J
  mg::SceneConfig c;
  EXPECT_DOUBLE_EQ(fw_d_J(c), c.weight_N() * mg::units::kD_m);
}

}  // namespace
