#pragma once
// Each subcommand lives in its own cmd_*.cpp and registers itself on the app here.
// A command's callback returns the process exit status through `exit_code`.

#include <CLI/CLI.hpp>

namespace mg::cli {
void add_run_command(CLI::App& app, int& exit_code);
void add_bench_command(CLI::App& app, int& exit_code);  // cmd_bench.cpp
void add_check_command(CLI::App& app, int& exit_code);
void add_sweep_command(CLI::App& app, int& exit_code);    // cmd_sweep.cpp
void add_collect_command(CLI::App& app, int& exit_code);  // cmd_collect.cpp
void add_plot_command(CLI::App& app, int& exit_code);     // cmd_plot.cpp
void add_bench_video_command(CLI::App& app, int& exit_code);  // cmd_bench_video.cpp
void add_bench_scaling_command(CLI::App& app, int& exit_code);  // cmd_bench_scaling.cpp
void add_movie_command(CLI::App& app, int& exit_code);        // cmd_movie.cpp
void add_render_command(CLI::App& app, int& exit_code);       // cmd_render.cpp
void add_panel_command(CLI::App& app, int& exit_code);        // cmd_panel.cpp
void add_gallery_command(CLI::App& app, int& exit_code);      // cmd_gallery.cpp
void add_analyse_command(CLI::App& app, int& exit_code);      // cmd_analyse.cpp
}  // namespace mg::cli
