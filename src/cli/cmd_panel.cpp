// magrains panel GRID.toml [--out FILE.png|.svg|.pdf] [-j N]: a labelled grid of final states like the
// paper's Figs. 1 and 2 (docs/rendering.md, "Panels"). Run folders that already hold the
// state of a cell's exact config are reused; the others are simulated, in parallel.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <map>
#include <optional>

#include "analysis/analysis.hpp"
#include "cli/commands.hpp"
#include "cli/flag_checks.hpp"
#include "cli/render_args.hpp"
#include "core/atomic_file.hpp"
#include "core/embedded.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/number_text.hpp"
#include "core/toml_file.hpp"
#include "io/xyz.hpp"
#include "render/image.hpp"
#include "render/picture_file.hpp"
#include "render/panel.hpp"
#include "run/batch.hpp"
#include "run/config_hash.hpp"
#include "run/run_folder.hpp"
#include "run/run_scene.hpp"

namespace mg::cli {
namespace {
namespace fs = std::filesystem;

struct GridSpec {
  std::string title;                  // default: "μ₁/μ₂ = <dipole_ratio>"
  std::vector<std::string> mixtures;  // rows
  std::vector<std::string> mixture_at;  // "grid.toml:line" of each, for messages
  std::vector<double> mix_ratios;     // columns: phi_1/phi_2
  double dipole_ratio = 1.0;
  std::string base_config;            // relative to the grid file; empty: the default scene
  std::vector<Override> sets;         // extra key=value overrides for every cell, with their lines
  std::uint64_t seed = 1;
  std::string dipole_at, mix_ratios_at, seed_at;  // "grid.toml:line" of those keys, or the file
  fs::path runs_dir;                  // new run folders: <runs>/<mixture>_mu<mu>_phi<ratio>_seed<seed>
  std::vector<fs::path> reuse;        // more folders whose run folders are reused when they match
  std::string color = "type";
  bool contacts = false;
  bool headings = true;               // heading marks on the grains
  bool figures = true;                // each cell's caption: <k_1>, clusters, seed (else its time)
  double font_scale = 1.0;            // every text size, 0.5..4
  int cell_px = 440;
  fs::path out;                       // default: <grid stem>.png beside the grid file
};

[[noreturn]] void bad(const std::string& file, const toml::node* n, const std::string& key, const std::string& what) {
  throw InputError((n ? toml_at(file, *n) : file) + ": " + key + ": " + what);
}

GridSpec parse_grid(const fs::path& path) {
  const std::string file = path.string();
  const toml::table t = load_toml_file(path, "panel grid file");
  GridSpec g;
  for (auto&& [k, v] : t) {
    const std::string key(k.str());
    static const char* known[] = {"title", "mixtures", "mix_ratios", "dipole_ratio", "base_config", "set",
                                  "seed", "runs", "reuse", "color", "contacts", "headings", "figures", "font_scale",
                                  "cell_px", "out"};
    if (std::find_if(std::begin(known), std::end(known), [&](const char* s) { return key == s; }) == std::end(known))
      bad(file, &v, key, "unknown key");
  }
  auto str = [&](const char* key, std::string& into) {
    if (const toml::node* n = t.get(key)) {
      if (!n->is_string()) bad(file, n, key, "expected a string");
      into = n->as_string()->get();
    }
  };
  auto num = [&](const char* key, double& into) {
    if (const toml::node* n = t.get(key)) {
      if (!n->is_number() || !std::isfinite(n->value<double>().value()))
        bad(file, n, key, "expected a finite number (got " + toml_value_text(*n) + ")");
      into = n->value<double>().value();
    }
  };
  str("title", g.title);
  str("base_config", g.base_config);
  str("color", g.color);
  num("dipole_ratio", g.dipole_ratio);
  if (const toml::node* n = t.get("mixtures")) {
    if (!n->is_array()) bad(file, n, "mixtures", "expected an array of strings like [\"DD\", \"TT\"]");
    for (auto&& e : *n->as_array()) {
      if (!e.is_string() || !is_mixture(e.as_string()->get()))
        bad(file, &e, "mixtures", "expected one of " + mixture_list() + " (got " + toml_value_text(e) + ")");
      g.mixtures.push_back(e.as_string()->get());
      g.mixture_at.push_back(toml_at(file, e));
    }
  }
  if (const toml::node* n = t.get("mix_ratios")) {
    if (!n->is_array()) bad(file, n, "mix_ratios", "expected an array of numbers");
    for (auto&& e : *n->as_array()) {
      if (!e.is_number() || !(e.value<double>().value() > 0) || !std::isfinite(e.value<double>().value()))
        bad(file, &e, "mix_ratios", "expected positive finite numbers (got " + toml_value_text(e) + ")");
      g.mix_ratios.push_back(e.value<double>().value());
    }
  }
  if (const toml::node* n = t.get("set")) {
    if (!n->is_array()) bad(file, n, "set", "expected an array of \"key=value\" strings");
    for (auto&& e : *n->as_array()) {
      if (!e.is_string()) bad(file, &e, "set", "expected \"key=value\" strings");
      g.sets.push_back({e.as_string()->get(), toml_at(file, e) + ": set"});
    }
  }
  if (const toml::node* n = t.get("reuse")) {
    if (!n->is_array()) bad(file, n, "reuse", "expected an array of folder names");
    for (auto&& e : *n->as_array()) {
      if (!e.is_string()) bad(file, &e, "reuse", "expected folder names");
      g.reuse.emplace_back(e.as_string()->get());
    }
  }
  if (const toml::node* n = t.get("seed")) {
    if (!n->is_integer() || n->value<std::int64_t>().value() < 0) bad(file, n, "seed", "expected an integer >= 0");
    g.seed = static_cast<std::uint64_t>(n->value<std::int64_t>().value());
  }
  for (auto [key, into] : {std::pair{"contacts", &g.contacts}, std::pair{"headings", &g.headings},
                           std::pair{"figures", &g.figures}})
    if (const toml::node* n = t.get(key)) {
      if (!n->is_boolean()) bad(file, n, key, "expected true or false");
      *into = n->value<bool>().value();
    }
  if (const toml::node* n = t.get("font_scale")) {
    const double v = n->value<double>().value_or(-1);
    if (!n->is_number() || !std::isfinite(v) || v < 0.5 || v > 4) bad(file, n, "font_scale", "expected a number 0.5..4");
    g.font_scale = v;
  }
  if (const toml::node* n = t.get("cell_px")) {
    if (!n->is_integer() || *n->value<std::int64_t>() < 100 || *n->value<std::int64_t>() > 2000)
      bad(file, n, "cell_px", "expected an integer 100..2000");
    g.cell_px = static_cast<int>(*n->value<std::int64_t>());
  }
  if (const toml::node* n = t.get("dipole_ratio")) g.dipole_at = toml_at(file, *n);
  if (const toml::node* n = t.get("mix_ratios")) g.mix_ratios_at = toml_at(file, *n);
  if (const toml::node* n = t.get("seed")) g.seed_at = toml_at(file, *n);
  std::string runs = "out/panels/" + path.stem().string(), out;
  str("runs", runs);
  str("out", out);
  g.runs_dir = runs;
  g.out = out.empty() ? fs::path(path).replace_extension(".png") : fs::path(out);
  if (g.mixtures.empty()) bad(file, nullptr, "mixtures", "missing (rows, e.g. [\"DD\", \"TT\", \"DT\", \"TD\"])");
  if (g.mix_ratios.empty()) bad(file, nullptr, "mix_ratios", "missing (columns, e.g. [0.053, 0.333, 1.0])");
  if (g.title.empty()) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "μ₁/μ₂ = %.3g", g.dipole_ratio);
    g.title = buf;
  }
  return g;
}

