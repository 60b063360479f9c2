#include "sweep/series_figure.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <sstream>

#include "core/error.hpp"
#include "core/number_text.hpp"
#include "core/units.hpp"
#include "sweep/figure_layout.hpp"
#include "sweep/plot_style.hpp"

namespace mg::sweep {
double fw_d_J(const SceneConfig& config) { return config.weight_N() * units::kD_m; }

bool is_series_table(const CsvTable& t) { return !t.header.empty() && t.header.front() == "t_s"; }

GnuplotFigure series_figure(const CsvTable& t, const std::string& title, PlotFormat format,
                            const std::string& data_name, const std::string& out_name, double width_cm,
                            double fw_d_joules) {
  const int c_t = t.column("t_s"), c_e = t.column("kinetic_energy_J"), c_k1 = t.column("k1_mean"),
            c_k = t.column("k_mean"), c_cl = t.column("clusters"), c_mo = t.column("monomers"),
            c_big = t.column("largest_cluster");
  if (t.rows.empty()) throw InputError(t.source + ": no rows to plot");
  std::ostringstream data;
  const bool in_fwd = fw_d_joules > 0;
  data << "# magrains time series: t_s k1_mean k_mean clusters monomers largest_cluster "
       << (in_fwd ? "kinetic_energy_fwd (F_w d = m g d)" : "kinetic_energy_J") << "\n";
  char buf[256];
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double e = t.number(r, c_e) / (in_fwd ? fw_d_joules : 1.0);
    std::snprintf(buf, sizeof buf, "%.6g %.6g %.6g %.6g %.6g %.6g %.6g\n", t.number(r, c_t), t.number(r, c_k1),
                  t.number(r, c_k), t.number(r, c_cl), t.number(r, c_mo), t.number(r, c_big),
                  e > 0 ? e : std::nan(""));  // log scale: a resting start is left out
    data << buf;
  }
  const std::string d = gnuplot_string(data_name);
  auto line = [&](int column, int series, const std::string& key) {
    return d + " using 1:" + std::to_string(column) + " with linespoints lw 1.5 ps 0.35 " +
           gnuplot_style(level_style(series, 2)) + " title " + gnuplot_string(key);
  };
  const PanelGrid grid = panel_grid(width_cm, 4, 2, 0.7);
  std::ostringstream s;
  s << "# magrains plot: time series of one run (regenerate the figure with `gnuplot <this file>`)\n"
    << terminal_line(format, grid.page) << "set output " << gnuplot_string(out_name) << "\n"
    << "set multiplot layout " << grid.rows << "," << grid.columns << " title " << gnuplot_string(title) << "\n"
    << "set grid\nset xlabel 't (s)'\nset key bottom right opaque\n"
    << "set title 'Mean contacts per grain'\nset ylabel 'contacts'\n"
    << "plot " << line(2, 0, "⟨k_1⟩") << ", \\\n     " << line(3, 1, "⟨k⟩") << "\n"
    << "set title 'Clusters of two or more, and monomers'\nset ylabel 'count'\nset key top right\n"
    << "plot " << line(4, 0, "clusters") << ", \\\n     " << line(5, 1, "monomers") << "\n"
    << "set title 'Largest cluster'\nset ylabel 'grains'\nset key off\n"
    << "plot " << line(6, 0, "largest cluster") << "\n"
    << "set title 'Kinetic energy'\nset ylabel " << gnuplot_string(in_fwd ? "E_{kin} (F_w d)" : "E_{kin} (J)")
    << "\nset logscale y\nset format y '10^{%L}'\n"
    << "plot " << line(7, 0, "kinetic energy") << "\n"
    << "unset multiplot\n";
  return {data.str(), s.str(), grid.page};
}

bool is_series_aggregate_table(const CsvTable& t) { return t.has_column("point") && t.has_column("t_s"); }

