#include "cli/commands.hpp"
#include "core/error.hpp"

namespace mg::cli {
void add_run_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("run", "Simulate one scene and write its analysis");
  cmd->callback([&exit_code] {
    exit_code = 0;
    throw RuntimeFailure("run: not implemented yet");
  });
}
}  // namespace mg::cli
