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
#include "scene/config.hpp"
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

std::string phi_text(double phi) {
  char buf[32];
  std::snprintf(buf, sizeof buf, phi == 1.0 ? "%.2f" : "%.3g", phi);
  return buf;
}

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

std::string terminal_line(PlotFormat format, int w_px, int h_px, int font_pt) {
  const std::string font = " enhanced font 'DejaVu Sans," + std::to_string(font_pt) + "'";
  char size[64];
  if (format == PlotFormat::Pdf)
    std::snprintf(size, sizeof size, "%.3gin,%.3gin", w_px / 72.0, h_px / 72.0);
  else
    std::snprintf(size, sizeof size, "%d,%d", w_px, h_px);
  std::string line = "set terminal " + terminal_name(format) + " size " + size;
  if (format == PlotFormat::Svg) line += " dynamic";
  return line + font + "\n";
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
  std::set<std::string> keyed;  // curve titles already in a key: a panel repeats none
  for (std::size_t p = 0; p < phis.size(); ++p) {
    std::ostringstream cmds;
    bool first = true, new_titles = false;
    double panel_max = 0;  // the panel's highest band: its own y range (axis ranges follow the data)
    for (std::size_t k = 0; k < curve_keys.size(); ++k) {
      const Curve& cv = curves[curve_keys[k]];
      std::vector<std::size_t> rows;
      for (std::size_t r : cv.rows)
        if (std::abs(std::round(t.number(r, c_phi) * 1000) / 1000 - phis[p]) < 1e-9) rows.push_back(r);
      if (rows.empty()) continue;
      std::sort(rows.begin(), rows.end(), [&](std::size_t a, std::size_t b) { return t.number(a, c_mu) < t.number(b, c_mu); });
      data << "# panel " << char('a' + p) << ": phi_1/phi_2 = " << phi_text(phis[p]) << ", " << cv.mixture
           << (cv.extras.empty() ? "" : ", " + cv.extras) << "\n";
      for (std::size_t r : rows) {
        const double mean = t.number(r, c_mean), sd = t.number(r, c_sd), se = t.number(r, c_se);
        const double w = band == Band::Sd ? sd : se;
        const double half = std::isnan(w) || options.spread == Spread::None ? 0 : w;
        panel_max = std::max(panel_max, mean + half);
        data << num(t.number(r, c_mu)) << " " << num(mean) << " " << num(mean - half) << " " << num(mean + half) << " "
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
             << " pt " << style.point_type << " ps 0.8 lw 1.5 notitle, \\\n     ";
      cmds << gp_quote(data_name) << " index " << block << " using 1:2 with linespoints lw 2 ps 1.1 "
           << gnuplot_style(style) << " title " << gp_quote(title);
      new_titles = keyed.insert(title).second || new_titles;
      first = false;
      ++block;
    }
    char title[128];
    std::snprintf(title, sizeof title, "(%c) φ_1/φ_2 = %s", char('a' + p), phi_text(phis[p]).c_str());
    // Head room above the curves: a third of the height where the key is drawn, else a tenth.
    const double room = new_titles ? 1.5 : 1.15;
    const double top = options.ymax > 0 ? options.ymax : std::ceil(std::max(panel_max, 1.0) * room * 2) / 2;
    panels.push_back(std::string("set title ") + gp_quote(title) + "\n" + (new_titles ? "set key on\n" : "set key off\n") +
                     "set yrange [0:" + num(top) + "]\n" + cmds.str() + "\n");
  }
  const std::string spread_text = options.spread == Spread::None ? "means only"
                                  : std::string(options.spread == Spread::Band ? "shaded" : "bars") +
                                        (band == Band::Sd ? ": mean ± 1 sd over seeds" : ": mean ± 1 standard error of the mean");
  const std::string seeds = n_min == n_max ? std::to_string(n_min) : std::to_string(n_min) + "-" + std::to_string(n_max);
  std::string key_title = "type 1 + type 2";
  if (colour_by_extra) key_title = literal(mixture_label(*mixtures_present.begin()));
  std::ostringstream s;
  s << "# magrains plot: Figure 3 (regenerate the figure with `gnuplot " << "<this file>`)\n"
    << terminal_line(options.format, 520 * static_cast<int>(phis.size()) + 60, 560, 12)
    << "set output " << gp_quote(out_name) << "\n"
    << "set multiplot layout 1," << phis.size() << " title "
    << gp_quote(headed(options.heading, "⟨k_1⟩ against μ_1/μ_2 (" + seeds + " seeds per point; " + spread_text + ")"))
    << "\n"
    << "set xlabel 'μ_1/μ_2'\nset ylabel '⟨k_1⟩'\nset xrange [0.8:5.2]\nset xtics 1\n"
    << "set grid\nset key top left font ',10' spacing 1.1 title " << gp_quote(key_title) << " left opaque\n"
    << "set style fill transparent solid 0.15 noborder\n";
  for (const auto& p : panels) s << p;
  s << "unset multiplot\n";
  return {data.str(), s.str()};
}

GnuplotFigure cluster_size_figure(const CsvTable& t, PlotFormat format, const std::string& data_name,
                                  const std::string& out_name, const std::string& heading) {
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
  std::ostringstream data, s;
  data << "# magrains cluster-size data: fraction of grains in clusters of s grains (mean over seeds)\n"
       << "# columns: s  grain_fraction  clusters_per_run  n\n";
  s << "# magrains plot: cluster-size distribution\n"
    << terminal_line(format, 380 * static_cast<int>(mixtures.size()) + 60, 300 * static_cast<int>(phis.size()) + 60, 10)
    << "set output " << gp_quote(out_name) << "\n"
    << "set multiplot layout " << phis.size() << "," << mixtures.size()
    << " title "
    << gp_quote(headed(heading, "Fraction of grains in clusters of size s (mean over seeds), one curve per μ_1/μ_2"))
    << "\n"
    << "set logscale x\nset xrange [0.8:300]\nset grid\n"
    << "set xlabel 'cluster size s (grains)'\nset ylabel 'grain fraction'\n";
  int block = 0;
  bool key_drawn = false;
  for (double phi : phis) {
    // The row's y range: its largest fraction, rounded up to a tenth.
    double row_max = 0;
    for (std::size_t r = 0; r < t.rows.size(); ++r)
      if (std::abs(std::round(t.number(r, c_phi) * 1000) / 1000 - phi) < 1e-9 && !std::isnan(t.number(r, c_frac)))
        row_max = std::max(row_max, t.number(r, c_frac));
    s << "set yrange [0:" << num(std::min(1.0, std::max(0.1, std::ceil(row_max * 1.08 * 10) / 10))) << "]\n";
    for (const auto& mix : mixtures) {
      std::ostringstream cmds;
      bool first = true;
      std::vector<std::string> keys;
      std::map<std::string, std::vector<std::size_t>> rows_of;
      for (std::size_t r = 0; r < t.rows.size(); ++r) {
        if (t.rows[r][c_mix] != mix || std::abs(std::round(t.number(r, c_phi) * 1000) / 1000 - phi) > 1e-9) continue;
        const std::string key = series_key(r);
        if (!rows_of.count(key)) keys.push_back(key);
        rows_of[key].push_back(r);
      }
      for (const auto& key : keys) {
        const auto& rows = rows_of[key];
        const int k = static_cast<int>(std::find(series.begin(), series.end(), key) - series.begin());
        data << "# " << mix << ", phi_1/phi_2 = " << phi_text(phi) << ", " << key << "\n";
        for (std::size_t r : rows)
          data << num(t.number(r, c_size)) << " " << num(t.number(r, c_frac)) << " "
               << num(t.number(r, t.column("clusters_per_run"))) << " " << num(t.number(r, c_n)) << "\n";
        data << "\n\n";
        cmds << (first ? "plot " : ", \\\n     ") << gp_quote(data_name) << " index " << block
             << " using 1:2 with linespoints ps 0.6 lw 1.5 "
             << gnuplot_style(level_style(k, static_cast<int>(series.size()))) << " title "
             << gp_quote(key);
        first = false;
        ++block;
      }
      s << "set title " << gp_quote(mixture_label(mix) + ", φ_1/φ_2 = " + phi_text(phi)) << "\n";
      // One key for the whole figure, in the first panel that has curves.
      if (!first && !key_drawn) {
        s << "set key top right font ',9' opaque\n";
        key_drawn = true;
      } else {
        s << "set key off\n";
      }
      if (first) s << "set label 1 'no data' at graph 0.4,0.5\nplot NaN notitle\nunset label 1\n";
      else s << cmds.str() << "\n";
    }
  }
  s << "unset multiplot\n";
  return {data.str(), s.str()};
}

GnuplotFigure style_sheet_figure(PlotFormat format, const std::string& data_name, const std::string& out_name) {
  std::ostringstream data, s, cmds, labels;
  data << "# magrains style sheet: one short line per style\n# columns: x y\n";
  int block = 0;
  // A short line of `style` at height y from x0, its name to the right.
  auto line = [&](double y, const SeriesStyle& style, const std::string& name, double x0) {
    for (int i = 0; i <= 3; ++i) data << num(x0 + 0.5 * i) << " " << num(y) << "\n";
    data << "\n\n";
    cmds << (block == 0 ? "plot " : ", \\\n     ") << gp_quote(data_name) << " index " << block
         << " using 1:2 with linespoints lw 2 ps 1.2 " << gnuplot_style(style) << " notitle";
    labels << "set label " << block + 1 << " " << gp_quote(name + "   " + style.color) << " at " << num(x0 + 1.8) << ","
           << num(y) << " left font ',11'\n";
    ++block;
  };
  for (std::size_t m = 0; m < kMixtures.size(); ++m) {
    const std::string mix(kMixtures[m]);
    line(static_cast<double>(kDistinctLevels - m), mixture_style(mix), mixture_label(mix), 0);
  }
  for (int k = 0; k < kDistinctLevels; ++k)
    line(static_cast<double>(kDistinctLevels - k), level_style(k, kDistinctLevels),
         "level " + std::to_string(k + 1) + " of " + std::to_string(kDistinctLevels), 5.2);
  s << "# magrains plot --style-sheet: every mark of the plots (regenerate with `gnuplot <this file>`)\n"
    << terminal_line(format, 900, 380, 12) << "set output " << gp_quote(out_name) << "\n"
    << "set title " << gp_quote("Mixtures: colour, filled marker, dash (left). A second variable: levels (right)")
    << "\nunset xtics\nunset ytics\nunset border\nunset key\nset xrange [-0.3:9.6]\nset yrange [0.4:"
    << kDistinctLevels + 0.6 << "]\n"
    << labels.str() << cmds.str() << "\n";
  return {data.str(), s.str()};
}

}  // namespace mg::sweep
