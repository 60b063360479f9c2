#include "panel/grid_spec.hpp"

#include <algorithm>
#include <set>

#include "core/embedded.hpp"
#include "core/error.hpp"
#include "core/print_width.hpp"
#include "core/text_file.hpp"
#include "core/toml_file.hpp"
#include "core/toml_schema.hpp"

namespace mg::panel {
namespace fs = std::filesystem;
namespace {

// "<file>:<line>: <key>: <what>", or "<file>: ..." for a key that is not there.
[[noreturn]] void bad(const std::string& file, const toml::node* n, const std::string& key, const std::string& what) {
  toml_fail(n ? toml_at(file, *n) : file, key, what);
}
TomlValue value(const std::string& file, const toml::node& n, const std::string& key) {
  return {toml_at(file, n), key, n};
}

// A scene key as an axis or a fixed key: section.name (its name and value are checked
// against the scene's own keys when the cells' configs are built).
void check_key(const std::string& file, const toml::node& n, const std::string& where, const std::string& key) {
  const auto dot = key.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == key.size() || key.find('.', dot + 1) != std::string::npos)
    bad(file, &n, where, "key " + excerpt(key) + " must be a scene key section.name, e.g. propulsion.period_steps");
  if (key == "scene.seed") bad(file, &n, where, "scene.seed: give the seed as seed = N or \"representative\"");
}

GridAxis read_grid_axis(const std::string& file, const std::string& role, const toml::node& n) {
  const auto* t = n.as_table();
  if (!t) value(file, n, role).fail_got("must be a table { key = \"section.name\", values = [...] }");
  for (auto&& [k, v] : *t)
    if (k.str() != "key" && k.str() != "values")
      toml_unknown_key(toml_at(file, v), role + "." + std::string(k.str()), "key, values");
  const toml::node* key = t->get("key");
  if (!key) bad(file, &n, role + ".key", "missing (a scene key as a string, e.g. \"scene.mix_ratio\")");
  GridAxis a;
  a.role = role;
  a.key = value(file, *key, role + ".key").string();
  check_key(file, *key, role, a.key);
  const toml::node* values = t->get("values");
  if (!values) bad(file, &n, role + ": " + a.key, "values: missing (give at least one value)");
  a.values = sweep::read_axis(file, role + ": " + a.key, *values).values;
  a.origin = toml_at(file, *values);
  return a;
}

// Every axis and fixed key once: a key on two of them is refused at its second place.
void check_distinct(const GridSpec& g, const std::vector<std::pair<std::string, std::string>>& fixed_at) {
  std::vector<std::pair<std::string, std::string>> seen;  // key, "rows (grid.toml:4)"
  auto add = [&](const std::string& key, const std::string& where, const std::string& at) {
    for (const auto& [k, w] : seen)
      if (k == key) throw InputError(at + ": " + where + ": " + key + ": already on the " + w + "; a key goes on one axis");
    seen.emplace_back(key, where + " (" + at + ")");
  };
  add(g.rows.key, "rows", g.rows.origin);
  add(g.columns.key, "columns", g.columns.origin);
  if (g.pages) add(g.pages->key, "pages", g.pages->origin);
  for (const auto& [key, at] : fixed_at) add(key, "fix", at);
}

}  // namespace

