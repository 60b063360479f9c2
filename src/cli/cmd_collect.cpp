// magrains collect DIR... [--out DIR] [--reanalyse]
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.hpp"
#include "cli/flag_checks.hpp"
#include "core/error.hpp"
#include "sweep/results_table.hpp"

namespace mg::cli {

void add_collect_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("collect", "Merge the finished runs of sweep folders (shards) into results.csv and aggregate.csv");
  struct Args {
    std::vector<std::string> dirs;
    std::string out;
    bool reanalyse = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("SWEEP_DIR", a->dirs, "Sweep output folders (searched recursively for run folders)")->required();
  cmd->add_option("--out", a->out, "Where to write the tables (default: the first folder)")->check(non_empty_path());
  cmd->add_flag("--reanalyse", a->reanalyse,
                "Recompute each run's analysis from its final.xyz with this build instead of reading summary.json's figures");
  cmd->callback([a, &exit_code] {
    std::vector<std::filesystem::path> dirs(a->dirs.begin(), a->dirs.end());
    int duplicates = 0;
    auto records = sweep::find_run_records(dirs, &duplicates, a->reanalyse);
    if (records.empty()) throw InputError(a->dirs.front() + ": no finished sweep runs found");
    const std::string out = a->out.empty() ? a->dirs.front() : a->out;
    const std::size_t n = records.size();
    sweep::write_tables(out, std::move(records));
    std::fprintf(stderr,
                 "magrains: collected %zu runs%s%s; wrote "
                 "%s/{results.csv,aggregate.csv,cluster_sizes.csv,series_aggregate.csv}\n",
                 n, a->reanalyse ? " (re-analysed from final.xyz)" : "",
                 duplicates ? (" (" + std::to_string(duplicates) + " duplicates ignored)").c_str() : "", out.c_str());
    exit_code = 0;
  });
}

}  // namespace mg::cli
