#include "scene/config.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "core/embedded.hpp"
#include "core/error.hpp"
#include "core/number_text.hpp"
#include "core/text_file.hpp"
#include "core/toml_file.hpp"
#include "core/toml_schema.hpp"
#include "scene/grain_types.hpp"
#include "scene/limits.hpp"

namespace mg {

std::string_view base_friction_name(BaseFriction m) {
  switch (m) {
    case BaseFriction::Coulomb: return "coulomb";
    case BaseFriction::Seed: return "seed";
    case BaseFriction::None: return "none";
  }
  return "?";
}
std::string_view force_precision_name(ForcePrecision p) {
  return p == ForcePrecision::Double ? "double" : "float";
}
std::string_view propulsion_frame_name(PropulsionFrame f) {
  return f == PropulsionFrame::Body ? "body" : "lab";
}

std::string_view placement_name(Placement p) {
  return p == Placement::Clean ? "clean" : "authors";
}

std::vector<GrainType> SceneConfig::grain_types() const {
  std::vector<GrainType> out;
  if (types.empty()) {
    const int n1 = n_type1();
    for (int t = 1; t <= 2; ++t) {
      GrainType g;
      g.name = "type " + std::to_string(t);
      g.count = t == 1 ? n1 : total_grains() - n1;
      g.shape = mixture[t == 1 ? 0 : 1] == 'D' ? Shape::disk() : Shape::triangle();
      g.friction = grain_friction;
      g.restitution = grain_restitution;
      g.moment = t == 1 ? dipole_ratio : -dipole_type2;
      g.propulsion = (t == 1 ? reverse_type1 : reverse_type2) ? Propulsion::Backward : Propulsion::Forward;
      out.push_back(g);
    }
    return out;
  }
  std::vector<double> fractions;
  for (const TypeSpec& t : types) fractions.push_back(t.fraction);
  const bool by_fraction = types.front().fraction > 0;
  const std::vector<int> shares =
      by_fraction ? grain_types::counts_from_fractions(fractions, n_grains) : std::vector<int>{};
  for (std::size_t i = 0; i < types.size(); ++i) {
    const TypeSpec& t = types[i];
    GrainType g;
    g.name = t.name;
    if (!grains.empty()) {
      for (const GrainSpec& s : grains) g.count += s.type == static_cast<int>(i) + 1;
    } else {
      g.count = by_fraction ? shares[i] : t.count;
    }
    g.shape = shape_of(t);
    g.density_kgpm2 = t.density_kgpm2;
    g.friction = t.friction;
    g.restitution = t.restitution;
    g.moment = t.moment;
    g.propulsion = t.propulsion;
    out.push_back(g);
  }
  return out;
}

Shape SceneConfig::shape_of_type(int type) const { return grain_types()[static_cast<std::size_t>(type - 1)].shape; }
double SceneConfig::signed_dipole_of_type(int type) const {
  if (types.empty()) return type == 1 ? dipole_ratio : -dipole_type2;
  return types[static_cast<std::size_t>(type - 1)].moment;
}
int SceneConfig::n_type1() const {
  if (!grains.empty()) {
    int n = 0;
    for (const auto& g : grains) n += g.type == 1;
    return n;
  }
  if (!types.empty()) return grain_types().front().count;
  return static_cast<int>(std::lround(n_grains * mix_ratio / (1.0 + mix_ratio)));
}
Arena SceneConfig::arena() const { return Arena{arena_sides, arena_diameter_d / 2.0}; }
double SceneConfig::weight_N() const { return units::kGrainMass_kg * gravity_mps2; }
double SceneConfig::packing_fraction() const {
  if (types.empty()) return total_grains() * units::kGrainArea_m2 / arena().area_d2();
  double area = 0;
  for (const GrainType& t : grain_types()) area += t.count * t.shape.area_d2();
  return area / arena().area_d2();
}
bool SceneConfig::has_dipoles() const {
  if (magnetic_prefactor == 0) return false;
  // A force needs two grains with dipoles.
  int with_dipole = 0;
  for (const GrainType& t : grain_types()) with_dipole += t.moment != 0 ? t.count : 0;
  return with_dipole >= 2;
}

namespace {

std::string fmt_double(double v) { return toml_float_text(v); }
std::string quote(std::string_view s) { return "\"" + std::string(s) + "\""; }

// Where a value came from, for messages: "file:line", "--set key" or an override's origin.
struct Origin {
  std::string source;
  const std::map<std::string, std::string>* overridden;
  std::string at(const std::string& key, const toml::node& n) const {
    auto it = overridden->find(key);
    if (it != overridden->end()) return it->second;
    return toml_at(source, n);
  }
  TomlValue value(const std::string& key, const toml::node& n) const { return {at(key, n), key, n}; }
};

[[noreturn]] void fail(const Origin& o, const std::string& key, const toml::node& n, const std::string& what) {
  o.value(key, n).fail(what);
}

// One TOML key of the scene: how to read it into the config and how to write it back.
struct Field {
  std::string key;  // "section.name"
  std::function<void(SceneConfig&, const toml::node&, const Origin&)> read;
  std::function<std::string(const SceneConfig&)> write;
  std::function<bool(const SceneConfig&)> omit = nullptr;  // to_toml leaves the key out when true
};

// The paper's two-type keys, which [[types]] replaces (to_toml leaves them out beside it).
bool has_type_list(const SceneConfig& c) { return !c.types.empty(); }

// A number within `b`: every number of a scene reaches Box2D as a float (limits.hpp; a finite
// double within a bound is finite as a float, every bound being far below FLT_MAX).
double read_bounded(const Origin& o, const std::string& key, const toml::node& n, const limits::Bound& b) {
  return o.value(key, n).number(b.lo, b.hi, b.lo_open);
}

Field real(std::string key, double SceneConfig::*m, limits::Bound b) {
  return {key, [=](SceneConfig& c, const toml::node& n, const Origin& o) { c.*m = read_bounded(o, key, n, b); },
          [=](const SceneConfig& c) { return fmt_double(c.*m); }};
}
Field real(std::string key, double SceneConfig::*m, double lo, double hi, bool lo_open = false) {
  return real(std::move(key), m, limits::Bound{lo, hi, lo_open});
}

template <class Int>
Field integer(std::string key, Int SceneConfig::*m, std::int64_t lo, std::int64_t hi) {
  return {key,
          [=](SceneConfig& c, const toml::node& n, const Origin& o) {
            c.*m = static_cast<Int>(o.value(key, n).integer(lo, hi));
          },
          [=](const SceneConfig& c) { return std::to_string(c.*m); }};
}

Field boolean(std::string key, bool SceneConfig::*m) {
  return {key,
          [=](SceneConfig& c, const toml::node& n, const Origin& o) { c.*m = o.value(key, n).boolean(); },
          [=](const SceneConfig& c) { return std::string(c.*m ? "true" : "false"); }};
}

template <class Enum>
Field choice(std::string key, Enum SceneConfig::*m, std::vector<std::pair<std::string, Enum>> names) {
  return {key,
          [=](SceneConfig& c, const toml::node& n, const Origin& o) {
            std::vector<std::string> allowed;
            for (auto& [s, e] : names) allowed.push_back(s);
            const std::string v = o.value(key, n).one_of(allowed);
            for (auto& [s, e] : names)
              if (v == s) c.*m = e;
          },
          [=](const SceneConfig& c) {
            for (auto& [s, e] : names)
              if (c.*m == e) return quote(s);
            return std::string("\"?\"");
          }};
}

const std::vector<Field>& fields() {
  static const std::vector<Field> table = [] {
    using C = SceneConfig;
    std::vector<Field> f;
    f.push_back({"scene.mixture",
                 [](C& c, const toml::node& n, const Origin& o) {
                   const std::vector<std::string> mixtures(kMixtures.begin(), kMixtures.end());
                   c.mixture = o.value("scene.mixture", n).one_of(mixtures);
                 },
                 [](const C& c) { return quote(c.mixture); }, has_type_list});
    Field n_grains = integer("scene.n_grains", &C::n_grains, static_cast<std::int64_t>(limits::kGrainCount.lo),
                             static_cast<std::int64_t>(limits::kGrainCount.hi));
    n_grains.write = [](const C& c) { return std::to_string(c.total_grains()); };  // [[grains]]: their count
    n_grains.omit = [](const C& c) { return c.target_packing_fraction > 0; };     // N follows from phi
    f.push_back(n_grains);
    f.push_back(real("scene.mix_ratio", &C::mix_ratio, 0, 1e6, true));
    f.back().omit = has_type_list;
    f.push_back(real("scene.dipole_ratio", &C::dipole_ratio, limits::kDipole));
    f.back().omit = has_type_list;
    f.push_back(real("scene.dipole_type2", &C::dipole_type2, limits::kDipole));
    f.back().omit = has_type_list;
    f.push_back(real("scene.packing_fraction", &C::target_packing_fraction, 0, 0.9, true));
    f.back().omit = [](const C& c) { return c.target_packing_fraction == 0; };
    f.push_back(integer("scene.seed", &C::seed, 0, std::int64_t{1} << 62));
    f.push_back(integer("scene.arena_sides", &C::arena_sides, static_cast<std::int64_t>(limits::kArenaSides.lo),
                        static_cast<std::int64_t>(limits::kArenaSides.hi)));
    f.push_back(real("scene.arena_diameter_d", &C::arena_diameter_d, limits::kArenaDiameter_d));
    f.push_back(choice("scene.placement", &C::placement,
                       {{"clean", Placement::Clean}, {"authors", Placement::Authors}}));
    f.push_back(integer("scene.settle_steps", &C::settle_steps, 0, 100000));
    f.push_back(real("physics.dt_s", &C::dt_s, limits::kTimeStep_s));
    f.push_back(real("physics.gravity_mps2", &C::gravity_mps2, 0.01, 1000));
    f.push_back(integer("physics.velocity_iterations", &C::velocity_iterations, 1, 500));
    f.push_back(integer("physics.position_iterations", &C::position_iterations, 0, 500));
    f.push_back(choice("physics.base_friction", &C::base_friction,
                       {{"coulomb", BaseFriction::Coulomb}, {"seed", BaseFriction::Seed}, {"none", BaseFriction::None}}));
    f.push_back(real("physics.base_friction_coefficient", &C::base_friction_coefficient, 0, 10));
    f.push_back(real("physics.grain_friction", &C::grain_friction, 0, 10));
    f.push_back(real("physics.grain_restitution", &C::grain_restitution, 0, 1));
    f.push_back(real("physics.wall_friction", &C::wall_friction, 0, 10));
    f.push_back(real("physics.wall_restitution", &C::wall_restitution, 0, 1));
    f.push_back(real("physics.restitution_threshold_mps", &C::restitution_threshold_mps, 0, 100));
    f.push_back(boolean("physics.restitution_at_impact_only", &C::restitution_at_impact_only));
    f.push_back(real("physics.magnetic_prefactor", &C::magnetic_prefactor, 0, 1e4));
    f.push_back(real("physics.magnetic_cutoff_d", &C::magnetic_cutoff_d, 0, 1e4));
    f.push_back(boolean("physics.cell_list", &C::cell_list));
    f.push_back(choice("physics.force_precision", &C::force_precision,
                       {{"double", ForcePrecision::Double}, {"float", ForcePrecision::Float}}));
    f.push_back(boolean("physics.sleep", &C::sleep));
    f.push_back(boolean("physics.bullets", &C::bullets));
    f.push_back(choice("physics.polygon_skin", &C::polygon_skin,
                       {{"box2d", PolygonSkin::Box2D}, {"shrunk", PolygonSkin::Shrunk}}));
    f.push_back(real("propulsion.impulse_force_fw", &C::impulse_force_fw, 0, 1e4));
    f.push_back(integer("propulsion.period_steps", &C::period_steps, 1, 1000000));
    f.push_back(real("propulsion.t_off_s", &C::t_off_s, 0, 1e6));
    f.push_back(boolean("propulsion.reverse_type1", &C::reverse_type1));
    f.back().omit = has_type_list;
    f.push_back(boolean("propulsion.reverse_type2", &C::reverse_type2));
    f.back().omit = has_type_list;
    f.push_back(choice("propulsion.frame", &C::frame,
                       {{"body", PropulsionFrame::Body}, {"lab", PropulsionFrame::Lab}}));
    f.push_back(real("propulsion.lab_direction_rad", &C::lab_direction_rad, -10, 10));
    f.push_back(real("stop.ke_threshold_fwd", &C::ke_threshold_fwd, 0, 1e6));
    f.push_back(real("stop.t_max_s", &C::t_max_s, limits::kTime_s.lo, limits::kTime_s.hi, true));
    f.push_back(real("stop.min_time_s", &C::min_time_s, limits::kTime_s));
    f.push_back(integer("stop.check_every_steps", &C::check_every_steps, 1, 1000000));
    f.push_back(integer("output.trajectory_every_steps", &C::trajectory_every_steps, 0, 100000000));
    f.push_back(integer("output.series_every_steps", &C::series_every_steps, 0, 100000000));
    return f;
  }();
  return table;
}

// The numeric keys of a [[grains]] entry and their bounds (shared with the XYZ columns).
struct GrainKey {
  const char* name;
  double GrainSpec::*member;
  limits::Bound bound;
  bool required;
};
const GrainKey kGrainKeys[] = {
    {"x_d", &GrainSpec::x_d, limits::kPosition_d, true},
    {"y_d", &GrainSpec::y_d, limits::kPosition_d, true},
    {"angle_rad", &GrainSpec::angle_rad, limits::kAngle_rad, false},
    {"vx_dps", &GrainSpec::vx_dps, limits::kVelocity_dps, false},
    {"vy_dps", &GrainSpec::vy_dps, limits::kVelocity_dps, false},
    {"omega_radps", &GrainSpec::omega_radps, limits::kAngularVelocity_radps, false},
};

// `max_type`: 2 for the paper's types, kMaxGrainTypes beside [[types]] (then checked against
// their number once they are read).
void read_grains(SceneConfig& c, const toml::node& n, const Origin& o, int max_type) {
  const auto* arr = n.as_array();
  if (!arr || !arr->is_array_of_tables()) o.value("grains", n).fail_got("must be an array of tables ([[grains]])");
  if (static_cast<double>(arr->size()) > limits::kGrainCount.hi)
    fail(o, "grains", n, "lists " + std::to_string(arr->size()) + " grains; at most " +
                             std::to_string(static_cast<int>(limits::kGrainCount.hi)) + " (as scene.n_grains)");
  int index = 0;
  for (const toml::node& item : *arr) {
    const auto& t = *item.as_table();
    const std::string prefix = "grains[" + std::to_string(index++) + "]";
    GrainSpec g;
    for (auto&& [k, v] : t) {
      const std::string key = prefix + "." + std::string(k.str());
      const std::string_view name = k.str();
      if (name == "type") {
        auto ty = v.value_exact<std::int64_t>();
        if (!ty || *ty < 1 || *ty > max_type)
          o.value(key, v).fail_got(max_type == 2 ? "must be 1 or 2" : "must be >= 1 and <= " + std::to_string(max_type));
        g.type = static_cast<int>(*ty);
        continue;
      }
      const GrainKey* gk = nullptr;
      for (const GrainKey& cand : kGrainKeys)
        if (name == cand.name) gk = &cand;
      if (!gk) {
        std::string allowed = "type";
        for (const GrainKey& a : kGrainKeys) allowed += ", " + std::string(a.name);
        toml_unknown_key(o.at(key, v), key, allowed);
      }
      g.*(gk->member) = read_bounded(o, key, v, gk->bound);
    }
    if (!t.contains("type"))
      fail(o, prefix + ".type", item, max_type == 2 ? "missing (1 or 2)" : "missing (a type of [[types]])");
    for (const GrainKey& gk : kGrainKeys)
      if (gk.required && !t.contains(gk.name))
        fail(o, prefix + "." + gk.name, item, "missing (the grain's centre, in grain diameters d)");
    c.grains.push_back(g);
  }
  if (c.grains.empty()) fail(o, "grains", n, "lists no grains");
}

void apply_override(toml::table& root, const Override& ov, std::map<std::string, std::string>& overridden) {
  const std::string& assignment = ov.assignment;
  // A located override (a sweep or panel line) names its line; a --set names itself.
  const std::string who = ov.origin.empty() ? "--set " + excerpt(assignment) : ov.origin + ": " + excerpt(assignment);
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(one_line(who + ": expected key=value, e.g. --set physics.dt_s=0.002"));
  const std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  const auto dot = key.find('.');
  if (dot == std::string::npos || key.find('.', dot + 1) != std::string::npos)
    throw InputError(one_line(who + ": key must be section.name, e.g. physics.dt_s"));
  const std::string origin = ov.origin.empty() ? "--set " + excerpt(key) : ov.origin;
  // "v = 1\nx = 2" would parse as two keys and drop the second silently.
  if (value.find_first_of("\n\r") != std::string::npos)
    throw InputError(one_line(origin + ": " + excerpt(key) + ": the value holds a line break (one value per --set)"));
  // A bare word is a string: --set scene.mixture=TT
  toml::table parsed = try_parse_toml("v = " + value).value_or(toml::table{{"v", value}});
  const std::string section = key.substr(0, dot), name = key.substr(dot + 1);
  if (!root.contains(section)) {
    root.insert(section, toml::table{});
    overridden.emplace(section, origin);  // a section only an override names
  }
  auto* sec = root[section].as_table();
  if (!sec) throw InputError(one_line(who + ": " + section + " is not a table"));
  sec->insert_or_assign(name, *parsed["v"].node());
  overridden[key] = origin;
}

}  // namespace

std::vector<Override> from_set_flags(const std::vector<std::string>& sets) {
  std::vector<Override> out;
  for (const auto& s : sets) out.push_back({s, ""});
  return out;
}

SceneConfig parse_config(std::string_view text, const std::string& source,
                         const std::vector<std::string>& overrides) {
  return parse_config_located(text, source, from_set_flags(overrides));
}

SceneConfig parse_config_located(std::string_view text, const std::string& source,
                                 const std::vector<Override>& overrides) {
  toml::table root = parse_toml(text, source);
  std::map<std::string, std::string> overridden;
  for (const auto& o : overrides) apply_override(root, o, overridden);
  const Origin origin{source, &overridden};

  std::map<std::string, const Field*> by_key;
  std::set<std::string> sections;
  for (const Field& f : fields()) {
    by_key[f.key] = &f;
    sections.insert(f.key.substr(0, f.key.find('.')));
  }
  SceneConfig c;
  const toml::node* n_grains_node = nullptr;
  const toml::node* phi_node = nullptr;
  std::set<std::string> present;
  std::vector<const toml::node*> type_nodes;
  const grain_types::AtFn at = [&](const std::string& key, const toml::node& n) { return origin.at(key, n); };
  for (auto&& [sk, sv] : root) {
    const std::string section(sk.str());
    if (section == "grains") {
      read_grains(c, sv, origin, root.contains("types") ? kMaxGrainTypes : 2);
      continue;
    }
    if (section == "types") {
      grain_types::read_types(c, sv, at, type_nodes);
      continue;
    }
    if (!sections.count(section)) {
      toml_unknown_section(origin.at(section, sv), section,
                           "scene, physics, propulsion, stop, output, [[grains]], [[types]]");
    }
    const auto* table = sv.as_table();
    if (!table) origin.value(section, sv).fail_got("must be a table");
    for (auto&& [k, v] : *table) {
      const std::string key = section + "." + std::string(k.str());
      auto it = by_key.find(key);
      if (it == by_key.end()) {
        std::string allowed;
        for (const Field& f : fields())
          if (f.key.rfind(section + ".", 0) == 0)
            allowed += (allowed.empty() ? "" : ", ") + f.key.substr(section.size() + 1);
        toml_unknown_key(origin.at(key, v), key, allowed, section);
      }
      it->second->read(c, v, origin);
      present.insert(key);
      if (key == "scene.n_grains") n_grains_node = &v;
      if (key == "scene.packing_fraction") phi_node = &v;
    }
  }
  if (n_grains_node && phi_node)
    fail(origin, "scene.packing_fraction", *phi_node, "conflicts with scene.n_grains (give one: N follows from phi)");
  if (phi_node && !c.grains.empty())
    fail(origin, "scene.packing_fraction", *phi_node, "conflicts with the [[grains]] listed (they set N)");
  if (!c.grains.empty()) {
    const int listed = static_cast<int>(c.grains.size());
    if (n_grains_node && c.n_grains != listed)
      fail(origin, "scene.n_grains", *n_grains_node,
           std::to_string(c.n_grains) + " contradicts the " + std::to_string(listed) +
               " [[grains]] listed (leave scene.n_grains out, or make it " + std::to_string(listed) + ")");
    c.n_grains = listed;
  }
  // Checks that involve several keys.
  if (c.min_time_s > c.t_max_s)
    throw InputError(source + ": stop.min_time_s: must not exceed stop.t_max_s (" + fmt_double(c.min_time_s) +
                     " > " + fmt_double(c.t_max_s) + ")");
  grain_types::check_types(c, at, present, type_nodes, n_grains_node, phi_node, source);
  if (c.types.empty() && phi_node) {
    // N from phi with the paper's two types, both of area pi/4.
    const double n = std::round(c.target_packing_fraction * c.arena().area_d2() / units::kGrainArea_m2);
    if (n < limits::kGrainCount.lo || n > limits::kGrainCount.hi)
      fail(origin, "scene.packing_fraction", *phi_node,
           "gives N = " + short_number_text(n) + " grains; N must be >= 1 and <= 5000");
    c.n_grains = static_cast<int>(n);
  }
  if (c.grains.empty() && c.types.empty()) {
    const int n1 = c.n_type1();
    if (n1 < 0 || n1 > c.n_grains)
      throw InputError(source + ": scene.mix_ratio: gives no valid N_1 for n_grains = " + std::to_string(c.n_grains));
  }
  return c;
}

SceneConfig load_config_file(const std::string& path, const std::vector<std::string>& overrides) {
  return load_config_located(path, from_set_flags(overrides));
}

SceneConfig load_config_located(const std::string& path, const std::vector<Override>& overrides) {
  return parse_config_located(read_text_file(path, "config file", kMaxTomlBytes), path, overrides);
}

SceneConfig default_config(const std::vector<std::string>& overrides) {
  return parse_config(embedded::file("default.toml"), "default", overrides);
}

std::string to_toml(const SceneConfig& c) {
  std::ostringstream os;
  os << "# magrains resolved scene: `magrains run` on this file reruns it exactly.\n";
  std::string section;
  for (const Field& f : fields()) {
    const std::string s = f.key.substr(0, f.key.find('.'));
    if (s != section) {
      os << (section.empty() ? "" : "\n") << "[" << s << "]\n";
      section = s;
    }
    if (f.omit && f.omit(c)) continue;
    os << f.key.substr(s.size() + 1) << " = " << f.write(c) << "\n";
  }
  os << grain_types::types_toml(c);
  for (const GrainSpec& g : c.grains) {
    os << "\n[[grains]]\ntype = " << g.type << "\nx_d = " << fmt_double(g.x_d) << "\ny_d = " << fmt_double(g.y_d)
       << "\nangle_rad = " << fmt_double(g.angle_rad) << "\nvx_dps = " << fmt_double(g.vx_dps)
       << "\nvy_dps = " << fmt_double(g.vy_dps) << "\nomega_radps = " << fmt_double(g.omega_radps) << "\n";
  }
  return os.str();
}

}  // namespace mg