GridSpec parse_grid_file(const fs::path& path) {
  const std::string file = path.string();
  const toml::table t = load_toml_file(path, "panel grid file");
  GridSpec g;
  g.source = file;
  for (auto&& [k, v] : t) {
    const std::string key(k.str());
    static const char* known[] = {"title", "base_config", "rows", "columns", "pages", "fix", "seed", "seeds", "runs",
                                  "reuse", "color", "contacts", "headings", "figures", "font_scale", "cell_px",
                                  "width", "dpi", "out"};
    static const char* legacy[] = {"mixtures", "mix_ratios", "dipole_ratio", "set"};
    if (std::find(std::begin(legacy), std::end(legacy), key) != std::end(legacy))
      bad(file, &v, key, "the grid format changed: give rows = { key = ..., values = [...] }, columns and fix "
                         "(docs/rendering.md, \"Panels\"; configs/panels/fig1.toml)");
    if (std::find(std::begin(known), std::end(known), key) == std::end(known)) {
      std::string allowed;
      for (const char* k : known) allowed += (allowed.empty() ? "" : ", ") + std::string(k);
      toml_unknown_key(toml_at(file, v), key, allowed);
    }
  }
  auto str = [&](const char* key, std::string& into) {
    if (const toml::node* n = t.get(key)) {
      into = value(file, *n, key).string();
      // A title goes into SVG and PDF text, where a control character is not well-formed XML.
      if (has_control_character(into)) bad(file, n, key, "string " + toml_value_text(*n) + " holds a control character");
    }
  };
  str("title", g.title);
  str("color", g.style.color);
  std::string base;
  str("base_config", base);
  g.base_source = base.empty() ? "default" : base;
  g.base_text = base.empty() ? embedded::file("default.toml") : read_text_file(base, "config file", kMaxTomlBytes);

  if (const toml::node* n = t.get("rows")) g.rows = read_grid_axis(file, "rows", *n);
  else bad(file, nullptr, "rows", "missing (e.g. rows = { key = \"scene.mixture\", values = [\"DD\", \"TT\"] })");
  if (const toml::node* n = t.get("columns")) g.columns = read_grid_axis(file, "columns", *n);
  else bad(file, nullptr, "columns", "missing (e.g. columns = { key = \"scene.mix_ratio\", values = [0.053, 1.0] })");
  if (const toml::node* n = t.get("pages")) g.pages = read_grid_axis(file, "pages", *n);

  std::vector<std::pair<std::string, std::string>> fixed_at;
  if (const toml::node* n = t.get("fix")) {
    const auto* ft = n->as_table();
    if (!ft) value(file, *n, "fix").fail_got("must be a table of scene keys, e.g. fix = { \"propulsion.period_steps\" = 5 }");
    std::vector<std::pair<std::string, const toml::node*>> entries;
    sweep::collect_extra(file, "", *ft, entries);
    for (const auto& [key, v] : entries) {
      check_key(file, *v, "fix", key);
      if (v->is_array()) bad(file, v, "fix: " + key, "a fixed key takes one value (an axis takes a list)");
      const sweep::AxisValue value = sweep::read_axis(file, "fix: " + key, *v).values.front();
      g.fixed.push_back({key + "=" + value.toml, toml_at(file, *v) + ": fix"});
      fixed_at.emplace_back(key, toml_at(file, *v));
    }
  }
  check_distinct(g, fixed_at);

  g.seed = 1;
  if (const toml::node* n = t.get("seed")) {
    if (n->value_exact<std::string>() == std::optional<std::string>("representative")) g.seed.reset();
    else if (!n->is_integer() || *n->value<std::int64_t>() < 0)
      value(file, *n, "seed").fail_got("must be an integer >= 0 or \"representative\"");
    else g.seed = static_cast<std::uint64_t>(*n->value<std::int64_t>());
  }
  if (const toml::node* n = t.get("seeds")) g.seeds = sweep::read_seeds(file, "seeds", *n);
  if (!g.seed && g.seeds.empty())
    bad(file, t.get("seed"), "seed", "\"representative\" needs seeds = N or a list (the seeds of the median <k_1>)");

  if (const toml::node* n = t.get("reuse")) {
    if (!n->is_array()) value(file, *n, "reuse").fail_got("must be an array of folder names");
    for (auto&& e : *n->as_array()) g.reuse.emplace_back(value(file, e, "reuse").string());
  }
  for (auto [key, into] : {std::pair{"contacts", &g.style.contacts}, std::pair{"headings", &g.style.headings},
                           std::pair{"figures", &g.style.figures}})
    if (const toml::node* n = t.get(key)) *into = value(file, *n, key).boolean();
  if (const toml::node* n = t.get("font_scale")) g.style.font_scale = value(file, *n, "font_scale").number(0.5, 4);
  if (const toml::node* n = t.get("dpi")) g.style.dpi = value(file, *n, "dpi").number(10, 10000);
  if (const toml::node* n = t.get("cell_px"))
    g.style.cell_px = static_cast<int>(value(file, *n, "cell_px").integer(100, 2000));
  if (const toml::node* n = t.get("width")) {
    const TomlValue v = value(file, *n, "width");
    const PrintWidthText w = read_print_width(v.string());
    if (!w.problem.empty()) v.fail_got(w.problem);
    if (const toml::node* c = t.get("cell_px"))
      v.fail_got("not with cell_px (" + toml_at(file, *c) + "): the cells' size follows from the width");
    g.style.width_origin = toml_at(file, *n) + ": width";
    g.style.width_got = " (got " + toml_value_text(*n) + ")";
    g.style.width_cm = w.cm;
  }
  std::string runs = "out/panels/" + path.stem().string(), out;
  str("runs", runs);
  str("out", out);
  g.runs_dir = runs;
  g.out = out.empty() ? fs::path(path).replace_extension(".png") : fs::path(out);
  return g;
}

