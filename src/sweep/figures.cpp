#include "sweep/figures.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "core/number_text.hpp"
#include "scene/config.hpp"
#include "sweep/figure_layout.hpp"
#include "sweep/plot_style.hpp"

namespace mg::sweep {
namespace {

const std::set<std::string> kFixedColumns = {"point", "mixture", "dipole_ratio", "mix_ratio", "point_hash"};

std::string num(double v) {
  if (std::isnan(v)) return "NaN";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

std::vector<int> extra_columns(const CsvTable& t) {
  std::vector<int> cols;
  const int first = t.column("mix_ratio") + 1, last = t.column("point_hash");
  for (int c = first; c < last; ++c) {
    bool varies = false;
    for (const auto& row : t.rows) varies = varies || row[c] != t.rows.front()[c];
    if (varies) cols.push_back(c);
  }
  return cols;
}

namespace {
// A swept key and its value as a reader says it: "P = 5 steps" for propulsion.period_steps.
std::string axis_value_label(const std::string& column, const std::string& value) {
  if (column == "propulsion.period_steps") return "P = " + value + (value == "1" ? " step" : " steps");
  if (column == "physics.base_friction") return value + " friction";
  if (column == "stop.min_time_s") return "t_{min} = " + (value.empty() ? std::string("0") : value) + " s";
  if (column == "physics.dt_s") return "dt = " + value + " s";
  return column.substr(column.find('.') + 1) + " = " + value;
}

}  // namespace

std::string extras_label(const CsvTable& t, std::size_t row, const std::vector<int>& cols) {
  std::string s;
  for (int c : cols) s += (s.empty() ? "" : ", ") + axis_value_label(t.header[c], t.rows[row][c]);
  return s;
}

namespace {
// Distinct mix ratios, rounded to 3 decimals so 0.053 and 0.0530 are one panel.
std::vector<double> distinct(const CsvTable& t, int col) {
  std::vector<double> v;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double x = std::round(t.number(r, col) * 1000) / 1000;
    if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
  }
  std::sort(v.begin(), v.end());
  return v;
}

std::string gp_quote(const std::string& s) { return gnuplot_string(s); }

// A figure's own heading, with the user's words (--heading) before it.
std::string headed(const std::string& words, const std::string& heading) {
  return words.empty() ? heading : literal(words) + ": " + heading;
}

}  // namespace

std::string literal(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i)
    out += s[i] == '_' && (i + 1 == s.size() || s[i + 1] != '{') ? std::string("\\_") : std::string(1, s[i]);
  return out;
}

namespace {
// Orders labels like "period_steps 5" < "period_steps 10" (numbers by value).
bool natural_less(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      std::size_t ei = i, ej = j;
      const double x = std::stod(a.substr(i), &ei), y = std::stod(b.substr(j), &ej);
      if (x != y) return x < y;
      i += ei;
      j += ej;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i, ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

}  // namespace

PlotFormat plot_format(const std::string& out, const std::string& option) {
  std::string ext = std::filesystem::path(out).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".png") return PlotFormat::Png;
  if (ext == ".pdf") return PlotFormat::Pdf;
  if (ext == ".svg") return PlotFormat::Svg;
  throw InputError(option + " " + out + ": the file name must end in .png, .pdf or .svg");
}

std::string terminal_name(PlotFormat format) {
  switch (format) {
    case PlotFormat::Pdf: return "pdfcairo";
    case PlotFormat::Svg: return "svg";
    default: return "pngcairo";
  }
}

std::string terminal_line(PlotFormat format, const PrintPage& page, double font_pt) {
  char line[256];
  switch (format) {
    case PlotFormat::Pdf:
      std::snprintf(line, sizeof line, "set terminal pdfcairo size %.4gcm,%.4gcm enhanced font 'DejaVu Sans,%g'\n",
                    page.width_cm, page.height_cm, font_pt);
      break;
    case PlotFormat::Svg:  // one user unit a point: the page size in cm is set on the file
      std::snprintf(line, sizeof line, "set terminal svg size %ld,%ld enhanced font 'DejaVu Sans,%g'\n",
                    std::lround(page.width_cm / 2.54 * 72), std::lround(page.height_cm / 2.54 * 72), font_pt);
      break;
    default:
      std::snprintf(line, sizeof line,
                    "set terminal pngcairo size %d,%d enhanced font 'DejaVu Sans,%g' fontscale %.4g linewidth %.4g "
                    "pointscale %.4g\n",
                    png_pixels(page.width_cm), png_pixels(page.height_cm), font_pt, kPngCairoScale, kPngCairoScale,
                    kPngCairoScale);
  }
  return line;
}

GnuplotFigure figure3(const CsvTable& t, const Figure3Options& options, const std::string& data_name,
                      const std::string& out_name) {
  const Band band = options.band;
  const int c_mix = t.column("mixture"), c_mu = t.column("dipole_ratio"), c_phi = t.column("mix_ratio");
  const int c_mean = t.column("k1_mean"), c_sd = t.column("k1_sd"), c_se = t.column("k1_se"), c_n = t.column("n");
  const auto extras = extra_columns(t);
  if (t.rows.empty()) throw InputError(t.source + ": no points to plot");
  const auto phis = distinct(t, c_phi);

  // Curves: mixture + extra-axis labels, in order of appearance with mixtures in paper order.
  struct Curve {
    std::string mixture, extras;
    std::vector<std::size_t> rows;
  };
  std::vector<std::string> curve_keys;
  std::map<std::string, Curve> curves;
  int n_min = 1 << 30, n_max = 0;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string key = t.rows[r][c_mix] + "|" + extras_label(t, r, extras);
    if (!curves.count(key)) {
      curve_keys.push_back(key);
      curves[key] = {t.rows[r][c_mix], extras_label(t, r, extras), {}};
    }
    curves[key].rows.push_back(r);
    n_min = std::min(n_min, static_cast<int>(t.number(r, c_n)));
    n_max = std::max(n_max, static_cast<int>(t.number(r, c_n)));
  }
  std::stable_sort(curve_keys.begin(), curve_keys.end(), [&](const std::string& a, const std::string& b) {
    const int ra = mixture_rank(curves[a].mixture), rb = mixture_rank(curves[b].mixture);
    if (ra != rb) return ra < rb;
    return natural_less(curves[a].extras, curves[b].extras);
  });
  std::vector<std::string> extra_list;
  std::set<std::string> mixtures_present;
  for (auto& k : curve_keys) {
    mixtures_present.insert(curves[k].mixture);
    if (std::find(extra_list.begin(), extra_list.end(), curves[k].extras) == extra_list.end())
      extra_list.push_back(curves[k].extras);
  }
  // One mixture: the extra-axis values as levels instead (the mixture is in the key's title);
  // several mixtures and several values: the mixture's colour, the value's marker and dash.
  const bool colour_by_extra = mixtures_present.size() == 1 && extra_list.size() > 1;

