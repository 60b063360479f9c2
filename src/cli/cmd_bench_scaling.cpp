// magrains bench-scaling [--grains 300,1000,3000,10000] [--cutoff 6] [--steps 300] [--out DIR]:
// cost per step against N at the paper's packing fraction (docs/speed-vs-error.md "Scaling").
#include <cstdio>

#include "bench/scaling.hpp"
#include "cli/commands.hpp"
#include "core/atomic_file.hpp"

namespace mg::cli {

void add_bench_scaling_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("bench-scaling", "Cost per step against the number of grains (docs/speed-vs-error.md)");
  auto opt = std::make_shared<bench::ScalingOptions>();
  auto out = std::make_shared<std::string>("docs/bench");
  cmd->add_option("--grains", opt->grains, "Numbers of grains")->delimiter(',')->check(CLI::Range(2, 100000))->capture_default_str();
  cmd->add_option("--cutoff", opt->cutoffs_d, "Cutoffs (d) of the cell-list runs")->delimiter(',')->check(CLI::Range(1.0, 100.0))->capture_default_str();
  cmd->add_option("--steps", opt->steps, "Steps per run")->check(CLI::Range(1, 1000000))->capture_default_str();
  cmd->add_option("--exact-steps-large", opt->exact_steps_large, "Steps of the exact sum above 3000 grains")->check(CLI::Range(1, 1000000))->capture_default_str();
  cmd->add_option("--set", opt->base_sets, "Change the base scene (the reference scene), e.g. --set physics.force_precision=double");
  cmd->add_option("--out", *out, "Output folder (scaling.md, scaling.dat, scaling.gp, scaling.png)")->capture_default_str();
  cmd->callback([opt, out, &exit_code] {
    opt->out_dir = *out;
    ensure_directory(opt->out_dir);
    const auto rows = bench::run_scaling(*opt);
    const std::string md = bench::scaling_table(rows);
    write_file_atomically(opt->out_dir / "scaling.md", md);
    bench::draw_scaling_plot(opt->out_dir, rows);
    std::fputs(md.c_str(), stdout);
    std::fprintf(stderr, "magrains: wrote %s/{scaling.md,scaling.dat,scaling.png}\n", out->c_str());
    exit_code = 0;
  });
}

}  // namespace mg::cli
