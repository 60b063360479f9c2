#pragma once
// Each subcommand lives in its own cmd_*.cpp and registers itself on the app here.
// A command's callback returns the process exit status through `exit_code`.

#include <CLI/CLI.hpp>

namespace mg::cli {
void add_run_command(CLI::App& app, int& exit_code);
}  // namespace mg::cli