  std::ostringstream data;
  data << "# magrains Figure 3 data: <k_1> against mu_1/mu_2; band = mean -+ " << (band == Band::Sd ? "sd" : "se")
       << "\n# columns: mu_1/mu_2  k1_mean  band_low  band_high  k1_sd  k1_se  n\n";
  int block = 0;
  std::vector<std::string> panels;
  std::vector<KeyEntry> key;     // one entry per curve title, in paper order
  std::set<std::string> keyed;
  const std::string with = "linespoints lw 1.5 ps 0.55";
  for (std::size_t p = 0; p < phis.size(); ++p) {
    std::ostringstream cmds;
    bool first = true;
    double panel_max = 0;  // the panel's highest band: its own y range (axis ranges follow the data)
    for (std::size_t k = 0; k < curve_keys.size(); ++k) {
      const Curve& cv = curves[curve_keys[k]];
      std::vector<std::size_t> rows;
      for (std::size_t r : cv.rows)
        if (std::abs(std::round(t.number(r, c_phi) * 1000) / 1000 - phis[p]) < 1e-9) rows.push_back(r);
      if (rows.empty()) continue;
      std::sort(rows.begin(), rows.end(), [&](std::size_t a, std::size_t b) { return t.number(a, c_mu) < t.number(b, c_mu); });
      data << "# panel " << char('a' + p) << ": phi_1/phi_2 = " << ratio_text(phis[p]) << ", " << cv.mixture
           << (cv.extras.empty() ? "" : ", " + cv.extras) << "\n";
      for (std::size_t r : rows) {
        const double mean = t.finite(r, c_mean), sd = t.number(r, c_sd), se = t.number(r, c_se);
        const double w = band == Band::Sd ? sd : se;
        const double half = std::isnan(w) || options.spread == Spread::None ? 0 : w;
        panel_max = std::max(panel_max, mean + half);
        data << num(t.finite(r, c_mu)) << " " << num(mean) << " " << num(mean - half) << " " << num(mean + half) << " "
             << num(sd) << " " << num(se) << " " << num(t.number(r, c_n)) << "\n";
      }
      data << "\n\n";
      const auto variant = static_cast<int>(std::find(extra_list.begin(), extra_list.end(), cv.extras) - extra_list.begin());
      // The mixture's style; with a second variable, its levels (plot_style.hpp).
      const int levels = static_cast<int>(extra_list.size());
      const SeriesStyle style = colour_by_extra ? level_style(variant, levels)
                                : levels > 1    ? mixture_level_style(cv.mixture, variant)
                                                : mixture_style(cv.mixture);
      const std::string title =
          colour_by_extra ? literal(cv.extras) : literal(mixture_label(cv.mixture) + (cv.extras.empty() ? "" : ", " + cv.extras));
      const std::string color = "lc rgb '" + style.color + "'";
      cmds << (first ? "plot " : ", \\\n     ");
      if (options.spread == Spread::Band)
        cmds << gp_quote(data_name) << " index " << block << " using 1:3:4 with filledcurves " << color
             << " notitle, \\\n     ";
      if (options.spread == Spread::Bars)
        cmds << gp_quote(data_name) << " index " << block << " using 1:2:3:4 with yerrorbars " << color
             << " pt " << style.point_type << " ps 0.4 lw 1 notitle, \\\n     ";
      cmds << gp_quote(data_name) << " index " << block << " using 1:2 with " << with << " " << gnuplot_style(style)
           << " title " << gp_quote(title);
      if (keyed.insert(title).second) key.push_back({gp_quote(title), style, with});
      first = false;
      ++block;
    }
    char title[128];
    std::snprintf(title, sizeof title, "(%c) φ_1/φ_2 = %s", char('a' + p), ratio_text(phis[p]).c_str());
    // Head room above the curves: a tenth of the height (the key is below the panels).
    const double top = options.ymax > 0 ? options.ymax : std::ceil(std::max(panel_max, 1.0) * 1.1 * 2) / 2;
    panels.push_back(std::string("set title ") + gp_quote(title) + "\nset yrange [0:" + num(top) + "]\n" +
                     ytics_for(top) + cmds.str() + "\n");
  }
  const std::string spread_text = options.spread == Spread::None ? "means only"
                                  : std::string(options.spread == Spread::Band ? "shaded" : "bars") +
                                        (band == Band::Sd ? ": mean ± 1 sd over seeds" : ": mean ± 1 standard error of the mean");
  const std::string seeds = n_min == n_max ? std::to_string(n_min) : std::to_string(n_min) + "-" + std::to_string(n_max);
  std::string key_title = "type 1 + type 2";
  if (colour_by_extra) key_title = literal(mixture_label(*mixtures_present.begin()));
  // A panel per phi_1/phi_2, abreast on a page, two abreast in a column (figure_layout.hpp).
  const FigureLayout layout(
      options.width_cm, static_cast<int>(phis.size()), static_cast<int>(phis.size()), 0.85,
      headed(options.heading, "⟨k_1⟩ against μ_1/μ_2 (" + seeds + " seeds per point; " + spread_text + ")"),
      static_cast<int>(key.size()), true);
  std::ostringstream s;
  s << "# magrains plot: Figure 3 (regenerate the figure with `gnuplot " << "<this file>`)\n"
    << terminal_line(options.format, layout.page())
    << "set output " << gp_quote(out_name) << "\n"
    << "set multiplot title " << layout.heading() << "\n"
    << "set xrange [0.8:5.2]\nset xtics 1\nset grid\nset key off\n"
    << "set style fill transparent solid 0.15 noborder\n";
  for (std::size_t p = 0; p < panels.size(); ++p)
    s << layout.place(static_cast<int>(p), "'μ_1/μ_2'", "'⟨k_1⟩'") << panels[p];
  s << layout.key(key, gp_quote(key_title)) << "unset multiplot\n";
  return {data.str(), s.str(), layout.page()};
}

