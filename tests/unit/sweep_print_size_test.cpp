// Plots at print size (sweep/print_size.hpp, docs/figures.md): a width is a journal column
// (8.5 cm), a page (17.5 cm) or a length with its unit; at that width every text of every
// plot is at least 7 pt (sub- and superscripts too) and every drawn line at least 0.5 pt, measured in the SVG gnuplot
// writes (its page size in cm against its viewBox), and the PDF's page is that size.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "core/error.hpp"
#include "sweep/csv_table.hpp"
#include "sweep/figures.hpp"
#include "sweep/gnuplot.hpp"
#include "sweep/print_size.hpp"
#include "sweep/series_figure.hpp"
#include "sweep_support.hpp"

namespace mg::sweep {
namespace {
namespace fs = std::filesystem;

TEST(SweepPrintSize, WidthsByNameOrLengthWithUnit) {
  EXPECT_EQ(parse_print_width_cm("column"), 8.5);
  EXPECT_EQ(parse_print_width_cm("page"), 17.5);
  EXPECT_EQ(parse_print_width_cm("12cm"), 12);
  EXPECT_DOUBLE_EQ(parse_print_width_cm("120mm"), 12);
  EXPECT_DOUBLE_EQ(parse_print_width_cm("3.35in"), 3.35 * 2.54);
  auto message = [](const std::string& text) {
    try {
      parse_print_width_cm(text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("12"), "--width 12: give the unit: cm, mm or in (e.g. 8.5cm)");
  EXPECT_EQ(message("0.5cm"), "--width 0.5cm: must be between 1 and 50 cm");
  EXPECT_EQ(message("wide"), "--width wide: expected column, page or a width such as 12cm or 3.35in");
  EXPECT_EQ(message("nancm"), "--width nancm: must be between 1 and 50 cm");
}

// The sizes, in points at print, of the text and of the lines of an SVG written by gnuplot:
// the root's width in cm over its viewBox width gives the points per user unit. Marker
// definitions (<defs>) are left out: their strokes scale with the marker.
struct PrintedSizes {
  double width_cm = 0;
  std::set<double> text_pt, line_pt;
};

PrintedSizes measure_svg(const fs::path& svg) {
  std::ifstream in(svg);
  std::string t((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  PrintedSizes m;
  std::smatch w, vb;
  const std::string head = t.substr(0, 600);
  if (!std::regex_search(head, w, std::regex("width=\"([0-9.]+)cm\"")) ||
      !std::regex_search(head, vb, std::regex("viewBox=\"0 0 ([0-9.]+) ([0-9.]+)\"")))
    return m;
  m.width_cm = std::stod(w[1]);
  const double pt_per_unit = m.width_cm / 2.54 * 72 / std::stod(vb[1]);
  const std::string body = std::regex_replace(t, std::regex("<defs>[\\s\\S]*?</defs>"), "");
  const std::regex font("font-size=\"([0-9.]+)\""), stroke("stroke-width[=:]['\"]?([0-9.]+)");
  for (auto it = std::sregex_iterator(body.begin(), body.end(), font); it != std::sregex_iterator(); ++it)
    m.text_pt.insert(std::stod((*it)[1]) * pt_per_unit);
  for (auto it = std::sregex_iterator(body.begin(), body.end(), stroke); it != std::sregex_iterator(); ++it)
    m.line_pt.insert(std::stod((*it)[1]) * pt_per_unit);
  return m;
}

const char* kAggregate =
    "point,mixture,dipole_ratio,mix_ratio,point_hash,n,k1_mean,k1_sd,k1_se\n"
    "a,DD,1,0.053,h1,4,3.0,0.4,0.2\nb,DD,5,0.053,h2,4,4.5,0.2,0.1\nc,TT,1,0.333,h3,4,2.5,0.6,0.3\n"
    "d,TT,5,0.333,h4,4,2.7,0.6,0.3\ne,TD,1,1,h5,4,1.5,0.6,0.3\nf,TD,5,1,h6,4,1.4,0.6,0.3\n";

const char* kSizes =
    "mixture,dipole_ratio,mix_ratio,point_hash,size,grain_fraction,clusters_per_run,n\n"
    "DD,1,0.053,h,1,0.7,200,4\nDD,1,0.053,h,2,0.1,10,4\nDD,5,0.053,h,1,0.6,180,4\nDD,5,0.053,h,3,0.2,9,4\n"
    "TT,1,1,h,1,0.3,80,4\nTT,1,1,h,5,0.2,5,4\nTT,5,1,h,1,0.3,70,4\nTT,5,1,h,8,0.1,2,4\n";

TEST(SweepPrintSize, EveryPlotHasTextOfAtLeast7ptAndLinesOfAtLeastHalfAPointAtColumnAndPageWidth) {
  const fs::path dir = test::fresh_dir("print-size");
  const CsvTable agg = parse_csv(kAggregate, "agg.csv"), sizes = parse_csv(kSizes, "sizes.csv");
  for (double width : {kColumnWidth_cm, kPageWidth_cm}) {
    const std::string tag = width < 10 ? "column" : "page";
    Figure3Options options;
    options.format = PlotFormat::Svg;
    options.width_cm = width;
    const std::vector<std::pair<std::string, std::function<GnuplotFigure(const std::string&, const std::string&)>>>
        figures = {
            {"fig3", [&](const std::string& d, const std::string& o) { return figure3(agg, options, d, o); }},
            {"sizes", [&](const std::string& d, const std::string& o) {
               return cluster_size_figure(sizes, PlotFormat::Svg, d, o, "a model", width);
             }},
            {"sheet", [&](const std::string& d, const std::string& o) {
               return style_sheet_figure(PlotFormat::Svg, d, o, width);
             }}};
    for (const auto& [name, make] : figures) {
      const fs::path out = dir / (name + "-" + tag + ".svg");
      render_with_gnuplot(out, PlotFormat::Svg, make);
      const PrintedSizes m = measure_svg(out);
      EXPECT_NEAR(m.width_cm, width, 1e-9) << out;
      ASSERT_FALSE(m.text_pt.empty()) << out;
      // Within the rounding of the SVG's viewBox to whole points (under 0.5%).
      EXPECT_GE(*m.text_pt.begin(), kMinTextPt * 0.995) << out << ": the smallest text";
      ASSERT_FALSE(m.line_pt.empty()) << out;
      EXPECT_GE(*m.line_pt.begin(), 0.5 * 0.995) << out << ": the thinnest line";
    }
    // The PDF's page is the printed size (MediaBox in points).
    const fs::path pdf = dir / ("fig3-" + tag + ".pdf");
    options.format = PlotFormat::Pdf;
    render_with_gnuplot(pdf, PlotFormat::Pdf, [&](const std::string& d, const std::string& o) {
      return figure3(agg, options, d, o);
    });
    std::ifstream in(pdf, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::smatch box;
    ASSERT_TRUE(std::regex_search(bytes, box, std::regex("/MediaBox \\[ ?0 0 ([0-9.]+) ([0-9.]+) ?\\]"))) << pdf;
    EXPECT_NEAR(std::stod(box[1]), width / 2.54 * 72, 1.0) << pdf << " (cairo sets the page in whole points)";
  }
}

}  // namespace
}  // namespace mg::sweep