struct Cell {
  SceneConfig config;
  fs::path dir;
  std::string label;  // "DT φ₁/φ₂ = 0.333"
  State state;
  bool ready = false;
};

// Points each cell at a finished run folder of its exact scene (run::run_folder_finished):
// its own, else one under `reuse`.
void find_reusable(std::vector<Cell>& cells, const std::vector<fs::path>& reuse) {
  std::map<std::string, fs::path> by_hash;  // fnv1a_hex of config.toml -> its folder
  for (const fs::path& root : reuse) {
    if (!fs::is_directory(root)) continue;
    for (const auto& e : fs::directory_iterator(root)) {
      std::ifstream in(e.path() / "config.toml", std::ios::binary);
      if (!e.is_directory() || !in) continue;
      std::ostringstream text;
      text << in.rdbuf();
      by_hash.emplace(fnv1a_hex(text.str()), e.path());
    }
  }
  for (Cell& c : cells) {
    const std::string mine = run::config_hash(c.config);
    if (run::run_folder_finished(c.dir, mine)) {
      c.ready = true;
    } else if (auto it = by_hash.find(mine); it != by_hash.end() && run::run_folder_finished(it->second, mine)) {
      c.dir = it->second;
      c.ready = true;
    }
    if (c.ready) c.state = io::read_xyz_file(c.dir / "final.xyz");
  }
}

void simulate_missing(std::vector<Cell>& cells, int jobs) {
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (!cells[i].ready) todo.push_back(i);
  std::fprintf(stderr, "panel: %zu of %zu cells reuse run folders, %zu to simulate with %d jobs\n",
               cells.size() - todo.size(), cells.size(), todo.size(), jobs);
  if (todo.empty()) return;
  std::vector<run::BatchJob> batch;
  for (std::size_t i : todo) batch.push_back({cells[i].config, cells[i].label, cells[i].dir, {}, {}});
  install_interrupt_handler();
  run::BatchOptions bo;
  bo.jobs = jobs;
  bo.interrupt = interrupt_flag();
  int done = 0;
  const auto start = std::chrono::steady_clock::now();
  bo.on_done = [&](std::size_t k, const run::RunResult* r, const std::string&) {
    Cell& c = cells[todo[k]];
    if (r && r->outcome.reason == physics::StopReason::Interrupted) return;
    c.state = r ? r->final_state : io::read_xyz_file(c.dir / "final.xyz");
    c.ready = true;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "panel: [%d/%zu] %s done, t = %.0f s simulated (%.0f s elapsed)\n", ++done, todo.size(),
                 c.label.c_str(), c.state.time_s, s);
  };
  if (run::run_batch(batch, bo).interrupted)
    throw RuntimeFailure("panel: interrupted; finished cells are kept in their run folders");
}

}  // namespace

