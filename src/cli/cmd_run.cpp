// magrains run [CONFIG] [--seed N] [--out DIR] [--set key=value ...]
#include <cstdio>
#include <filesystem>
#include <optional>

#include "cli/commands.hpp"
#include "cli/flag_checks.hpp"
#include "cli/scene_args.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "run/run_folder.hpp"
#include "run/run_scene.hpp"

namespace mg::cli {

void add_run_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("run", "Simulate one scene and write config.toml, summary.json and final.xyz");
  auto args = std::make_shared<SceneArgs>();
  auto out = std::make_shared<std::string>("out/run");
  add_scene_args(*cmd, *args);
  cmd->add_option("--out", *out, "Output folder")->capture_default_str()->check(non_empty_path());
  cmd->callback([args, out, &exit_code] {
    const SceneConfig config = resolve_scene(*args);
    const int every = config.series_every_steps;
    check_directory_writable(*out);  // found before the simulation, not after it
    install_interrupt_handler();
    run::RunOptions opt;
    opt.interrupt = interrupt_flag();
    opt.trajectory_path = std::filesystem::path(*out) / "trajectory.xyz";
    opt.record_series = true;  // series.csv, every output.series_every_steps (0: none)
    // A run folder this command creates is removed again when the run fails (a full disk):
    // nothing is left half-written. A folder that existed stays, marked unfinished.
    const bool fresh = !std::filesystem::exists(*out);
    run::RunResult r;
    try {
      // trajectory.xyz is streamed into the folder during the run: mark it unfinished first.
      if (config.trajectory_every_steps > 0) run::begin_run_folder(*out);
      r = run::run_scene(config, opt);
      run::write_run_folder(*out, r);
    } catch (...) {
      std::error_code ec;
      if (fresh) std::filesystem::remove_all(*out, ec);
      throw;
    }
    std::fprintf(stderr, "magrains: wrote %s/{config.toml,summary.json,final.xyz%s}\n", out->c_str(),
                 every > 0 ? ",series.csv" : "");
    exit_code = 0;
    if (r.outcome.reason == physics::StopReason::Interrupted) exit_code = kExitInterrupted;
    if (r.outcome.reason == physics::StopReason::Unstable) {
      std::fprintf(stderr, "magrains: run unstable: %s (last good state saved)\n", r.outcome.message.c_str());
      exit_code = kExitRuntimeFailure;
    }
  });
}

}  // namespace mg::cli