GnuplotFigure cluster_size_figure(const CsvTable& t, PlotFormat format, const std::string& data_name,
                                  const std::string& out_name, const std::string& heading, double width_cm) {
  const int c_mix = t.column("mixture"), c_mu = t.column("dipole_ratio"), c_phi = t.column("mix_ratio");
  const int c_size = t.column("size"), c_frac = t.column("grain_fraction"), c_n = t.column("n");
  const auto extras = extra_columns(t);
  if (t.rows.empty()) throw InputError(t.source + ": no cluster sizes to plot");
  const auto phis = distinct(t, c_phi);
  std::vector<std::string> mixtures;
  for (std::string_view m : kMixtures)
    for (std::size_t r = 0; r < t.rows.size(); ++r)
      if (t.rows[r][c_mix] == m) {
        mixtures.push_back(std::string(m));
        break;
      }
  // Series: one per mu_1/mu_2 (and extra-axis value), styled by their order in the table.
  std::vector<std::string> series;
  auto series_key = [&](std::size_t r) {
    return "μ_1/μ_2 = " + t.rows[r][c_mu] + (extras.empty() ? "" : ", " + literal(extras_label(t, r, extras)));
  };
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    if (std::find(series.begin(), series.end(), series_key(r)) == series.end()) series.push_back(series_key(r));
  std::stable_sort(series.begin(), series.end(), natural_less);
  // A row per phi_1/phi_2 and a column per mixture where the width allows, else the panels
  // in that order over fewer columns; one key for all (figure_layout.hpp).
  const std::string with = "linespoints lw 1.2 ps 0.35";
  const FigureLayout layout(
      width_cm, static_cast<int>(phis.size() * mixtures.size()), static_cast<int>(mixtures.size()), 0.8,
      headed(heading, "Fraction of grains in clusters of size s (mean over seeds), one curve per μ_1/μ_2"),
      static_cast<int>(series.size()), false);
  std::vector<KeyEntry> key;
  for (std::size_t k = 0; k < series.size(); ++k)
    key.push_back({gp_quote(series[k]), level_style(static_cast<int>(k), static_cast<int>(series.size())), with});
  std::ostringstream data, s;
  data << "# magrains cluster-size data: fraction of grains in clusters of s grains (mean over seeds)\n"
       << "# columns: s  grain_fraction  clusters_per_run  n\n";
  s << "# magrains plot: cluster-size distribution\n"
    << terminal_line(format, layout.page())
    << "set output " << gp_quote(out_name) << "\n"
    << "set multiplot title " << layout.heading() << "\n"
    << "set logscale x\nset xrange [0.8:300]\nset grid\nset key off\n";
  int block = 0, panel = 0;
  for (double phi : phis) {
    // The row's y range: its largest fraction, rounded up to a tenth.
    double row_max = 0;
    for (std::size_t r = 0; r < t.rows.size(); ++r)
      if (std::abs(std::round(t.number(r, c_phi) * 1000) / 1000 - phi) < 1e-9 && !std::isnan(t.number(r, c_frac)))
        row_max = std::max(row_max, t.number(r, c_frac));
    const double top = std::min(1.0, std::max(0.1, std::ceil(row_max * 1.08 * 10) / 10));
    s << "set yrange [0:" << num(top) << "]\n" << ytics_for(top);
    for (const auto& mix : mixtures) {
      std::ostringstream cmds;
      bool first = true;
      std::vector<std::string> keys;
      std::map<std::string, std::vector<std::size_t>> rows_of;
      for (std::size_t r = 0; r < t.rows.size(); ++r) {
        if (t.rows[r][c_mix] != mix || std::abs(std::round(t.number(r, c_phi) * 1000) / 1000 - phi) > 1e-9) continue;
        const std::string key_of_row = series_key(r);
        if (!rows_of.count(key_of_row)) keys.push_back(key_of_row);
        rows_of[key_of_row].push_back(r);
      }
      for (const auto& series_name : keys) {
        const auto& rows = rows_of[series_name];
        const int k = static_cast<int>(std::find(series.begin(), series.end(), series_name) - series.begin());
        data << "# " << mix << ", phi_1/phi_2 = " << ratio_text(phi) << ", " << series_name << "\n";
        for (std::size_t r : rows)
          data << num(t.finite(r, c_size)) << " " << num(t.number(r, c_frac)) << " "
               << num(t.number(r, t.column("clusters_per_run"))) << " " << num(t.number(r, c_n)) << "\n";
        data << "\n\n";
        cmds << (first ? "plot " : ", \\\n     ") << gp_quote(data_name) << " index " << block << " using 1:2 with "
             << with << " " << gnuplot_style(level_style(k, static_cast<int>(series.size()))) << " title "
             << gp_quote(series_name);
        first = false;
        ++block;
      }
      s << layout.place(panel++, "'cluster size s (grains)'", "'grain fraction'")
        << "set title " << gp_quote(mix + " · φ_1/φ_2 = " + ratio_text(phi)) << "\n";
      if (first) s << "set label 1 'no data' at graph 0.4,0.5\nplot NaN notitle\nunset label 1\n";
      else s << cmds.str() << "\n";
    }
  }
  s << layout.key(key) << "unset multiplot\n";
  return {data.str(), s.str(), layout.page()};
}

