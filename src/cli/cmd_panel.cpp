// magrains panel GRID.toml | --from-sweep SWEEP.toml --rows KEY --cols KEY [--pages KEY] [--fix KEY=VALUE ...]:
// labelled grids of final states over any scene keys (docs/rendering.md, "Panels"). A cell
// whose scene has a finished run folder under the given roots is drawn from it; the others
// are simulated through the batch runner, in parallel, and kept as run folders (or listed,
// with --no-simulate).
#include <memory>

#include "cli/commands.hpp"
#include "cli/flag_checks.hpp"
#include "core/interrupt.hpp"
#include "panel/make_panel.hpp"

namespace mg::cli {
namespace {

// --no-simulate with cells missing: the picture is written, with those cells marked.
constexpr int kExitIncomplete = 3;

void run_panel(const panel::PanelRequest& a, int& exit_code) {
  panel::PanelRequest request = a;
  request.before_simulating = install_interrupt_handler;
  request.interrupt = interrupt_flag();
  const panel::PanelOutcome o = panel::make_panel(request);
  exit_code = o.empty_cells > 0 || o.partial_cells > 0 ? kExitIncomplete : 0;
}

}  // namespace

void add_panel_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "panel", "Labelled grids of final states over any scene keys (Figs. 1 and 2), from a grid file or a sweep");
  auto a = std::make_shared<panel::PanelRequest>();
  cmd->add_option("grid", a->grid, "GRID.toml (docs/rendering.md, \"Panels\")");
  cmd->add_option("--from-sweep", a->from_sweep, "A sweep file: its axes and values, its run folders under --sweep-out");
  cmd->add_option("--rows", a->rows, "With --from-sweep: the sweep axis on the rows (scene.dipole_ratio, propulsion.period_steps, ...)");
  cmd->add_option("--cols", a->cols, "With --from-sweep: the sweep axis on the columns");
  cmd->add_option("--pages", a->pages, "With --from-sweep: the sweep axis on pages (one picture per value)");
  cmd->add_option("--fix", a->fixes, "With --from-sweep: KEY=VALUE for every cell (an axis not on the grid, or any scene key)");
  cmd->add_option("--sweep-out", a->sweep_out, "With --from-sweep: the sweep's --out folder; missing sweep points are run into it")
      ->capture_default_str()->check(non_empty_path());
  cmd->add_option("--seed", a->seed, "The seed shown: N, or representative (the seed whose <k_1> is nearest the median over the seeds)");
  cmd->add_option("--reuse", a->reuse, "More folders searched for finished run folders (recursively)");
  cmd->add_option("--runs", a->runs, "Run folders of cells simulated now (default: the grid's runs, out/panels/<name>)")->check(non_empty_path());
  cmd->add_flag("--no-simulate", a->no_simulate,
                "Simulate nothing: list the runs not found, draw the others (missing cells say \"not run\"), exit 3 when any is missing");
  cmd->add_option("--out", a->out, "Output .png, .svg or .pdf (pages: <stem>-<value>.<ext>)")->check(non_empty_path());
  cmd->add_option("--cell-px", a->cell_px, "Side of a cell in pixels (PDF/SVG: points at 72 dpi)")->check(CLI::Range(100, 2000));
  cmd->add_option("--font-scale", a->font_scale, "Multiplies every text size")->check(finite_range(0.5, 4.0));
  add_print_width_option(cmd, a->width);
  add_dpi_option(cmd, a->dpi);
  cmd->add_option("-j,--jobs", a->jobs, "Simulations run in parallel")->capture_default_str()->check(CLI::Range(1, 1024));
  cmd->callback([a, &exit_code] { run_panel(*a, exit_code); });
}

}  // namespace mg::cli
