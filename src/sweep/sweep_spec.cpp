#include "sweep/sweep_spec.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <set>

#include "core/embedded.hpp"
#include "core/error.hpp"
#include "core/number_text.hpp"
#include "core/text_file.hpp"
#include "core/toml_file.hpp"
#include "core/toml_schema.hpp"
#include "scene/config.hpp"

namespace mg::sweep {
namespace {

const std::set<std::string> kSceneSections = {"scene", "physics", "propulsion", "stop", "output"};
std::string at(const std::string& source, const toml::node& n) { return toml_at(source, n); }
TomlValue value(const std::string& source, const toml::node& n, const std::string& key) {
  return {at(source, n), key, n};
}

[[noreturn]] void fail(const std::string& source, const toml::node& n, const std::string& key,
                       const std::string& what) {
  value(source, n, key).fail(what);
}

// A scalar TOML value as TOML text and as a label; arrays and tables are refused.
AxisValue scalar(const std::string& source, const std::string& key, const toml::node& n) {
  if (auto s = n.value_exact<std::string>()) {
    // A label becomes a folder name and a CSV cell; a control character has no place there.
    if (has_control_character(*s)) fail(source, n, key, "string " + toml_value_text(n) + " holds a control character");
    return {toml_quoted(*s), *s};
  }
  if (auto i = n.value_exact<std::int64_t>()) return {std::to_string(*i), std::to_string(*i)};
  if (auto d = n.value_exact<double>()) {
    if (!std::isfinite(*d)) value(source, n, key).fail_got("must be finite");
    return {toml_float_text(*d), short_number_text(*d)};
  }
  if (auto b = n.value_exact<bool>()) return {*b ? "true" : "false", *b ? "true" : "false"};
  value(source, n, key).fail_got("must be a string, number or boolean");
}

Axis default_axis(const std::string& key, const std::vector<std::string>& values, bool strings) {
  Axis a{key, {}, "default"};
  for (const auto& v : values) a.values.push_back({strings ? "\"" + v + "\"" : v, v});
  return a;
}

void check_scene_key(const std::string& source, const toml::node& n, const std::string& key) {
  const auto dot = key.find('.');
  if (dot == std::string::npos || key.find('.', dot + 1) != std::string::npos ||
      !kSceneSections.count(key.substr(0, dot)))
    toml_unknown_key(at(source, n), key,
                     "as an extra axis, a scene key section.name, section one of scene, physics, propulsion, stop, "
                     "output");
  if (key == "scene.seed") fail(source, n, key, "give seeds as sweep.seeds");
}

}  // namespace

std::vector<std::uint64_t> read_seeds(const std::string& source, const std::string& key, const toml::node& n) {
  std::vector<std::uint64_t> seeds;
  if (n.is_integer()) {  // a count: seeds 1..N
    const std::int64_t count = value(source, n, key).integer(1, 1000000);
    for (std::int64_t s = 1; s <= count; ++s) seeds.push_back(static_cast<std::uint64_t>(s));
    return seeds;
  }
  const auto* arr = n.as_array();
  if (!arr) value(source, n, key).fail_got("must be a seed count or a list of seeds");
  if (arr->empty()) fail(source, n, key, "empty axis (give a count or at least one seed)");
  std::set<std::int64_t> seen;
  for (const toml::node& v : *arr) {
    auto s = v.value_exact<std::int64_t>();
    if (!s || *s < 0) value(source, v, key).fail_got("must be a non-negative integer");
    if (!seen.insert(*s).second) fail(source, v, key, "seed " + std::to_string(*s) + " listed twice");
    seeds.push_back(static_cast<std::uint64_t>(*s));
  }
  return seeds;
}

void collect_extra(const std::string& source, const std::string& prefix, const toml::table& t,
                   std::vector<std::pair<std::string, const toml::node*>>& out) {
  for (auto&& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table()) collect_extra(source, key, *sub, out);
    else out.emplace_back(key, &v);
  }
}

Axis read_axis(const std::string& source, const std::string& key, const toml::node& n) {
  Axis a{key, {}, at(source, n)};
  const auto* arr = n.as_array();
  if (!arr) {
    a.values.push_back(scalar(source, key, n));  // a single value is a one-point axis
    return a;
  }
  if (arr->empty()) fail(source, n, key, "empty axis (give at least one value)");
  std::set<std::string> seen;
  for (const toml::node& v : *arr) {
    AxisValue av = scalar(source, key, v);
    if (!seen.insert(av.toml).second) fail(source, v, key, "value " + av.label + " listed twice");
    a.values.push_back(av);
  }
  return a;
}

