#include "panel/grid_cells.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

#include "core/error.hpp"
#include "panel/axis_label.hpp"
#include "run/config_hash.hpp"
#include "sweep/sweep_runner.hpp"

namespace mg::panel {
namespace fs = std::filesystem;
namespace {

Override axis_override(const GridAxis& a, std::size_t i) {
  return {a.key + "=" + a.values[i].toml, a.origin + ": " + a.role};
}

// "<file>: ..." for a message that does not yet name where the value came from.
SceneConfig build_config(const GridSpec& g, const std::vector<Override>& sets) {
  try {
    return parse_config_located(g.base_text, g.base_source, sets);
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const Override& o : sets)
      if (!o.origin.empty() && msg.rfind(o.origin, 0) == 0) throw;
    if (msg.rfind(g.source, 0) == 0) throw;
    throw InputError(g.source + ": " + msg);
  }
}

}  // namespace

std::string default_title(const GridSpec& g) {
  // The last value of each key (a later override wins), the paper's three axes first.
  std::vector<std::pair<std::string, std::string>> fixed;  // key, value
  for (const Override& o : g.fixed) {
    const auto eq = o.assignment.find('=');
    const std::string key = o.assignment.substr(0, eq);
    std::erase_if(fixed, [&](const auto& f) { return f.first == key; });
    fixed.emplace_back(key, o.assignment.substr(eq + 1));
  }
  const auto rank = [](const std::string& key) {
    const char* first[] = {"scene.mixture", "scene.dipole_ratio", "scene.mix_ratio"};
    for (int i = 0; i < 3; ++i)
      if (key == first[i]) return i;
    return 3;
  };
  std::stable_sort(fixed.begin(), fixed.end(), [&](const auto& a, const auto& b) { return rank(a.first) < rank(b.first); });
  std::string title;
  for (const auto& [key, value] : fixed) title += (title.empty() ? "" : "   ") + axis_label(key, value);
  return title;
}

std::vector<GridPage> expand_grid(const GridSpec& g) {
  std::map<std::string, const sweep::SweepPoint*> points;  // config hash -> the sweep's point
  for (const sweep::SweepPoint& p : g.sweep_points) points.emplace(p.hash, &p);
  const std::vector<std::uint64_t> seeds = g.seed ? std::vector<std::uint64_t>{*g.seed} : g.seeds;
  const std::string title = g.title.empty() ? default_title(g) : g.title;

  std::vector<GridPage> pages;
  const std::size_t n_pages = g.pages ? g.pages->values.size() : 1;
  for (std::size_t pg = 0; pg < n_pages; ++pg) {
    GridPage page;
    page.title = title;
    page.out = g.out;
    std::string page_piece;
    if (g.pages) {
      const sweep::AxisValue& v = g.pages->values[pg];
      const std::string label = axis_label(g.pages->key, v.toml);
      page.title += (page.title.empty() ? "" : "   ") + label;
      page_piece = sweep::name_piece(g.pages->key, value_text(v.toml));
      page.out = g.out.parent_path() / (g.out.stem().string() + "-" + page_piece + g.out.extension().string());
    }
    for (const auto& v : g.rows.values) page.row_labels.push_back(axis_label(g.rows.key, v.toml));
    for (const auto& v : g.columns.values) page.column_labels.push_back(axis_label(g.columns.key, v.toml));
    for (std::size_t r = 0; r < g.rows.values.size(); ++r)
      for (std::size_t c = 0; c < g.columns.values.size(); ++c) {
        std::vector<Override> sets = g.fixed;
        sets.push_back(axis_override(g.rows, r));
        sets.push_back(axis_override(g.columns, c));
        if (g.pages) sets.push_back(axis_override(*g.pages, pg));
        const SceneConfig scene = build_config(g, sets);
        GridCell cell;
        cell.label = page.row_labels[r] + " · " + page.column_labels[c];
        if (g.pages) cell.label += " · " + axis_label(g.pages->key, g.pages->values[pg].toml);
        std::string name = sweep::name_piece(g.rows.key, value_text(g.rows.values[r].toml)) + "_" +
                           sweep::name_piece(g.columns.key, value_text(g.columns.values[c].toml));
        if (!page_piece.empty()) name += "_" + page_piece;
        for (std::uint64_t seed : seeds) {
          CellRun run;
          run.seed = seed;
          SceneConfig config = scene;
          config.seed = seed;
          const std::string hash = run::config_hash(config);
          if (auto it = points.find(hash); it != points.end()) {
            run.job = sweep::sweep_job(*it->second, g.sweep_out);
          } else {
            // The hash keeps two grids that share a runs folder from naming different scenes alike.
            char tail[48];
            std::snprintf(tail, sizeof tail, "_seed%02llu_h%.8s", static_cast<unsigned long long>(seed), hash.c_str());
            run.job = {config, cell.label + " seed " + std::to_string(seed), g.runs_dir / (name + tail), {}, {}};
            run.job.record_series = true;  // series.csv in the folder, as `magrains run` writes it
          }
          cell.runs.push_back(std::move(run));
        }
        page.cells.push_back(std::move(cell));
      }
    pages.push_back(std::move(page));
  }
  return pages;
}

}  // namespace mg::panel
