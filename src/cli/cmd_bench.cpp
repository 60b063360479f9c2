// magrains bench [--seeds N] [--jobs N] [--out DIR] [--only GROUP...]
#include <cstdio>

#include "bench/speed_vs_error.hpp"
#include "cli/commands.hpp"
#include "cli/flag_checks.hpp"
#include "core/error.hpp"

namespace mg::cli {

void add_bench_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("bench", "Speed against error of the simulation (docs/speed-vs-error.md)");
  auto opt = std::make_shared<bench::BenchOptions>();
  opt->jobs = 1;
  auto out = std::make_shared<std::string>("docs/bench");
  cmd->add_option("--seeds", opt->seeds, "Runs per variant")->check(CLI::Range(2, 1000))->capture_default_str();
  cmd->add_option("--jobs", opt->jobs, "Runs in parallel (1 keeps timings clean)")->check(CLI::Range(1, 256))->capture_default_str();
  cmd->add_option("--out", *out, "Output folder")->capture_default_str()->check(non_empty_path());
  cmd->add_option("--only", opt->only, "Setting groups to vary: dt iterations cutoff precision friction sleep min_time")
      ->check(CLI::IsMember({"dt", "iterations", "cutoff", "precision", "friction", "sleep", "min_time"}));
  auto sets = std::make_shared<std::vector<std::string>>();
  cmd->add_option("--set", *sets, "Change the base scene (default: DD, mu_1/mu_2 = 5, phi_1/phi_2 = 1), e.g. --set scene.n_grains=60");
  cmd->callback([opt, out, sets, &exit_code] {
    opt->base_sets.insert(opt->base_sets.end(), sets->begin(), sets->end());
    opt->out_dir = *out;
    const std::string md = bench::run_speed_vs_error(*opt);
    std::fputs(md.c_str(), stdout);
    std::fprintf(stderr, "magrains: wrote %s/{speed-vs-error.md,speed-vs-error.csv,ke-history.csv,pareto.png}\n", out->c_str());
    exit_code = 0;
  });
}

}  // namespace mg::cli