SweepSpec parse_sweep(std::string_view text, const std::string& source, const std::filesystem::path& dir) {
  const toml::table root = parse_toml(text, source);
  SweepSpec spec;
  spec.source = source;
  spec.base_source = "default";
  spec.base_text = embedded::file("default.toml");

  const toml::node* sweep_node = root.get("sweep");
  if (!sweep_node) throw InputError(source + ": sweep: missing [sweep] table (it lists the axes)");
  const auto* sweep = sweep_node->as_table();
  if (!sweep) value(source, *sweep_node, "sweep").fail_got("must be a table");

  Axis mixture = default_axis("scene.mixture", std::vector<std::string>(kMixtures.begin(), kMixtures.end()), true);
  Axis dipole = default_axis("scene.dipole_ratio", {"1", "2", "3", "4", "5"}, false);
  Axis mix = default_axis("scene.mix_ratio", {"0.053", "0.333", "1.0"}, false);
  for (auto& v : mix.values) v.label = v.label == "1.0" ? "1" : v.label;
  for (int s = 1; s <= kDefaultSeedCount; ++s) spec.seeds.push_back(static_cast<std::uint64_t>(s));
  std::vector<Axis> extras;
  std::set<std::string> extra_keys;

  std::vector<std::pair<std::string, const toml::node*>> entries;
  collect_extra(source, "", *sweep, entries);
  for (auto& [name, node] : entries) {
    const std::string key = "sweep." + name;
    const toml::node& n = *node;
    if (name == "base") {
      auto p = n.value_exact<std::string>();
      if (!p || p->empty()) value(source, n, key).fail_got("must be a config path (relative to the sweep file)");
      std::filesystem::path path = *p;
      if (path.is_relative()) path = dir / path;
      try {
        spec.base_text = read_text_file(path, "config file", kMaxTomlBytes);
      } catch (const InputError& e) {
        fail(source, n, key, std::string("base config ") + e.what());
      }
      spec.base_source = path.string();
    } else if (name == "mixture") {
      mixture = read_axis(source, key, n);
      const std::vector<std::string> mixtures(kMixtures.begin(), kMixtures.end());
      for (std::size_t i = 0; i < mixture.values.size(); ++i)
        value(source, n.as_array() ? *n.as_array()->get(i) : n, key).one_of(mixtures);
      mixture.key = "scene.mixture";
    } else if (name == "dipole_ratio") {
      dipole = read_axis(source, key, n);
      dipole.key = "scene.dipole_ratio";
    } else if (name == "mix_ratio") {
      mix = read_axis(source, key, n);
      mix.key = "scene.mix_ratio";
    } else if (name == "seeds") {
      spec.seeds = read_seeds(source, key, n);
    } else if (name.find('.') != std::string::npos) {
      check_scene_key(source, n, name);
      if (name == "scene.mixture" || name == "scene.dipole_ratio" || name == "scene.mix_ratio")
        fail(source, n, key, "give this axis as sweep." + name.substr(6));
      if (!extra_keys.insert(name).second) fail(source, n, key, "axis given twice");
      Axis a = read_axis(source, name, n);
      extras.push_back(a);
    } else {
      toml_unknown_key(at(source, n), key,
                       "base, mixture, dipole_ratio, mix_ratio, seeds, or a scene key \"section.name\" as an extra "
                       "axis",
                       "sweep");
    }
  }
  spec.axes = {mixture, dipole, mix};
  for (auto& a : extras) spec.axes.push_back(a);

  // Inline scene keys: every other table of the sweep file.
  for (auto&& [sk, sv] : root) {
    const std::string section(sk.str());
    if (section == "sweep") continue;
    if (section == "grains") fail(source, sv, "grains", "[[grains]] belongs in the base config, not in a sweep file");
    if (!kSceneSections.count(section))
      toml_unknown_section(at(source, sv), section, "sweep, scene, physics, propulsion, stop, output");
    const auto* table = sv.as_table();
    if (!table) value(source, sv, section).fail_got("must be a table");
    for (auto&& [k, v] : *table) {
      const std::string key = section + "." + std::string(k.str());
      if (key == "scene.seed") fail(source, v, key, "give seeds as sweep.seeds");
      for (const Axis& a : spec.axes)
        if (a.key == key) fail(source, v, key, "is an axis of the sweep; give its values in [sweep]");
      spec.inline_sets.push_back({key, scalar(source, key, v).toml, at(source, v)});
    }
  }
  return spec;
}

SweepSpec load_sweep_file(const std::string& path) {
  return parse_sweep(read_text_file(path, "sweep file", kMaxTomlBytes), path, std::filesystem::path(path).parent_path());
}

}  // namespace mg::sweep
