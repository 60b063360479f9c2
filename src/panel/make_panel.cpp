#include "panel/make_panel.hpp"

#include <cstdio>

#include "analysis/analysis.hpp"
#include "core/clock.hpp"
#include "core/error.hpp"
#include "core/print_width.hpp"
#include "io/xyz.hpp"
#include "panel/grid_cells.hpp"
#include "panel/grid_spec.hpp"
#include "panel/run_index.hpp"
#include "render/captions.hpp"
#include "render/page/grid_layout.hpp"
#include "render/page/picture_checks.hpp"
#include "render/page/picture_file.hpp"
#include "render/page/print_fit.hpp"
#include "run/batch.hpp"
#include "run/config_hash.hpp"

namespace mg::panel {
namespace {
namespace fs = std::filesystem;

std::optional<std::uint64_t> parse_seed(const std::string& text) {
  if (text == "representative") return std::nullopt;
  try {
    std::size_t used = 0;
    const long long v = std::stoll(text, &used);
    if (used == text.size() && v >= 0) return static_cast<std::uint64_t>(v);
  } catch (const std::exception&) {
  }
  throw InputError("--seed " + text + ": expected an integer >= 0 or \"representative\"");
}

GridSpec grid_of(const PanelRequest& a) {
  if (a.grid.empty() == a.from_sweep.empty()) throw InputError("panel: give GRID.toml or --from-sweep SWEEP.toml (one of them)");
  GridSpec g;
  if (!a.grid.empty()) {
    for (const auto* flag : {&a.rows, &a.cols, &a.pages})
      if (!flag->empty()) throw InputError("panel: --rows, --cols and --pages go with --from-sweep (a grid file has rows, columns, pages)");
    if (!a.fixes.empty()) throw InputError("panel: --fix goes with --from-sweep (a grid file has fix = {...})");
    g = parse_grid_file(a.grid);
    if (!a.seed.empty()) g.seed = parse_seed(a.seed);
    if (!g.seed && g.seeds.empty()) throw InputError("--seed representative: " + a.grid + " gives no seeds = N");
  } else {
    if (a.rows.empty() || a.cols.empty()) throw InputError("--from-sweep: give --rows KEY and --cols KEY");
    FromSweep f;
    f.sweep_file = a.from_sweep;
    f.rows = a.rows, f.columns = a.cols, f.pages = a.pages, f.fixes = a.fixes;
    f.seed = a.seed.empty() ? std::optional<std::uint64_t>(1) : parse_seed(a.seed);
    f.sweep_out = a.sweep_out;
    g = grid_from_sweep(f);
  }
  if (!a.out.empty()) g.out = a.out;
  if (!a.runs.empty()) g.runs_dir = a.runs;
  for (const auto& r : a.reuse) g.reuse.emplace_back(r);
  // A width and a cell size are two ways to size the cells: a flag wins over the grid file,
  // and the two flags together are refused.
  if (!a.width.empty()) {
    if (a.cell_px) throw InputError("--cell-px: not with --width, which sets the cells' size");
    g.style.width_cm = parse_print_width_cm(a.width);
    g.style.width_origin = "--width " + excerpt(a.width);
    g.style.width_got.clear();
  } else if (a.cell_px) {
    g.style.cell_px = *a.cell_px;
    g.style.width_cm = 0;
  }
  if (a.font_scale) g.style.font_scale = *a.font_scale;
  if (a.dpi > 0) g.style.dpi = a.dpi;
  return g;
}

// Points every run at a finished folder: its own, else one under the roots.
int find_runs(std::vector<GridPage>& pages, const GridSpec& g) {
  std::vector<fs::path> roots = g.reuse;
  roots.push_back(g.runs_dir);
  const RunIndex index(roots);
  int missing = 0;
  for (auto& page : pages)
    for (auto& cell : page.cells)
      for (auto& r : cell.runs) {
        if (run::job_finished(r.job)) r.found = r.job.dir;
        else if (auto dir = index.find(run::config_hash(r.job.config))) r.found = *dir;
        missing += r.found.empty();
      }
  return missing;
}

void simulate_missing(std::vector<GridPage>& pages, int jobs, const std::atomic<bool>* interrupt,
                      const std::function<void()>& before_simulating, double& cpu_now) {
  std::vector<CellRun*> todo;
  std::vector<run::BatchJob> batch;
  for (auto& page : pages)
    for (auto& cell : page.cells)
      for (auto& r : cell.runs)
        if (r.found.empty()) todo.push_back(&r), batch.push_back(r.job);
  if (todo.empty()) return;
  std::fprintf(stderr, "panel: simulating %zu runs with %d jobs into their run folders\n", todo.size(), jobs);
  if (before_simulating) before_simulating();
  run::BatchOptions bo;
  bo.jobs = jobs;
  bo.interrupt = interrupt;
  bo.progress_label = "panel";
  bo.on_done = [&](std::size_t k, const run::RunResult* r, const std::string&) {
    if (r && r->outcome.reason == physics::StopReason::Interrupted) return;
    todo[k]->found = todo[k]->job.dir;
    std::fprintf(stderr, "panel: %s done (%s)\n", todo[k]->job.label.c_str(), todo[k]->job.dir.c_str());
  };
  const run::BatchOutcome o = run::run_batch(batch, bo);
  cpu_now = o.run_cpu_s;
  if (o.interrupted) throw RuntimeFailure("panel: interrupted; finished cells are kept in their run folders");
}

// The layout of a page: its title, labels and the grid's style.
render::PanelSpec panel_spec_of(const GridPage& page, const GridSpec& g) {
  render::PanelSpec spec;
  spec.title = page.title;
  if (!g.seed)  // the cells' captions name their seed; the title says how it was chosen
    spec.title += (spec.title.empty() ? "" : "   ") + std::string("cells: the seed of the median ⟨k₁⟩ of ") +
                  std::to_string(g.seeds.size());
  spec.row_labels = page.row_labels;
  spec.column_labels = page.column_labels;
  spec.cell_px = g.style.cell_px;
  spec.cell_options.color = render::parse_color_mode(g.style.color);
  spec.cell_options.contacts = g.style.contacts;
  spec.cell_options.headings = g.style.headings;
  spec.cell_options.font_scale = g.style.font_scale;
  return spec;
}

render::PrintSize print_of(const GridSpec& g) {
  render::PrintSize p;
  p.width_cm = g.style.width_cm;
  if (g.style.dpi > 0) p.dpi = g.style.dpi;
  return p;
}

// The page's canvas: cells of cell_px, or at a printed width the largest cells that fit it.
render::Canvas page_canvas(render::FontAtlas& fonts, const render::PanelSpec& spec,
                           const std::vector<render::PanelCell>& cells, const GridSpec& g) {
  if (g.style.width_cm <= 0) return render::layout_panel(fonts, spec, cells);
  try {
    return render::print_panel(fonts, spec, cells, print_of(g));
  } catch (const InputError& e) {
    throw InputError(g.style.width_origin + ": " + e.what() + g.style.width_got);
  }
}

// The PNG's resolution and the PDF/SVG page: a printed width's (300 dpi unless given), else the grid's dpi.
double page_dpi(const GridSpec& g) { return g.style.width_cm > 0 ? print_of(g).dpi : g.style.dpi; }

// "1, 2, 4" (the seeds of `runs` that were found, or `!found` those that were not).
std::string seed_list(const std::vector<CellRun>& runs, bool found) {
  std::string out;
  for (const auto& r : runs)
    if (r.found.empty() != found) out += (out.empty() ? "" : ", ") + std::to_string(r.seed);
  return out;
}

// How the cells of a page were filled.
struct PageCounts {
  int empty = 0;    // no run found: the cell says "not run"
  int partial = 0;  // a representative cell drawn from the seeds found, not all of its seeds
};

// The cells of one page drawn into its picture. A cell whose runs are all missing says "not
// run"; a representative cell with some of its seeds found shows the representative of those,
// and says how many it had ("median of 3/4 seeds"; the seeds used are named on stderr).
PageCounts draw_page(const GridPage& page, const GridSpec& g, render::Renderer& renderer,
                     double& sim_cpu) {
  std::vector<State> states(page.cells.size());
  std::vector<analysis::Analysis> analyses(page.cells.size());
  std::vector<render::PanelCell> pcs(page.cells.size());
  PageCounts counts;
  for (std::size_t i = 0; i < page.cells.size(); ++i) {
    const GridCell& cell = page.cells[i];
    std::vector<double> k1;
    std::vector<const CellRun*> found;
    for (const auto& r : cell.runs) {
      if (r.found.empty()) continue;
      const RunFigures f = read_run_figures(r.found);
      k1.push_back(f.k1);
      found.push_back(&r);
      sim_cpu += f.cpu_s;
    }
    if (found.empty()) {
      ++counts.empty;
      pcs[i].caption = "not run";
      continue;
    }
    const CellRun& shown = *found[found.size() > 1 ? representative_index(k1) : 0];
    states[i] = io::read_xyz_file(shown.found / "final.xyz");
    analyses[i] = analysis::analyse(states[i]);
    std::string caption = g.style.figures ? render::figures_caption(analyses[i], shown.seed) : render::time_caption(states[i]);
    if (found.size() < cell.runs.size()) {
      ++counts.partial;
      caption += "  (median of " + std::to_string(found.size()) + "/" + std::to_string(cell.runs.size()) + " seeds)";
      std::fprintf(stderr, "panel: %s: the representative of seeds %s only (%zu of %zu; not run: %s)\n",
                   cell.label.c_str(), seed_list(cell.runs, true).c_str(), found.size(), cell.runs.size(),
                   seed_list(cell.runs, false).c_str());
    }
    pcs[i] = {&states[i], &analyses[i], caption};
  }
  const render::PanelSpec spec = panel_spec_of(page, g);
  const render::Canvas canvas = page_canvas(renderer.fonts(), spec, pcs, g);
  try {
    render::write_picture(page.out, renderer, canvas.list, canvas.width, canvas.height, spec.cell_options.background,
                          render::PngOptions{false, false, page_dpi(g)});
  } catch (const RuntimeFailure& e) {
    throw InputError(std::string("--out: ") + e.what());
  }
  std::fprintf(stderr, "magrains: wrote %s (%dx%d, %zu cells)\n", page.out.c_str(), canvas.width, canvas.height,
               page.cells.size());
  return counts;
}

}  // namespace

PanelOutcome make_panel(const PanelRequest& a) {
  // Every check that can fail on bad input comes before any simulation.
  const GridSpec g = grid_of(a);
  try {
    render::parse_color_mode(g.style.color);
  } catch (const InputError& e) {
    throw InputError(g.source + ": color: " + e.what());
  }
  std::vector<GridPage> pages = expand_grid(g);
  for (const auto& page : pages) render::check_picture_output(page.out);

  // Every page's canvas is made before anything is simulated: one too large for GL (a big
  // grid of big cells) fails now, not after its cells have run.
  if (g.style.width_cm > 0) {
    const render::PrintSize p = print_of(g);
    try {
      render::print_canvas_size("", p.width_cm, p.dpi, 1.0);
    } catch (const InputError& e) {  // "--width : ..." made "<origin>: ..."
      const std::string why = e.what();
      throw InputError(g.style.width_origin + why.substr(why.find(':')) + g.style.width_got);
    }
  }
  render::Renderer renderer(64, 64, 4);
  for (const auto& page : pages) {
    const render::Canvas empty = page_canvas(renderer.fonts(), panel_spec_of(page, g),
                                             std::vector<render::PanelCell>(page.cells.size()), g);
    try {
      renderer.reserve_canvas(empty.width, empty.height);
    } catch (const RuntimeFailure& e) {
      const std::string size = g.style.width_cm > 0 ? g.style.width_origin : "cell_px " + std::to_string(g.style.cell_px);
      throw InputError(g.source + ": " + size + " and " + std::to_string(page.cells.size()) + " cells: " + e.what());
    }
  }
  const int missing = find_runs(pages, g);
  std::size_t runs = 0;
  for (const auto& page : pages)
    for (const auto& cell : page.cells) runs += cell.runs.size();
  std::fprintf(stderr, "panel: %zu cells on %zu page(s), %s; %zu of %zu runs found in run folders, %d missing\n",
               pages.front().cells.size() * pages.size(), pages.size(),
               g.seed ? ("seed " + std::to_string(*g.seed)).c_str()
                      : ("representative of " + std::to_string(g.seeds.size()) + " seeds").c_str(),
               runs - static_cast<std::size_t>(missing), runs, missing);
  double cpu_now = 0;
  if (a.no_simulate) {
    for (const auto& page : pages)
      for (const auto& cell : page.cells)
        for (const auto& r : cell.runs)
          if (r.found.empty())
            std::fprintf(stderr, "panel: not run: %s, seed %llu (would be %s)\n", cell.label.c_str(),
                         static_cast<unsigned long long>(r.seed), r.job.dir.c_str());
  } else {
    simulate_missing(pages, a.jobs, a.interrupt, a.before_simulating, cpu_now);
  }

  const auto wall0 = WallClock::now();
  const double cpu0 = process_cpu_s();
  double sim_cpu = 0;
  int empty = 0, partial = 0;
  for (const auto& page : pages) {
    const PageCounts c = draw_page(page, g, renderer, sim_cpu);
    empty += c.empty, partial += c.partial;
  }
  const double draw_cpu = process_cpu_s() - cpu0;
  const double draw_wall = seconds_since(wall0);
  std::fprintf(stderr,
               "panel: drawing took %.2f s CPU (%.2f s wall: reading states, analysis, layout, pixels, file); "
               "the runs drawn cost %.1f s CPU to simulate (%.1f s of it now)\n",
               draw_cpu, draw_wall, sim_cpu, cpu_now);
  PanelOutcome outcome;
  for (const auto& page : pages) outcome.pictures.push_back(page.out);
  outcome.empty_cells = empty, outcome.partial_cells = partial;
  if (empty > 0 || partial > 0) {
    if (empty > 0)
      std::fprintf(stderr, "magrains: %d cell(s) not run (--no-simulate); they say \"not run\" in the picture\n", empty);
    if (partial > 0)
      std::fprintf(stderr, "magrains: %d cell(s) drawn from some of their seeds (--no-simulate); their captions say how many\n",
                   partial);
  }
  return outcome;
}

}  // namespace mg::panel
