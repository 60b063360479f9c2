// magrains analyse STATE.xyz|RUN_DIR... [--json]
// The analysis of saved states without simulating: a CSV row of headline figures per input
// on stdout, or with --json the whole analysis of one input. It reads any state in the
// project's XYZ format, whoever wrote it (another program's final state, converted).
#include <cstdio>
#include <memory>

#include "analysis/analysis.hpp"
#include "analysis/analysis_json.hpp"
#include "cli/commands.hpp"
#include "cli/render_args.hpp"
#include "core/error.hpp"
#include "sweep/csv_table.hpp"

namespace mg::cli {

void add_analyse_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("analyse", "Analyse saved states (contact graph, degrees, clusters) without simulating");
  struct Args {
    std::vector<std::string> inputs;
    bool json = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("STATE_OR_RUN", a->inputs, "STATE.xyz files or run folders")->required();
  cmd->add_flag("--json", a->json, "Print the whole analysis of one input as JSON instead of a CSV row per input");
  cmd->callback([a, &exit_code] {
    if (a->json && a->inputs.size() != 1) throw InputError("--json: takes exactly one input (got " + std::to_string(a->inputs.size()) + ")");
    // Read every input first: a bad one is refused before anything is printed.
    std::vector<LoadedState> states;
    for (const auto& in : a->inputs) states.push_back(load_saved_state(in));
    if (a->json) {
      std::printf("%s\n", analysis::to_json(analysis::analyse(states.front().state)).dump(2).c_str());
      exit_code = 0;
      return;
    }
    std::printf("source,n_grains,n_type1,k1,k2,k,cluster_count,largest_cluster,monomer_fraction\n");
    for (const auto& s : states) {
      const analysis::Analysis r = analysis::analyse(s.state);
      std::printf("%s,%zu,%d,%.10g,%.10g,%.10g,%d,%d,%.10g\n", sweep::csv_cell(s.source).c_str(), s.state.grains.size(),
                  r.n_type1, r.mean_degree_type1, r.mean_degree_type2, r.mean_degree, r.cluster_count,
                  r.largest_cluster, r.monomer_fraction);
    }
    exit_code = 0;
  });
}

}  // namespace mg::cli
