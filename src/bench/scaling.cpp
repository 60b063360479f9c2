#include "bench/scaling.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "bench/gnuplot_figure.hpp"
#include "bench/probes.hpp"
#include "core/atomic_file.hpp"
#include "core/progress.hpp"
#include "run/run_scene.hpp"

namespace mg::bench {
namespace {

constexpr int kPaperGrains = 300;

std::string fmt_g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
constexpr double kPaperArenaDiameter_d = 45.0;

SceneConfig scaled_scene(const ScalingOptions& o, int grains, double cutoff_d) {
  std::vector<std::string> sets = {"scene.dipole_ratio=5.0", "scene.mix_ratio=1.0"};  // the reference scene
  sets.insert(sets.end(), o.base_sets.begin(), o.base_sets.end());
  SceneConfig c = default_config(sets);
  // Set here rather than through --set: the config keys cap N at 5000 for everyday runs.
  c.n_grains = grains;
  c.arena_diameter_d = kPaperArenaDiameter_d * std::sqrt(static_cast<double>(grains) / kPaperGrains);
  c.magnetic_cutoff_d = cutoff_d;
  c.cell_list = cutoff_d > 0;
  return c;
}

}  // namespace

std::vector<ScalingRow> run_scaling(const ScalingOptions& o) {
  std::vector<ScalingRow> rows;
  const int n_runs = static_cast<int>(o.grains.size() * (o.cutoffs_d.size() + 1));
  Progress progress("bench-scaling", "runs");
  for (const double cutoff_d : [&] {
         std::vector<double> c = {0.0};
         c.insert(c.end(), o.cutoffs_d.begin(), o.cutoffs_d.end());
         return c;
       }())
    for (const int n : o.grains) {
      SceneConfig c = scaled_scene(o, n, cutoff_d);
      const int steps = cutoff_d == 0 && n > o.exact_steps_max_n ? o.exact_steps_large : o.steps;
      c.t_max_s = steps * c.dt_s * (1 - 1e-9);
      run::RunOptions ro;
      ro.progress = false;
      const run::RunResult r = run::run_scene(c, ro);
      ScalingRow row;
      row.grains = n;
      row.arena_diameter_d = c.arena_diameter_d;
      row.cutoff_d = cutoff_d;
      row.steps = r.final_state.step;
      const double per = 1e6 / static_cast<double>(std::max<long long>(1, row.steps));
      // The parts are timed by the wall clock; scaled by the run's CPU / wall ratio they add
      // up to its CPU time (a loaded machine stretches every part alike).
      const double cpu_per_wall = r.outcome.wall_s > 0 ? r.outcome.cpu_s / r.outcome.wall_s : 1.0;
      row.box2d_us = per * cpu_per_wall * r.timings.box2d_s;
      row.dipole_us = per * cpu_per_wall * r.timings.magnetic_s;
      row.rest_us = per * cpu_per_wall * (r.timings.propulsion_friction_s + r.timings.readback_s);
      row.cpu_us = per * r.outcome.cpu_s;
      row.force_error = cutoff_d > 0 ? magnetic_force_error(c, r.final_state) : 0.0;
      rows.push_back(row);
      progress.update(static_cast<int>(rows.size()), n_runs,
                      std::to_string(n) + " grains, " + (cutoff_d > 0 ? "cutoff" : "exact"));
    }
  progress.finish();
  return rows;
}

std::string scaling_table(const std::vector<ScalingRow>& rows) {
  std::ostringstream md;
  md << "| N | arena D (d) | dipole sum | steps | Box2D us | dipole us | rest us | step CPU us | step / smallest-N step "
        "| RMS force error |\n|---|---|---|---|---|---|---|---|---|---|\n";
  char line[320];
  for (const ScalingRow& r : rows) {
    double first = 0;  // the smallest N of the same dipole sum
    for (const ScalingRow& q : rows)
      if (q.cutoff_d == r.cutoff_d) {
        first = q.cpu_us;
        break;
      }
    char sum[48], err[24] = "0";
    if (r.cutoff_d > 0) {
      std::snprintf(sum, sizeof sum, "cutoff %g d, cell list", r.cutoff_d);
      std::snprintf(err, sizeof err, "%.2f %%", 100 * r.force_error);
    } else {
      std::snprintf(sum, sizeof sum, "exact");
    }
    std::snprintf(line, sizeof line, "| %d | %.1f | %s | %lld | %.0f | %.0f | %.0f | %.0f | %.1f | %s |\n",
                  r.grains, r.arena_diameter_d, sum, r.steps, r.box2d_us, r.dipole_us, r.rest_us, r.cpu_us,
                  first > 0 ? r.cpu_us / first : 0.0, err);
    md << line;
  }
  return md.str();
}

bool draw_scaling_plot(const std::filesystem::path& dir, const std::vector<ScalingRow>& rows) {
  // One block per dipole sum (blank lines between: gnuplot's index).
  std::ostringstream dat;
  double last_cutoff = -1;
  int blocks = 0;
  std::vector<double> block_cutoff_d;
  for (const ScalingRow& r : rows) {
    if (r.cutoff_d != last_cutoff) {
      dat << (blocks++ ? "\n\n" : "") << "# cutoff_d " << r.cutoff_d
          << "\n# grains cpu_us_per_step box2d_us dipole_us rest_us\n";
      last_cutoff = r.cutoff_d;
      block_cutoff_d.push_back(r.cutoff_d);
    }
    dat << r.grains << ' ' << r.cpu_us << ' ' << r.box2d_us << ' ' << r.dipole_us << ' ' << r.rest_us << '\n';
  }
  write_file_atomically(dir / "scaling.dat", dat.str());
  const std::string data = "'" + (dir / "scaling.dat").string() + "'";
  return run_gnuplot_figure(dir, "scaling", [&](const std::string& png) {
    std::ostringstream gp;
    gp << "# magrains bench-scaling: draws scaling.png\n"
       << "set terminal pngcairo size 900,620 font 'DejaVu Sans,11'\n"
       << "set output '" << png << "'\n"
       << "set title 'magrains bench-scaling: cost of a step against N (DD, {/Symbol m}_1/{/Symbol m}_2 = 5, packing of the paper)'\n"
       << "set logscale xy\nset grid\nset key top left font ',9'\n"
       << "set xlabel 'grains N'\nset ylabel 'CPU microseconds per step'\n"
       << "set xrange [200:15000]\n"
       << "lin(x) = " << (rows.empty() ? 1.0 : rows.front().cpu_us) << " * x / " << (rows.empty() ? 300 : rows.front().grains)
       << "\n"
       << "plot " << data << " index 0 using 1:2 with linespoints pt 7 lw 2 lc rgb '#0072B2' title 'exact sum: step', "
       << data << " index 0 using 1:4 with linespoints pt 6 dt 2 lc rgb '#0072B2' title 'exact sum: dipole part'";
    const char* colours[] = {"#D55E00", "#009E73", "#CC79A7", "#E69F00"};
    for (int b = 1; b < blocks; ++b) {
      const std::string c = colours[(b - 1) % 4], name = "cutoff " + fmt_g(block_cutoff_d[b]) + " d + cell list";
      gp << ", " << data << " index " << b << " using 1:2 with linespoints pt 5 lw 2 lc rgb '" << c << "' title '" << name
         << ": step', " << data << " index " << b << " using 1:4 with linespoints pt 4 dt 2 lc rgb '" << c << "' title '"
         << name << ": dipole part', " << data << " index " << b << " using 1:3 with linespoints pt 3 dt 3 lc rgb '" << c
         << "' title '" << name << ": Box2D part'";
    }
    gp << ", lin(x) with lines dt 4 lc rgb '#777777' title 'linear from the 300-grain step'\n";
    return gp.str();
  });
}

}  // namespace mg::bench
