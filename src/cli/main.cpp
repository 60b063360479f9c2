// magrains: simulate, measure and draw the self-assembly of self-propelled magnetic grains.
#include <cstdio>
#include <exception>
#include <string>

#include "cli/commands.hpp"
#include "core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"magrains: self-assembly of self-propelled magnetic grains (Box2D + OSMesa)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("magrains ") + MAGRAINS_VERSION);
  int exit_code = 0;
  mg::cli::add_run_command(app, exit_code);
  mg::cli::add_bench_command(app, exit_code);
  mg::cli::add_check_command(app, exit_code);
  mg::cli::add_sweep_command(app, exit_code);
  mg::cli::add_collect_command(app, exit_code);
  mg::cli::add_plot_command(app, exit_code);
  mg::cli::add_bench_video_command(app, exit_code);
  mg::cli::add_bench_scaling_command(app, exit_code);
  mg::cli::add_movie_command(app, exit_code);
  mg::cli::add_render_command(app, exit_code);
  mg::cli::add_panel_command(app, exit_code);
  mg::cli::add_gallery_command(app, exit_code);
  mg::cli::add_analyse_command(app, exit_code);
  // CLI11 says only "A subcommand is required" for a misspelt one: name it.
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
      known = known || sub->check_name(argv[1]);
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::fprintf(stderr, "magrains: unknown command '%s' (commands: %s)\n",
                   mg::excerpt(mg::one_line(argv[1]), 60).c_str(), names.c_str());
      return mg::kExitInputError;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::fprintf(stderr, "magrains: %s\n", mg::one_line(e.what()).c_str());
    return mg::kExitInputError;
  } catch (const mg::InputError& e) {
    std::fprintf(stderr, "magrains: %s\n", mg::one_line(e.what()).c_str());
    return mg::kExitInputError;
  } catch (const mg::RuntimeFailure& e) {
    std::fprintf(stderr, "magrains: %s\n", mg::one_line(e.what()).c_str());
    return mg::kExitRuntimeFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "magrains: internal error: %s\n", mg::one_line(e.what()).c_str());
    return mg::kExitRuntimeFailure;
  }
  return exit_code;
}
