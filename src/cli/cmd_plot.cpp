// magrains plot AGGREGATE.csv [--out FILE.png]
#include "cli/commands.hpp"
#include "core/error.hpp"

namespace mg::cli {
void add_plot_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("plot", "Figure 3 of the paper from aggregate.csv (gnuplot)");
  cmd->callback([&exit_code] { exit_code = 1; });
}
}  // namespace mg::cli
