#include "bench/pareto_plot.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "bench/gnuplot_figure.hpp"
#include "core/atomic_file.hpp"
#include "sweep/plot_style.hpp"

namespace mg::bench {

std::vector<bool> pareto_front(const std::vector<ParetoPoint>& p) {
  std::vector<bool> front(p.size(), true);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < p.size() && front[i]; ++j) {
      const bool no_worse = p[j].cpu_s_per_sim_s <= p[i].cpu_s_per_sim_s && p[j].probe_error <= p[i].probe_error;
      const bool better = p[j].cpu_s_per_sim_s < p[i].cpu_s_per_sim_s || p[j].probe_error < p[i].probe_error;
      if (j != i && no_worse && better) front[i] = false;
    }
  return front;
}

bool draw_pareto_plot(const std::filesystem::path& dir, const std::vector<ParetoPoint>& points, int seeds) {
  const std::vector<bool> front = pareto_front(points);
  // Columns: 1 time, 2 probe error, 3 |d<k_1>|, 4 se, 5 p, 6 on front, 7 label on panel b, 8 name.
  std::ostringstream dat;
  dat << "# cpu_s_per_sim_s probe_error abs_dk1 dk1_se dk1_p on_front label_b name\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    const ParetoPoint& q = points[i];
    // Panel b names the reference, the defaults and every variant whose <k_1> differs at p < 0.05.
    const bool label_b = i < 2 || q.dk1_p < 0.05;
    dat << q.cpu_s_per_sim_s << ' ' << q.probe_error << ' ' << std::abs(q.dk1) << ' ' << q.dk1_se << ' ' << q.dk1_p
        << ' ' << front[i] << ' ' << label_b << " \"" << q.name << "\"\n";
  }
  write_file_atomically(dir / "pareto.dat", dat.str());

  const std::string data = sweep::gnuplot_string((dir / "pareto.dat").string());
  return run_gnuplot_figure(dir, "pareto", [&](const std::string& png) {
    std::ostringstream gp;
    gp << "# magrains bench: draws pareto.png; paths are relative to where it ran\n"
       << "set terminal pngcairo size 1400,620 font 'DejaVu Sans,11'\n"
       << "set output " << sweep::gnuplot_string(png) << "\n"
       << "set multiplot layout 1,2 title 'magrains bench: speed against error, DD, {/Symbol m}_1/{/Symbol m}_2 = 5, "
       << "{/Symbol f}_1/{/Symbol f}_2 = 1, " << seeds << " seeds per variant'\n"
       << "set key off\nset grid\nset logscale x\nset xlabel 'CPU seconds per simulated second (median, one core)'\n"
       << "set title '(a) worst probe error (force sum, two-body contact time, sliding distance); line: Pareto front'\n"
       << "set logscale y\nset ylabel 'relative error'\n"
       << "plot " << data << " using 1:($6 > 0 ? $2 : 1/0) smooth unique with lines lw 2 lc rgb '#D55E00', "
       << data << " using 1:2 with points pt 7 ps 1.2 lc rgb '#0072B2', "
       << data << " using 1:($6 > 0 ? $2 : 1/0):8 with labels offset 0.8,0.6 left font ',9'\n"
       << "set title '(b) final <k_1> against the reference (bars: standard error); named: p < 0.05'\n"
       << "unset logscale y\nset yrange [0:*]\nset ylabel '|<k_1> - <k_1>_{ref}|'\n"
       << "plot " << data << " using 1:3:4 with yerrorbars pt 7 ps 1.2 lc rgb '#0072B2', "
       << data << " using 1:($7 > 0 ? $3 : 1/0):8 with labels offset 0.8,0.6 left font ',9'\n"
       << "unset multiplot\n";
    return gp.str();
  });
}

}  // namespace mg::bench