GridSpec grid_from_sweep(const FromSweep& f) {
  const sweep::SweepSpec spec = sweep::load_sweep_file(f.sweep_file);
  GridSpec g;
  g.source = f.sweep_file;
  g.base_text = spec.base_text;
  g.base_source = spec.base_source;
  g.sweep_points = sweep::expand_points(spec);
  g.sweep_out = f.sweep_out;
  g.reuse = {f.sweep_out};
  g.seed = f.seed;
  g.seeds = spec.seeds;
  g.runs_dir = fs::path("out/panels") / fs::path(f.sweep_file).stem();
  g.out = fs::path(f.sweep_file).stem().string() + "-panel.png";
  for (const auto& s : spec.inline_sets) g.fixed.push_back({s.key + "=" + s.toml, s.origin});

  auto full = [](const std::string& k) { return k.find('.') == std::string::npos ? "scene." + k : k; };
  std::vector<std::string> fixed_keys;
  for (const std::string& fx : f.fixes) {
    const auto eq = fx.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--fix " + excerpt(fx) + ": expected KEY=VALUE, e.g. --fix scene.mix_ratio=1");
    const std::string key = full(fx.substr(0, eq));
    if (key == "scene.seed") throw InputError("--fix " + excerpt(fx) + ": give the seed with --seed");
    fixed_keys.push_back(key);
    g.fixed.push_back({key + "=" + fx.substr(eq + 1), "--fix " + excerpt(key)});
  }
  auto axis = [&](const std::string& role, const std::string& flag, const std::string& given) {
    const std::string key = full(given);
    std::string keys;
    for (const sweep::Axis& a : spec.axes) {
      if (a.key == key) return GridAxis{role, key, a.values, a.origin};
      keys += (keys.empty() ? "" : ", ") + a.key;
    }
    throw InputError(flag + " " + excerpt(given) + ": not an axis of " + f.sweep_file + " (its axes: " + keys + ")");
  };
  g.rows = axis("rows", "--rows", f.rows);
  g.columns = axis("columns", "--cols", f.columns);
  if (!f.pages.empty()) g.pages = axis("pages", "--pages", f.pages);
  std::vector<std::pair<std::string, std::string>> placed = {{g.rows.key, "--rows"}, {g.columns.key, "--cols"}};
  if (g.pages) placed.emplace_back(g.pages->key, "--pages");
  for (const std::string& k : fixed_keys) placed.emplace_back(k, "--fix");
  for (std::size_t i = 0; i < placed.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (placed[i].first == placed[j].first)
        throw InputError(placed[i].second + " " + placed[i].first + ": already given with " + placed[j].second +
                         "; a key goes on one axis");
  // The sweep's other axes: one value is a fixed key; more must be placed or fixed.
  for (const sweep::Axis& a : spec.axes) {
    const bool is_placed = std::any_of(placed.begin(), placed.end(), [&](const auto& p) { return p.first == a.key; });
    if (is_placed) continue;
    if (a.values.size() > 1) {
      std::string values;
      for (const auto& v : a.values) values += (values.empty() ? "" : ", ") + v.label;
      throw InputError(a.origin + ": " + a.key + ": the sweep has " + std::to_string(a.values.size()) + " values (" +
                       values + "); put it on --rows, --cols or --pages, or --fix " + a.key + "=VALUE");
    }
    g.fixed.push_back({a.key + "=" + a.values.front().toml, a.origin});
  }
  return g;
}

}  // namespace mg::panel