GnuplotFigure series_aggregate_figure(const CsvTable& t, const Figure3Options& options, const std::string& data_name,
                                      const std::string& out_name) {
  struct Panel {
    const char* metric;
    const char* title;
    const char* ylabel;
    bool log;
  };
  static const Panel panels[] = {{"k1_mean", "Mean contacts of a type-1 grain ⟨k_1⟩", "⟨k_1⟩", false},
                                 {"clusters", "Clusters of two or more", "count", false},
                                 {"largest_cluster", "Largest cluster", "grains", false},
                                 {"kinetic_energy_fwd", "Kinetic energy", "E_{kin} (F_w d)", true}};
  const int c_point = t.column("point"), c_hash = t.column("point_hash"), c_mix = t.column("mixture"),
            c_mu = t.column("dipole_ratio"), c_phi = t.column("mix_ratio"), c_t = t.column("t_s"), c_n = t.column("n");
  const std::string spread_name = options.band == Band::Sd ? "sd" : "se";
  std::vector<std::array<int, 2>> cols;  // per panel: mean and spread column
  const Panel energy_in_joules{"kinetic_energy_J", "Kinetic energy", "E_{kin} (J)", true};
  // A table written before the F_w d columns: the energy in joules.
  const bool joules = !t.has_column("kinetic_energy_fwd_mean");
  const auto panel = [&](std::size_t p) -> const Panel& { return p == 3 && joules ? energy_in_joules : panels[p]; };
  for (std::size_t p = 0; p < std::size(panels); ++p)
    cols.push_back({t.column(std::string(panel(p).metric) + "_mean"),
                    t.column(std::string(panel(p).metric) + "_" + spread_name)});
  if (t.rows.empty()) throw InputError(t.source + ": no rows to plot");
  const auto extras = extra_columns(t);

  // Curves: consecutive rows of one point.
  std::vector<std::vector<std::size_t>> curves;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const bool same = !curves.empty() && t.rows[curves.back().front()][c_point] == t.rows[r][c_point] &&
                      t.rows[curves.back().front()][c_hash] == t.rows[r][c_hash];
    if (!same) curves.emplace_back();
    curves.back().push_back(r);
  }
  // Curves in the paper's order of mixtures (docs/figures.md), the table's order within one.
  std::stable_sort(curves.begin(), curves.end(), [&](const auto& a, const auto& b) {
    return mixture_rank(t.rows[a.front()][c_mix]) < mixture_rank(t.rows[b.front()][c_mix]);
  });
  bool one_mixture = true;
  int n_min = 1 << 30, n_max = 0;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    one_mixture = one_mixture && t.rows[r][c_mix] == t.rows.front()[c_mix];
    n_min = std::min(n_min, static_cast<int>(t.number(r, c_n)));
    n_max = std::max(n_max, static_cast<int>(t.number(r, c_n)));
  }

  const bool spread = options.spread != Spread::None;
  std::ostringstream data;
  data << "# magrains time series over seeds: per point, t_s then for <k_1>, clusters, largest cluster and kinetic "
          "energy: mean, mean - "
       << spread_name << ", mean + " << spread_name << "\n";
  // A curve's words: its mixture, mu_1/mu_2, phi_1/phi_2 and extra axes. What all curves share
  // is said once, as the key's title, so that each entry is short enough to sit abreast.
  std::vector<std::vector<std::string>> parts;
  for (const auto& rows : curves) {
    const std::size_t r0 = rows.front();
    parts.push_back({mixture_label(t.rows[r0][c_mix]), "μ_{1}/μ_{2} = " + ratio_text(t.number(r0, c_mu)),
                     "φ_{1}/φ_{2} = " + ratio_text(t.number(r0, c_phi))});
    if (!extras.empty()) parts.back().push_back(extras_label(t, r0, extras));
  }
  std::vector<bool> shared(parts.front().size(), true);
  for (const auto& p : parts)
    for (std::size_t i = 0; i < p.size(); ++i) shared[i] = shared[i] && p[i] == parts.front()[i];
  // One curve, or curves alike in every word: the mixture still names each entry.
  if (curves.size() == 1 || std::all_of(shared.begin(), shared.end(), [](bool b) { return b; })) shared[0] = false;
  std::string key_title;
  std::vector<std::string> titles;
  for (const auto& p : parts) {
    std::string title;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!shared[i]) title += (title.empty() ? "" : ", ") + p[i];
    titles.push_back(literal(title));
  }
  for (std::size_t i = 0; i < shared.size(); ++i)
    if (shared[i]) key_title += (key_title.empty() ? "" : ", ") + parts.front()[i];
  char buf[64];
  for (const auto& rows : curves) {
    const std::size_t r0 = rows.front();
    data << "# " << t.rows[r0][c_point] << "\n";
    for (std::size_t r : rows) {
      std::snprintf(buf, sizeof buf, "%.6g", t.number(r, c_t));
      data << buf;
      for (std::size_t p = 0; p < cols.size(); ++p) {
        const double mean = t.number(r, cols[p][0]), w = t.number(r, cols[p][1]);
        const double half = spread && std::isfinite(w) ? w : 0.0;
        double v[3] = {mean, mean - half, mean + half};
        for (double x : v) {
          std::snprintf(buf, sizeof buf, " %.6g", panel(p).log && !(x > 0) ? std::nan("") : x);
          data << buf;
        }
      }
      data << "\n";
    }
    data << "\n\n";
  }

  const std::string d = gnuplot_string(data_name);
  const std::string spread_text = !spread ? "means only"
                                  : std::string(options.spread == Spread::Band ? "shaded" : "bars") +
                                        (options.band == Band::Sd ? ": ± 1 sd over seeds" : ": ± 1 standard error of the mean");
  const std::string seeds = n_min == n_max ? std::to_string(n_min) : std::to_string(n_min) + "-" + std::to_string(n_max);
  // Four panels, two abreast, and one key for the figure below them (figure_layout.hpp): a
  // key inside a panel covered its curves and was cut at the page's edge.
  const FigureLayout layout(options.width_cm, static_cast<int>(cols.size()), 2, 0.7,
                            "Measured over time: mean of " + seeds + " seeds per point (" + spread_text + ")",
                            static_cast<int>(curves.size()), !key_title.empty());
  std::vector<KeyEntry> key;
  std::ostringstream s;
  s << "# magrains plot: time series of sweep points over their seeds (regenerate with `gnuplot <this file>`)\n"
    << terminal_line(options.format, layout.page()) << "set output " << gnuplot_string(out_name) << "\n"
    << "set multiplot title " << layout.heading() << "\n"
    << "set grid\nset key off\nset style fill transparent solid 0.15 noborder\n";
  for (std::size_t p = 0; p < cols.size(); ++p) {
    // Each panel its own quantity, so each its own y label.
    s << layout.place(static_cast<int>(p), "'t (s)'", gnuplot_string(panel(p).ylabel)) << "set ylabel "
      << gnuplot_string(panel(p).ylabel) << "\nset title " << gnuplot_string(panel(p).title) << "\n"
      << (panel(p).log ? "set logscale y\nset format y '10^{%L}'\n" : "unset logscale y\nset format y '% h'\n");
    const int m = 2 + 3 * static_cast<int>(p);
    for (std::size_t k = 0; k < curves.size(); ++k) {
      const std::size_t r0 = curves[k].front();
      const SeriesStyle style = one_mixture ? level_style(static_cast<int>(k), static_cast<int>(curves.size()))
                                            : mixture_style(t.rows[r0][c_mix]);
      if (p == 0) {
        KeyEntry entry;
        entry.title = gnuplot_string(titles[k]);
        entry.style = style;
        key.push_back(entry);
      }
      const std::string block = d + " index " + std::to_string(k);
      const std::string color = "lc rgb '" + style.color + "'";
      s << (k == 0 ? "plot " : ", \\\n     ");
      if (options.spread == Spread::Band)
        s << block << " using 1:" << m + 1 << ":" << m + 2 << " with filledcurves " << color << " notitle, \\\n     ";
      if (options.spread == Spread::Bars)
        s << block << " using 1:" << m << ":" << m + 1 << ":" << m + 2 << " with yerrorbars " << color
          << " pt " << style.point_type << " ps 0.3 lw 1 notitle, \\\n     ";
      s << block << " using 1:" << m << " with linespoints pointinterval 20 ps 0.4 lw 1.5 " << gnuplot_style(style)
        << " notitle";
    }
    s << "\n";
  }
  s << layout.key(key, key_title.empty() ? "" : gnuplot_string(literal(key_title))) << "unset multiplot\n";
  return {data.str(), s.str(), layout.page()};
}

}  // namespace mg::sweep
