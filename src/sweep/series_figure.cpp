#include "sweep/series_figure.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.hpp"
#include "sweep/plot_style.hpp"

namespace mg::sweep {
namespace {

std::string quoted(const std::string& s) { return gnuplot_string(s); }

}  // namespace

bool is_series_table(const CsvTable& t) { return !t.header.empty() && t.header.front() == "t_s"; }

GnuplotFigure series_figure(const CsvTable& t, const std::string& title, PlotFormat format,
                            const std::string& data_name, const std::string& out_name) {
  const int c_t = t.column("t_s"), c_e = t.column("kinetic_energy_J"), c_k1 = t.column("k1_mean"),
            c_k = t.column("k_mean"), c_cl = t.column("clusters"), c_mo = t.column("monomers"),
            c_big = t.column("largest_cluster");
  if (t.rows.empty()) throw InputError(t.source + ": no rows to plot");
  std::ostringstream data;
  data << "# magrains time series: t_s k1_mean k_mean clusters monomers largest_cluster kinetic_energy_J\n";
  char buf[256];
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double e = t.number(r, c_e);
    std::snprintf(buf, sizeof buf, "%.6g %.6g %.6g %.6g %.6g %.6g %.6g\n", t.number(r, c_t), t.number(r, c_k1),
                  t.number(r, c_k), t.number(r, c_cl), t.number(r, c_mo), t.number(r, c_big),
                  e > 0 ? e : std::nan(""));  // log scale: a resting start is left out
    data << buf;
  }
  const std::string d = quoted(data_name);
  auto line = [&](int column, int series, const std::string& key) {
    return d + " using 1:" + std::to_string(column) + " with linespoints lw 2 ps 0.6 " +
           gnuplot_style(series_style(series, series)) + " title " + quoted(key);
  };
  std::ostringstream s;
  s << "# magrains plot: time series of one run (regenerate the figure with `gnuplot <this file>`)\n"
    << terminal_line(format, 1100, 760, 11) << "set output " << quoted(out_name) << "\n"
    << "set multiplot layout 2,2 title " << quoted(title) << "\n"
    << "set grid\nset xlabel 't (s)'\nset key bottom right font ',10' opaque\n"
    << "set title 'Mean contacts per grain'\nset ylabel 'contacts'\n"
    << "plot " << line(2, 0, "⟨k_1⟩") << ", \\\n     " << line(3, 1, "⟨k⟩") << "\n"
    << "set title 'Clusters of two or more, and monomers'\nset ylabel 'count'\nset key top right\n"
    << "plot " << line(4, 0, "clusters") << ", \\\n     " << line(5, 1, "monomers") << "\n"
    << "set title 'Largest cluster'\nset ylabel 'grains'\nset key off\n"
    << "plot " << line(6, 0, "largest cluster") << "\n"
    << "set title 'Kinetic energy'\nset ylabel 'E_{kin} (J)'\nset logscale y\nset format y '10^{%L}'\n"
    << "plot " << line(7, 0, "kinetic energy") << "\n"
    << "unset multiplot\n";
  return {data.str(), s.str()};
}

}  // namespace mg::sweep
