// magrains check DIR [--update] [--out DIR] [--report FILE.html|.md] [--jobs N] [--quiet]
#include <cstdio>
#include <memory>

#include "check/check_run.hpp"
#include "cli/commands.hpp"
#include "cli/flag_checks.hpp"
#include "core/interrupt.hpp"

namespace mg::cli {

void add_check_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "check", "Simulate every scene config of a folder and compare picture and figures with its goldens");
  auto o = std::make_shared<check::CheckOptions>();
  auto dir = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto report = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  cmd->add_option("DIR", *dir, "Folder of scene configs (NAME.toml beside NAME.golden.png, NAME.golden.json)")
      ->required();
  cmd->add_flag("--update", o->update, "Write goldens that are missing or differ, and say which changed");
  cmd->add_option("--out", *out, "Folder for the evidence of failures (default: DIR/check-out)")->check(non_empty_path());
  cmd->add_option("--report", *report, "Report file, .html or .md (default: OUT/report.html)")->check(non_empty_path());
  cmd->add_option("--jobs,-j", o->jobs, "Scenes simulated at once (default: one per hardware thread)")
      ->check(CLI::Range(1, 1024));
  cmd->add_flag("--quiet,-q", *quiet, "No progress line");
  cmd->callback([o, dir, out, report, quiet, &exit_code] {
    o->dir = *dir;
    o->out_dir = *out;
    o->report = *report;
    o->progress = !*quiet;
    install_interrupt_handler();
    o->interrupt = interrupt_flag();
    const check::CheckSummary s = check::run_check(*o);
    std::fputs(check::summary_text(s).c_str(), stdout);
    std::fflush(stdout);
    exit_code = s.exit_code;
  });
}

}  // namespace mg::cli