void add_panel_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("panel", "A labelled grid of final states (Figs. 1 and 2): mixtures x mix ratios");
  auto grid = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto jobs = std::make_shared<int>(2);
  cmd->add_option("grid", *grid, "GRID.toml (docs/rendering.md, \"Panels\")")->required();
  cmd->add_option("--out", *out, "Output .png, .svg or .pdf (default: the grid's out key, else GRID.png)")->check(non_empty_path());
  cmd->add_option("-j,--jobs", *jobs, "Simulations run in parallel")->capture_default_str()->check(CLI::Range(1, 1024));
  cmd->callback([grid, out, jobs, &exit_code] {
    GridSpec g = parse_grid(*grid);
    if (!out->empty()) g.out = *out;
    render::ColorMode color{};
    try {
      color = render::parse_color_mode(g.color);
    } catch (const InputError& e) {
      throw InputError(*grid + ": color: " + e.what());
    }
    check_picture_output(g.out);
    std::vector<Cell> cells;
    auto or_file = [&](const std::string& at) { return (at.empty() ? *grid : at); };
    for (std::size_t row = 0; row < g.mixtures.size(); ++row)
      for (double ratio : g.mix_ratios) {
        const std::string& mix = g.mixtures[row];
        std::vector<Override> sets = g.sets;
        sets.push_back({"scene.mixture=\"" + mix + "\"", g.mixture_at[row] + ": mixtures"});
        sets.push_back({"scene.mix_ratio=" + toml_float_text(ratio), or_file(g.mix_ratios_at) + ": mix_ratios"});
        sets.push_back({"scene.dipole_ratio=" + toml_float_text(g.dipole_ratio), or_file(g.dipole_at) + ": dipole_ratio"});
        sets.push_back({"scene.seed=" + std::to_string(g.seed), or_file(g.seed_at) + ": seed"});
        Cell c;
        c.config = g.base_config.empty() ? parse_config_located(embedded::file("default.toml"), "default", sets)
                                         : load_config_located(g.base_config, sets);
        char name[96];
        std::snprintf(name, sizeof name, "%s_mu%.3g_phi%.3g_seed%02llu", mix.c_str(), g.dipole_ratio, ratio,
                      static_cast<unsigned long long>(g.seed));
        c.dir = g.runs_dir / name;
        c.label = mix + " φ₁/φ₂ = " + ratio_text(ratio);
        cells.push_back(std::move(c));
      }
    // Two distinct cells whose labels alone would name one folder get their scene's hash added.
    std::map<fs::path, int> uses;
    for (const Cell& c : cells) ++uses[c.dir];
    for (Cell& c : cells)
      if (uses[c.dir] > 1) c.dir += "_h" + run::config_hash(c.config).substr(0, 8);
    find_reusable(cells, g.reuse);
    simulate_missing(cells, *jobs);

    std::vector<analysis::Analysis> analyses;
    analyses.reserve(cells.size());
    for (const Cell& c : cells) analyses.push_back(analysis::analyse(c.state));
    render::PanelSpec spec;
    spec.title = g.title;
    spec.row_labels = g.mixtures;
    for (double r : g.mix_ratios) spec.column_labels.push_back("φ₁/φ₂ = " + ratio_text(r));
    spec.cell_px = g.cell_px;
    spec.cell_options.color = color;
    spec.cell_options.contacts = g.contacts;
    spec.cell_options.headings = g.headings;
    spec.cell_options.font_scale = g.font_scale;
    std::vector<render::PanelCell> pcs;
    for (std::size_t i = 0; i < cells.size(); ++i)
      pcs.push_back({&cells[i].state, &analyses[i],
                     g.figures ? figures_caption(analyses[i], cells[i].config.seed) : time_caption(cells[i].state)});
    render::Renderer renderer(64, 64, 4);
    const render::Canvas canvas = render::layout_panel(renderer.fonts(), spec, pcs);
    try {
      render::write_picture(g.out, renderer, canvas.list, canvas.width, canvas.height, spec.cell_options.background);
    } catch (const RuntimeFailure& e) {
      throw InputError(std::string("--out: ") + e.what());
    }
    std::fprintf(stderr, "magrains: wrote %s (%dx%d)\n", g.out.c_str(), canvas.width, canvas.height);
    exit_code = 0;
  });
}

}  // namespace mg::cli
