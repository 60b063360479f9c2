#include "sweep/figures.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "core/error.hpp"

namespace mg::sweep {
namespace {

const std::set<std::string> kFixedColumns = {"point", "mixture", "dipole_ratio", "mix_ratio", "point_hash"};

std::string num(double v) {
  if (std::isnan(v)) return "NaN";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string mixture_color(const std::string& m) {
  if (m == "DD") return "#1f77b4";
  if (m == "TT") return "#d62728";
  if (m == "DT") return "#2ca02c";
  if (m == "TD") return "#9467bd";
  return "#7f7f7f";
}

// Extra-axis columns (those between mix_ratio and point_hash) that take more than one
// value: a one-value axis labels nothing.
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

std::string extras_label(const CsvTable& t, std::size_t row, const std::vector<int>& cols) {
  std::string s;
  for (int c : cols) {
    std::string key = t.header[c].substr(t.header[c].find('.') + 1);
    s += (s.empty() ? "" : ", ") + key + " " + t.rows[row][c];
  }
  return s;
}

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

std::string gp_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// Enhanced-text titles: a literal underscore must be escaped (else it is a subscript).
std::string literal(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '_' ? std::string("\\_") : std::string(1, c);
  return out;
}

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

std::string phi_text(double phi) {
  char buf[32];
  std::snprintf(buf, sizeof buf, phi == 1.0 ? "%.2f" : "%.3g", phi);
  return buf;
}

}  // namespace

GnuplotFigure figure3(const CsvTable& t, Band band, const std::string& data_name, const std::string& png_name) {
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
  const std::vector<std::string> order = {"DD", "TT", "DT", "TD"};
  std::stable_sort(curve_keys.begin(), curve_keys.end(), [&](const std::string& a, const std::string& b) {
    auto rank = [&](const std::string& k) {
      auto it = std::find(order.begin(), order.end(), curves[k].mixture);
      return it - order.begin();
    };
    if (rank(a) != rank(b)) return rank(a) < rank(b);
    return natural_less(curves[a].extras, curves[b].extras);
  });
  std::vector<std::string> extra_list;
  std::set<std::string> mixtures_present;
  for (auto& k : curve_keys) {
    mixtures_present.insert(curves[k].mixture);
    if (std::find(extra_list.begin(), extra_list.end(), curves[k].extras) == extra_list.end())
      extra_list.push_back(curves[k].extras);
  }
  // One mixture: colour by extra-axis value instead (the mixture is in the title).
  const bool colour_by_extra = mixtures_present.size() == 1 && extra_list.size() > 1;
  const char* extra_palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2"};

  std::ostringstream data, plot_cmds;
  data << "# magrains Figure 3 data: <k_1> against mu_1/mu_2; band = mean -+ " << (band == Band::Sd ? "sd" : "se")
       << "\n# columns: mu_1/mu_2  k1_mean  band_low  band_high  k1_sd  k1_se  n\n";
  int block = 0;
  double ymax = 0;
  std::vector<std::string> panels;
  for (std::size_t p = 0; p < phis.size(); ++p) {
    std::ostringstream cmds;
    bool first = true;
    for (const auto& key : curve_keys) {
      const Curve& cv = curves[key];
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
        const double half = std::isnan(w) ? 0 : w;
        ymax = std::max(ymax, mean + half);
        data << num(t.number(r, c_mu)) << " " << num(mean) << " " << num(mean - half) << " " << num(mean + half) << " "
             << num(sd) << " " << num(se) << " " << num(t.number(r, c_n)) << "\n";
      }
      data << "\n\n";
      const auto variant = std::find(extra_list.begin(), extra_list.end(), cv.extras) - extra_list.begin();
      const std::string color = colour_by_extra ? extra_palette[variant % 7] : mixture_color(cv.mixture);
      const auto dash = colour_by_extra ? 1 : variant + 1;
      const std::string title = literal(cv.mixture + (cv.extras.empty() ? "" : " (" + cv.extras + ")"));
      cmds << (first ? "plot " : ", \\\n     ") << gp_quote(data_name) << " index " << block
           << " using 1:3:4 with filledcurves lc rgb '" << color << "' notitle, \\\n     '' index " << block
           << " using 1:2 with linespoints lw 2 pt 7 ps 0.8 dt " << dash << " lc rgb '" << color << "' title "
           << gp_quote(title);
      first = false;
      ++block;
    }
    char title[128];
    std::snprintf(title, sizeof title, "(%c) φ_1/φ_2 = %s", char('a' + p), phi_text(phis[p]).c_str());
    panels.push_back(std::string("set title ") + gp_quote(title) + "\n" + cmds.str() + "\n");
  }
  const std::string band_text = band == Band::Sd ? "shaded: mean ± 1 sd over seeds" : "shaded: mean ± 1 standard error";
  const std::string seeds = n_min == n_max ? std::to_string(n_min) : std::to_string(n_min) + "-" + std::to_string(n_max);
  std::ostringstream s;
  s << "# magrains plot: Figure 3 (regenerate the PNG with `gnuplot " << "<this file>`)\n"
    << "set terminal pngcairo size " << 520 * phis.size() + 60 << ",560 enhanced font 'DejaVu Sans,12'\n"
    << "set output " << gp_quote(png_name) << "\n"
    << "set multiplot layout 1," << phis.size() << " title "
    << gp_quote("⟨k_1⟩ against μ_1/μ_2 (" + seeds + " seeds per point; " + band_text + ")") << "\n"
    << "set xlabel 'μ_1/μ_2'\nset ylabel '⟨k_1⟩'\nset xrange [0.8:5.2]\nset xtics 1\n"
    << "set yrange [0:" << num(std::ceil(std::max(ymax, 1.0) * 1.1 * 2) / 2) << "]\n"
    << "set grid\nset key top left font ',10'\nset style fill transparent solid 0.18 noborder\n";
  for (const auto& p : panels) s << p;
  s << "unset multiplot\n";
  return {data.str(), s.str()};
}

GnuplotFigure cluster_size_figure(const CsvTable& t, const std::string& data_name, const std::string& png_name) {
  const int c_mix = t.column("mixture"), c_mu = t.column("dipole_ratio"), c_phi = t.column("mix_ratio");
  const int c_size = t.column("size"), c_frac = t.column("grain_fraction"), c_n = t.column("n");
  const auto extras = extra_columns(t);
  if (t.rows.empty()) throw InputError(t.source + ": no cluster sizes to plot");
  const auto phis = distinct(t, c_phi);
  std::vector<std::string> mixtures;
  for (const char* m : {"DD", "TT", "DT", "TD"})
    for (std::size_t r = 0; r < t.rows.size(); ++r)
      if (t.rows[r][c_mix] == m) {
        mixtures.push_back(m);
        break;
      }
  const auto mus = distinct(t, c_mu);
  std::ostringstream data, s;
  data << "# magrains cluster-size data: fraction of grains in clusters of s grains (mean over seeds)\n"
       << "# columns: s  grain_fraction  clusters_per_run  n\n";
  s << "# magrains plot: cluster-size distribution\n"
    << "set terminal pngcairo size " << 380 * mixtures.size() + 60 << "," << 300 * phis.size() + 60
    << " enhanced font 'DejaVu Sans,10'\n"
    << "set output " << gp_quote(png_name) << "\n"
    << "set multiplot layout " << phis.size() << "," << mixtures.size()
    << " title 'Fraction of grains in clusters of size s (mean over seeds), one curve per μ_1/μ_2'\n"
    << "set logscale x\nset xrange [0.8:300]\nset yrange [0:1]\nset grid\nset key top right font ',9'\n"
    << "set xlabel 'cluster size s (grains)'\nset ylabel 'grain fraction'\n";
  int block = 0;
  const char* palette[] = {"#440154", "#3b528b", "#21918c", "#5ec962", "#c8a800", "#fde725"};
  for (double phi : phis) {
    for (const auto& mix : mixtures) {
      std::ostringstream cmds;
      bool first = true;
      std::vector<std::string> keys;
      std::map<std::string, std::vector<std::size_t>> rows_of;
      for (std::size_t r = 0; r < t.rows.size(); ++r) {
        if (t.rows[r][c_mix] != mix || std::abs(std::round(t.number(r, c_phi) * 1000) / 1000 - phi) > 1e-9) continue;
        const std::string key = "μ_1/μ_2 = " + t.rows[r][c_mu] +
                                (extras.empty() ? "" : " (" + literal(extras_label(t, r, extras)) + ")");
        if (!rows_of.count(key)) keys.push_back(key);
        rows_of[key].push_back(r);
      }
      for (const auto& key : keys) {
        const auto& rows = rows_of[key];
        const double mu = t.number(rows.front(), c_mu);
        const auto mi = std::find(mus.begin(), mus.end(), std::round(mu * 1000) / 1000) - mus.begin();
        data << "# " << mix << ", phi_1/phi_2 = " << phi_text(phi) << ", " << key << "\n";
        for (std::size_t r : rows)
          data << num(t.number(r, c_size)) << " " << num(t.number(r, c_frac)) << " "
               << num(t.number(r, t.column("clusters_per_run"))) << " " << num(t.number(r, c_n)) << "\n";
        data << "\n\n";
        cmds << (first ? "plot " : ", \\\n     ") << gp_quote(data_name) << " index " << block
             << " using 1:2 with linespoints pt 7 ps 0.5 lw 1.5 lc rgb '" << palette[mi % 6] << "' title "
             << gp_quote(key);
        first = false;
        ++block;
      }
      s << "set title " << gp_quote(mix + ", φ_1/φ_2 = " + phi_text(phi)) << "\n";
      if (first) s << "set label 1 'no data' at graph 0.4,0.5\nplot NaN notitle\nunset label 1\n";
      else s << cmds.str() << "\n";
    }
  }
  s << "unset multiplot\n";
  return {data.str(), s.str()};
}

}  // namespace mg::sweep