GnuplotFigure style_sheet_figure(PlotFormat format, const std::string& data_name, const std::string& out_name,
                                 double width_cm) {
  const PrintPage page = print_page(width_cm, width_cm >= 12 ? 380.0 / 900.0 : 1.0);
  std::ostringstream data, s, cmds, labels;
  data << "# magrains style sheet: one short line per style\n# columns: x y\n";
  int block = 0;
  // A short line of `style` at height y from x0, its name to the right.
  auto line = [&](double y, const SeriesStyle& style, const std::string& name, double x0) {
    for (int i = 0; i <= 3; ++i) data << num(x0 + 0.5 * i) << " " << num(y) << "\n";
    data << "\n\n";
    cmds << (block == 0 ? "plot " : ", \\\n     ") << gp_quote(data_name) << " index " << block
         << " using 1:2 with linespoints lw 1.5 ps 0.7 " << gnuplot_style(style) << " notitle";
    labels << "set label " << block + 1 << " " << gp_quote(name + "   " + style.color) << " at " << num(x0 + 1.8) << ","
           << num(y) << " left\n";
    ++block;
  };
  // Two blocks abreast on a page; below each other in a narrower figure.
  const bool abreast = width_cm >= 12;
  const double rows = abreast ? kDistinctLevels : kDistinctLevels + static_cast<double>(kMixtures.size()) + 1;
  for (std::size_t m = 0; m < kMixtures.size(); ++m) {
    const std::string mix(kMixtures[m]);
    line(rows - static_cast<double>(m), mixture_style(mix), mixture_label(mix), 0);
  }
  for (int k = 0; k < kDistinctLevels; ++k)
    line(static_cast<double>(kDistinctLevels - k), level_style(k, kDistinctLevels),
         "level " + std::to_string(k + 1) + " of " + std::to_string(kDistinctLevels), abreast ? 5.2 : 0);
  s << "# magrains plot --style-sheet: every mark of the plots (regenerate with `gnuplot <this file>`)\n"
    << terminal_line(format, page) << "set output " << gp_quote(out_name) << "\n"
    << "set title " << gp_quote(abreast ? "Mixtures: colour, filled marker, dash (left). A second variable: levels (right)"
                                        : "Mixtures (top) and the levels of a second variable")
    << "\nunset xtics\nunset ytics\nunset border\nunset key\nset xrange [-0.3:" << (abreast ? 9.6 : 5.0)
    << "]\nset yrange [0.4:" << rows + 0.6 << "]\n"
    << labels.str() << cmds.str() << "\n";
  return {data.str(), s.str(), page};
}

}  // namespace mg::sweep
