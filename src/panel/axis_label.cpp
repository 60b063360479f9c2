#include "panel/axis_label.hpp"

#include <toml++/toml.h>

#include <array>

#include "core/number_text.hpp"
#include "core/toml_file.hpp"

namespace mg::panel {
namespace {

struct KnownKey {
  std::string_view key, symbol, unit;
};
// The symbols of docs/model.md for the keys a reader knows by a symbol.
constexpr std::array<KnownKey, 15> kKnown = {{
    {"scene.dipole_ratio", "μ₁/μ₂", ""},
    {"scene.mix_ratio", "φ₁/φ₂", ""},
    {"scene.dipole_type2", "|μ₂|", ""},
    {"scene.n_grains", "N", ""},
    {"scene.seed", "seed", ""},
    {"propulsion.period_steps", "P", "steps"},
    {"propulsion.impulse_force_fw", "F_imp", "F_w"},
    {"propulsion.t_off_s", "t_off", "s"},
    {"physics.base_friction", "base friction", ""},
    {"physics.base_friction_coefficient", "ν", ""},
    {"physics.dt_s", "Δt", "s"},
    {"physics.gravity_mps2", "g", "m/s²"},
    {"stop.min_time_s", "t_min", "s"},
    {"stop.t_max_s", "t_max", "s"},
    {"stop.ke_threshold_fwd", "E_k stop", "F_w d"},
}};

// Unit suffixes of the scene's key names (scene/config.hpp), longest first.
constexpr std::array<std::pair<std::string_view, std::string_view>, 9> kUnitSuffixes = {{
    {"_radps", "rad/s"},
    {"_steps", "steps"},
    {"_mps2", "m/s²"},
    {"_mps", "m/s"},
    {"_fwd", "F_w d"},
    {"_rad", "rad"},
    {"_fw", "F_w"},
    {"_s", "s"},
    {"_d", "d"},
}};

}  // namespace

std::string value_text(std::string_view toml_value) {
  const auto parsed = try_parse_toml("v = " + std::string(toml_value));
  if (!parsed) return std::string(toml_value);
  const toml::table& t = *parsed;
  const toml::node& v = *t.get("v");
  if (auto s = v.value_exact<std::string>()) return *s;
  if (auto i = v.value_exact<std::int64_t>()) return std::to_string(*i);
  if (auto d = v.value_exact<double>()) return shortest_number_text(*d);
  if (auto b = v.value_exact<bool>()) return *b ? "true" : "false";
  return std::string(toml_value);
}

std::string axis_label(const std::string& key, std::string_view toml_value) {
  const std::string value = value_text(toml_value);
  if (key == "scene.mixture") return value;
  for (const KnownKey& k : kKnown)
    if (key == k.key) {
      const std::string unit = k.unit == "steps" && value == "1" ? "step" : std::string(k.unit);
      return std::string(k.symbol) + " = " + value + (unit.empty() ? "" : " " + unit);
    }
  std::string name = key.substr(key.find('.') + 1), unit;
  for (const auto& [suffix, u] : kUnitSuffixes)
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      name.resize(name.size() - suffix.size());
      unit = u;
      break;
    }
  for (char& c : name)
    if (c == '_') c = ' ';
  return name + " = " + value + (unit.empty() ? "" : " " + unit);
}

}  // namespace mg::panel
