#include "bench/speed_vs_error.hpp"

#include <sys/utsname.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "analysis/overlap.hpp"
#include "bench/pareto_plot.hpp"
#include "bench/probes.hpp"
#include "bench/stats.hpp"
#include "core/atomic_file.hpp"
#include "core/clock.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "run/batch.hpp"
#include "run/run_scene.hpp"
#include "scene/placement.hpp"

namespace mg::bench {
namespace {

struct RunRecord {
  double wall_s = 0, cpu_s = 0, sim_s = 0, k1 = 0, clusters = 0, overlap_d = 0;
  physics::StepTimings timings;
  long long steps = 0;
  std::string stop;
  State final_state;
  std::vector<double> ke_history_fwd;  // every 100 steps, seed 1 only
};

std::string machine_line() {
  std::string cpu = "unknown CPU";
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  double load[3] = {0, 0, 0};
  getloadavg(load, 3);
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s, %ld cores, load average %.2f", cpu.c_str(), sysconf(_SC_NPROCESSORS_ONLN), load[0]);
  return buf;
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// What skipping grains without a dipole buys: the dipole-sum cost per step over the first
// second of the base scene with both types magnetic, type-2 dipoles off, and none.
std::string dipole_cost_lines(const std::vector<std::string>& base_sets) {
  struct Case {
    const char* name;
    std::vector<std::string> sets;
  };
  const Case cases[] = {{"both types", {}},
                        {"type-2 dipoles off", {"scene.dipole_type2=0.0"}},
                        {"no dipoles", {"scene.dipole_type2=0.0", "scene.dipole_ratio=0.0"}}};
  std::ostringstream out;
  out << "\nDipole work, first second of the base scene (us per step of the dipole sum):";
  for (const Case& c : cases) {
    std::vector<std::string> sets = base_sets;
    sets.insert(sets.end(), c.sets.begin(), c.sets.end());
    sets.emplace_back("stop.t_max_s=1.0");
    const SceneConfig config = default_config(sets);
    const State initial = initial_state(config);
    int dipoles = 0;
    for (const Grain& g : initial.grains) dipoles += g.mu != 0;
    run::RunOptions ro;
    ro.progress = false;
    const run::RunResult r = run::run_scene(config, ro);
    out << (&c == cases ? " " : "; ") << c.name << " (" << dipoles << " dipoles) "
        << fmt("%.1f", 1e6 * r.timings.magnetic_s / static_cast<double>(std::max<std::int64_t>(1, r.final_state.step)));
  }
  out << ".\n";
  return out.str();
}

}  // namespace

std::vector<Variant> standard_variants() {
  const SceneConfig d = default_config();
  const std::string defaults = fmt("defaults (dt %g ms, ", 1e3 * d.dt_s) + std::to_string(d.velocity_iterations) + "/" +
                               std::to_string(d.position_iterations) + " it, P " + std::to_string(d.period_steps) + ")";
  return {
      {"reference (dt 0.5 ms, 20/10 it)", "reference",
       {"physics.dt_s=0.0005", "physics.velocity_iterations=20", "physics.position_iterations=10"}},
      {defaults, "defaults", {}},
      {"dt 0.25 ms", "dt", {"physics.dt_s=0.00025"}},
      {"dt 2 ms", "dt", {"physics.dt_s=0.002"}},
      {"dt 4 ms", "dt", {"physics.dt_s=0.004"}},
      {"iterations 50/50", "iterations", {"physics.velocity_iterations=50", "physics.position_iterations=50"}},
      {"iterations 8/3", "iterations", {"physics.velocity_iterations=8", "physics.position_iterations=3"}},
      {"iterations 2/1", "iterations", {"physics.velocity_iterations=2", "physics.position_iterations=1"}},
      {"cutoff 8 d", "cutoff", {"physics.magnetic_cutoff_d=8.0"}},
      {"cutoff 6 d", "cutoff", {"physics.magnetic_cutoff_d=6.0"}},
      {"cutoff 4 d", "cutoff", {"physics.magnetic_cutoff_d=4.0"}},
      {"cutoff 3 d", "cutoff", {"physics.magnetic_cutoff_d=3.0"}},
      {"cutoff 6 d + cell list", "cutoff", {"physics.magnetic_cutoff_d=6.0", "physics.cell_list=true"}},
      {"cutoff 4 d + cell list", "cutoff", {"physics.magnetic_cutoff_d=4.0", "physics.cell_list=true"}},
      {"cutoff 3 d + cell list", "cutoff", {"physics.magnetic_cutoff_d=3.0", "physics.cell_list=true"}},
      {"float force sum", "precision", {"physics.force_precision=float"}},
      {"seed base friction", "friction", {"physics.base_friction=seed"}},
      {"sleeping off", "sleep", {"physics.sleep=false"}},
      {"min_time 100 s, sleeping on", "min_time", {"stop.min_time_s=100.0"}},
      {"min_time 100 s, sleeping off", "min_time", {"stop.min_time_s=100.0", "physics.sleep=false"}},
  };
}

std::string run_speed_vs_error(const BenchOptions& o) {
  std::vector<Variant> variants;
  for (const Variant& v : standard_variants())
    if (o.only.empty() || v.group == "reference" || v.group == "defaults" ||
        std::find(o.only.begin(), o.only.end(), v.group) != o.only.end())
      variants.push_back(v);
  std::vector<SceneConfig> configs;
  for (const Variant& v : variants) {
    std::vector<std::string> sets = o.base_sets;
    sets.insert(sets.end(), v.sets.begin(), v.sets.end());
    configs.push_back(default_config(sets));
  }
  ensure_directory(o.out_dir);
  const std::string machine_before = machine_line();

  const int n_runs = static_cast<int>(variants.size()) * o.seeds;
  std::vector<RunRecord> records(n_runs);
  std::vector<run::BatchJob> jobs(n_runs);
  for (int task = 0; task < n_runs; ++task) {
    const int v = task / o.seeds, seed = task % o.seeds + 1;
    run::BatchJob& job = jobs[task];
    job.config = configs[v];
    job.config.seed = static_cast<std::uint64_t>(seed);
    job.label = variants[v].name + ", seed " + std::to_string(seed);
    RunRecord& rec = records[task];
    if (seed == 1)
      job.on_step = [&rec](const physics::Simulation& s) {
        if (s.state().step % 100 == 0) rec.ke_history_fwd.push_back(s.kinetic_energy_J() / units::kWeight_N);
      };
  }
  install_interrupt_handler();
  run::BatchOptions bo;
  bo.jobs = o.jobs;
  bo.interrupt = interrupt_flag();
  bo.progress_label = "bench";
  bo.on_done = [&](std::size_t task, const run::RunResult* res, const std::string&) {
    const run::RunResult& r = *res;  // no folders: every job ran
    RunRecord& rec = records[task];
    rec.wall_s = r.outcome.wall_s;
    rec.cpu_s = r.outcome.cpu_s;
    rec.sim_s = r.final_state.time_s;
    rec.k1 = r.analysis.mean_degree_type1;
    rec.clusters = r.analysis.cluster_count;
    rec.overlap_d = analysis::largest_overlap_d(r.final_state);
    rec.timings = r.timings;
    rec.steps = r.final_state.step;
    rec.stop = physics::stop_reason_name(r.outcome.reason);
    rec.final_state = r.final_state;
  };
  if (run::run_batch(jobs, bo).interrupted) throw RuntimeFailure("bench interrupted: nothing written");

  // Analysis and output costs, measured once on a final state of the defaults.
  const State& probe_state = records[o.seeds].final_state;
  const auto t0 = WallClock::now();
  analysis::analyse(probe_state);
  const double analysis_s = seconds_since(t0);

  auto column = [&](int v, auto get) {
    std::vector<double> x;
    for (int s = 0; s < o.seeds; ++s) x.push_back(get(records[v * o.seeds + s]));
    return x;
  };
  std::ostringstream csv, md;
  csv << "variant,group,seeds,cpu_s_per_sim_s_median,cpu_s_per_run_median,steps_median,k1_mean,k1_se,"
         "dk1,dk1_se,dk1_p,clusters_mean,dclusters,dclusters_se,dclusters_p,force_rms_rel_error,"
         "contact_time_rel_error,sliding_distance_rel_error,max_overlap_d,box2d_us_per_step,"
         "magnetic_us_per_step,propulsion_friction_us_per_step,readback_us_per_step,stop_reasons\n";
  md << "| variant | CPU s per sim. s | CPU s per run | d<k_1> +- se (p) | d clusters +- se (p) | force err | contact-time err | slide err | max overlap (d) | Box2D / magnetic / rest (us per step) | stops |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto ref_k1 = column(0, [](const RunRecord& r) { return r.k1; });
  const auto ref_cl = column(0, [](const RunRecord& r) { return r.clusters; });
  std::vector<ParetoPoint> pareto_points;
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const int vi = static_cast<int>(v);
    // Speed is CPU seconds of the run's own thread: on a shared machine wall time measures the load.
    const auto per_sim = column(vi, [](const RunRecord& r) { return r.cpu_s / std::max(r.sim_s, 1e-9); });
    const auto wall = column(vi, [](const RunRecord& r) { return r.cpu_s; });
    const auto steps = column(vi, [](const RunRecord& r) { return static_cast<double>(r.steps); });
    const auto k1 = column(vi, [](const RunRecord& r) { return r.k1; });
    const auto cl = column(vi, [](const RunRecord& r) { return r.clusters; });
    const auto dk = stats::welch(k1, ref_k1), dc = stats::welch(cl, ref_cl);
    double force_err = 0, overlap = 0, box = 0, mag = 0, rest = 0, rb = 0, nsteps = 0;
    std::map<std::string, int> stops;
    for (int s = 0; s < o.seeds; ++s) {
      const RunRecord& r = records[vi * o.seeds + s];
      force_err += magnetic_force_error(configs[v], records[s].final_state) / o.seeds;  // on the reference's states
      overlap = std::max(overlap, r.overlap_d);
      box += r.timings.box2d_s, mag += r.timings.magnetic_s, rest += r.timings.propulsion_friction_s;
      rb += r.timings.readback_s, nsteps += static_cast<double>(r.steps);
      stops[r.stop]++;
    }
    const double ct = contact_time_error(configs[v]), sl = sliding_distance_error(configs[v]);
    std::string stop_text;
    for (auto& [k, n] : stops) stop_text += (stop_text.empty() ? "" : " ") + k + ":" + std::to_string(n);
    const stats::Summary k1s = stats::summarize(k1), cls = stats::summarize(cl);
    pareto_points.push_back({variants[v].name, stats::median(per_sim),
                             std::max({force_err, std::abs(ct), std::abs(sl)}), dk.difference, dk.se, dk.p_two_sided});
    csv << '"' << variants[v].name << "\"," << variants[v].group << ',' << o.seeds << ',' << stats::median(per_sim) << ','
        << stats::median(wall) << ',' << stats::median(steps) << ',' << k1s.mean << ',' << k1s.se << ',' << dk.difference
        << ',' << dk.se << ',' << dk.p_two_sided << ',' << cls.mean << ',' << dc.difference << ',' << dc.se << ','
        << dc.p_two_sided << ',' << force_err << ',' << ct << ',' << sl << ',' << overlap << ',' << 1e6 * box / nsteps
        << ',' << 1e6 * mag / nsteps << ',' << 1e6 * rest / nsteps << ',' << 1e6 * rb / nsteps << ',' << stop_text << "\n";
    md << "| " << variants[v].name << " | " << fmt("%.3f", stats::median(per_sim)) << " | " << fmt("%.2f", stats::median(wall))
       << " | " << fmt("%+.3f", dk.difference) << " +- " << fmt("%.3f", dk.se) << " (" << fmt("%.2f", dk.p_two_sided) << ") | "
       << fmt("%+.1f", dc.difference) << " +- " << fmt("%.1f", dc.se) << " (" << fmt("%.2f", dc.p_two_sided) << ") | "
       << fmt("%.1e", force_err) << " | " << fmt("%+.2e", ct) << " | " << fmt("%+.2e", sl) << " | " << fmt("%.4f", overlap)
       << " | " << fmt("%.0f", 1e6 * box / nsteps) << " / " << fmt("%.0f", 1e6 * mag / nsteps) << " / "
       << fmt("%.0f", 1e6 * (rest + rb) / nsteps) << " | " << stop_text << " |\n";
  }
  md << "\nAnalysis of one final state: " << fmt("%.2f", 1e3 * analysis_s) << " ms (done once per run, not per step).\n";
  md << dipole_cost_lines(o.base_sets);
  md << "\nMachine: " << machine_before << " at the start; " << machine_line() << " at the end.\n";
  md << "Seeds per variant: " << o.seeds << "; runs in parallel: " << o.jobs << ".\n";

  std::ostringstream ke;
  ke << "t_s";
  for (const Variant& v : variants) ke << ",\"" << v.name << '"';
  ke << "\n";
  std::size_t rows = 0;
  for (std::size_t v = 0; v < variants.size(); ++v) rows = std::max(rows, records[v * o.seeds].ke_history_fwd.size());
  for (std::size_t i = 0; i < rows; ++i) {
    ke << i * 100 * 0.001;
    for (std::size_t v = 0; v < variants.size(); ++v) {
      const auto& h = records[v * o.seeds].ke_history_fwd;
      ke << ',';
      if (i < h.size()) ke << h[i];
    }
    ke << "\n";
  }
  write_file_atomically(o.out_dir / "speed-vs-error.csv", csv.str());
  write_file_atomically(o.out_dir / "ke-history.csv", ke.str());
  write_file_atomically(o.out_dir / "speed-vs-error.md", md.str());

  draw_pareto_plot(o.out_dir, pareto_points, o.seeds);
  return md.str();
}

}  // namespace mg::bench
