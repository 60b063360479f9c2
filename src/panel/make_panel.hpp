#pragma once
// A panel as `magrains panel` makes it, for the command and the Python module alike: labelled
// grids of final states over any scene keys (docs/rendering.md, "Panels"), from a grid file
// or a sweep's axes. A cell whose scene has a finished run folder under the given roots is
// drawn from it; the others are simulated through the batch runner, in parallel, and kept as
// run folders (or, with no_simulate, listed on stderr and drawn as "not run").

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mg::panel {

// The flags of `magrains panel`, named in the messages as the command names them.
struct PanelRequest {
  std::string grid;            // GRID.toml, or
  std::string from_sweep;      // --from-sweep SWEEP.toml with rows and cols (and pages, fixes)
  std::string rows, cols, pages;
  std::vector<std::string> fixes;  // KEY=VALUE for every cell
  std::string seed;            // N or "representative"; empty: the grid's (a sweep's: 1)
  std::string sweep_out = "out/sweep";
  std::string out, runs;       // the picture; the run folders of cells simulated now (empty: the grid's)
  std::vector<std::string> reuse;  // more folders searched for finished run folders
  int jobs = 2;                // simulations in parallel
  bool no_simulate = false;
  std::optional<int> cell_px;  // side of a cell in pixels (not with width)
  std::string width;           // the printed width (--width column|page|LENGTH); empty: the grid's
  std::optional<double> font_scale;
  double dpi = 0;              // 0: the grid's
  const std::atomic<bool>* interrupt = nullptr;  // stops the simulations (RuntimeFailure "panel: interrupted; ...")
  std::function<void()> before_simulating;       // called before the first simulation, if any
};

struct PanelOutcome {
  std::vector<std::filesystem::path> pictures;  // one per page
  int empty_cells = 0;    // no run found (no_simulate): the cell says "not run"
  int partial_cells = 0;  // a representative cell drawn from some of its seeds
};

// Every check that can fail on bad input (InputError) comes before any simulation.
PanelOutcome make_panel(const PanelRequest& request);

}  // namespace mg::panel
