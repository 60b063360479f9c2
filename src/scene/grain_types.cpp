// [[types]] of a scene (grain_types.hpp, docs/model.md "Grain types").

#include "scene/grain_types.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "core/number_text.hpp"
#include "core/toml_schema.hpp"
#include "scene/limits.hpp"

namespace mg {

std::string_view propulsion_name(Propulsion p) {
  switch (p) {
    case Propulsion::Forward: return "on";
    case Propulsion::Backward: return "backward";
    case Propulsion::Off: return "off";
  }
  return "?";
}

Shape shape_of(const TypeSpec& t) {
  if (!t.vertices.empty()) {
    std::vector<geometry::Vec2> v = t.vertices;
    const Shape as_given = Shape::polygon(v);
    double scale = 1;
    if (t.diameter_d > 0) scale = t.diameter_d / as_given.equal_area_diameter_d();
    if (t.circumradius_d > 0) scale = t.circumradius_d / as_given.circumradius_d();
    if (scale == 1) return as_given;
    for (auto& p : v) p = {p.x * scale, p.y * scale};
    return Shape::polygon(v);
  }
  if (t.sides == 0) return Shape::disk(t.circumradius_d > 0 ? 2 * t.circumradius_d : t.diameter_d);
  return t.circumradius_d > 0 ? Shape::regular_circumradius(t.sides, t.circumradius_d)
                              : Shape::regular(t.sides, t.diameter_d);
}

namespace grain_types {
namespace {

constexpr limits::Bound kSize_d{0, 100, true};  // diameter_d, circumradius_d
constexpr double kMinPolygonInradius_d = 0.02;   // twice Box2D's polygon skin (0.01 d)
constexpr double kMaxPackingFraction = 0.9;      // sum N_i a_i / A, as scene.packing_fraction

std::string key_of(int i, const std::string& name) { return "types[" + std::to_string(i) + "]." + name; }

// The value of `name` in a [[types]] table, for its line; the table itself when absent.
const toml::node& node_of(const toml::node& table, const std::string& name) {
  const toml::node* n = table.as_table() ? table.as_table()->get(name) : nullptr;
  return n ? *n : table;
}

}  // namespace

void read_types(SceneConfig& c, const toml::node& n, const AtFn& at, std::vector<const toml::node*>& nodes) {
  auto value = [&](const std::string& key, const toml::node& v) { return TomlValue{at(key, v), key, v}; };
  const auto* arr = n.as_array();
  if (!arr || !arr->is_array_of_tables()) value("types", n).fail_got("must be an array of tables ([[types]])");
  if (arr->empty()) value("types", n).fail("lists no types");
  if (static_cast<int>(arr->size()) > kMaxGrainTypes)
    value("types", n).fail("lists " + std::to_string(arr->size()) + " types; at most " + std::to_string(kMaxGrainTypes) +
                           " (one colour each from the colour-blind-safe set)");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  int index = 0;
  for (const toml::node& item : *arr) {
    const int i = index++;
    const auto& table = *item.as_table();
    TypeSpec t;
    t.name = "type " + std::to_string(i + 1);
    t.friction = t.restitution = nan;
    std::string shape_key;  // the first of shape, sides, vertices given
    std::string size_key;
    std::string count_key;
    auto one_of_group = [&](std::string& given, const std::string& key, const toml::node& v, const char* what) {
      if (!given.empty()) value(key, v).fail("conflicts with " + given + " (give one " + what + ")");
      given = key;
    };
    for (auto&& [k, v] : table) {
      const std::string name(k.str()), key = key_of(i, name);
      const TomlValue val = value(key, v);
      if (name == "name") {
        t.name = val.string();
        if (t.name.empty() || t.name.size() > 40 || has_control_character(t.name) ||
            t.name.find_first_of("\"\\") != std::string::npos)
          val.fail_got("must be 1 to 40 printable characters, without quotes or backslashes");
      } else if (name == "count") {
        one_of_group(count_key, key, v, "of count and fraction");
        t.count = static_cast<int>(val.integer(static_cast<std::int64_t>(limits::kGrainCount.lo),
                                               static_cast<std::int64_t>(limits::kGrainCount.hi)));
      } else if (name == "fraction") {
        one_of_group(count_key, key, v, "of count and fraction");
        t.fraction = val.number(0, 1, true);
      } else if (name == "shape") {
        one_of_group(shape_key, key, v, "of shape, sides and vertices");
        t.sides = sides_of_shape_name(val.one_of(regular_shape_names()));
      } else if (name == "sides") {
        one_of_group(shape_key, key, v, "of shape, sides and vertices");
        t.sides = static_cast<int>(val.integer(3, kMaxPolygonVertices));
      } else if (name == "vertices") {
        one_of_group(shape_key, key, v, "of shape, sides and vertices");
        const auto* list = v.as_array();
        if (!list) val.fail_got("must be an array of [x, y] pairs, in d");
        if (list->size() > static_cast<std::size_t>(kMaxPolygonVertices) || list->size() < 3)
          val.fail("must list 3 to " + std::to_string(kMaxPolygonVertices) + " vertices (Box2D's limit), got " +
                   std::to_string(list->size()));
        for (std::size_t j = 0; j < list->size(); ++j) {
          const toml::node& pn = *list->get(j);
          const std::string pk = key + "[" + std::to_string(j) + "]";
          const auto* pair = pn.as_array();
          if (!pair || pair->size() != 2) value(pk, pn).fail_got("must be a pair [x, y], in d");
          const double x = value(pk, *pair->get(0)).number(-kSize_d.hi, kSize_d.hi);
          const double y = value(pk, *pair->get(1)).number(-kSize_d.hi, kSize_d.hi);
          t.vertices.push_back({x, y});
        }
        const std::string problem = polygon_problem(t.vertices);
        if (!problem.empty()) val.fail(problem);
      } else if (name == "diameter_d") {
        one_of_group(size_key, key, v, "of diameter_d and circumradius_d");
        t.diameter_d = val.number(kSize_d.lo, kSize_d.hi, kSize_d.lo_open);
      } else if (name == "circumradius_d") {
        one_of_group(size_key, key, v, "of diameter_d and circumradius_d");
        t.circumradius_d = val.number(kSize_d.lo, kSize_d.hi, kSize_d.lo_open);
      } else if (name == "density_kgpm2") {
        t.density_kgpm2 = val.number(0, 1e4, true);
      } else if (name == "friction") {
        t.friction = val.number(0, 10);
      } else if (name == "restitution") {
        t.restitution = val.number(0, 1);
      } else if (name == "moment") {
        t.moment = val.number(-limits::kDipole.hi, limits::kDipole.hi);
      } else if (name == "propulsion") {
        const std::string p = val.one_of({"on", "forward", "backward", "off"});
        t.propulsion = p == "backward" ? Propulsion::Backward : p == "off" ? Propulsion::Off : Propulsion::Forward;
      } else {
        toml_unknown_key(at(key, v), key,
                         "name, count, fraction, shape, sides, vertices, diameter_d, circumradius_d, density_kgpm2, "
                         "friction, restitution, moment, propulsion");
      }
    }
    if (t.vertices.empty() && t.diameter_d == 0 && t.circumradius_d == 0) t.diameter_d = 1;
    c.types.push_back(t);
    nodes.push_back(&item);
  }
}

std::vector<int> counts_from_fractions(const std::vector<double>& fractions, int n) {
  std::vector<int> counts(fractions.size());
  std::vector<std::pair<double, std::size_t>> remainders;
  int total = 0;
  for (std::size_t i = 0; i < fractions.size(); ++i) {
    const double exact = fractions[i] * n;
    counts[i] = static_cast<int>(std::floor(exact));
    total += counts[i];
    remainders.push_back({exact - counts[i], i});
  }
  std::stable_sort(remainders.begin(), remainders.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t k = 0; total < n && k < remainders.size(); ++k, ++total) ++counts[remainders[k].second];
  return counts;
}

void check_types(SceneConfig& c, const AtFn& at, const std::set<std::string>& present,
                 const std::vector<const toml::node*>& type_nodes, const toml::node* n_grains_node,
                 const toml::node* phi_node, const std::string& source) {
  // `n` is a [[types]] table: the message names the line of the key's value when it is given.
  auto fail_at = [&](const std::string& key, const toml::node& n, const std::string& what) {
    const toml::node& v = key.rfind("types[", 0) == 0 ? node_of(n, key.substr(key.find('.') + 1)) : n;
    TomlValue{at(key, v), key, v}.fail(what);
  };
  if (c.types.empty()) return;
  for (const char* k : {"scene.mixture", "scene.mix_ratio", "scene.dipole_ratio", "scene.dipole_type2",
                        "propulsion.reverse_type1", "propulsion.reverse_type2"})
    if (present.count(k))
      throw InputError(one_line(source + ": " + k + ": has no meaning beside [[types]] (each type sets its shape, "
                                "count, moment and propulsion)"));
  const int nt = static_cast<int>(c.types.size());
  for (int i = 0; i < nt; ++i) {
    TypeSpec& t = c.types[static_cast<std::size_t>(i)];
    if (std::isnan(t.friction)) t.friction = c.grain_friction;
    if (std::isnan(t.restitution)) t.restitution = c.grain_restitution;
    const Shape s = shape_of(t);
    const toml::node& node = *type_nodes[static_cast<std::size_t>(i)];
    const std::string size_key = key_of(i, t.circumradius_d > 0                       ? "circumradius_d"
                                           : !t.vertices.empty() && t.diameter_d == 0 ? "vertices"
                                                                                      : "diameter_d");
    if (s.is_polygon() && s.inradius_d() < kMinPolygonInradius_d) {
      std::ostringstream os;
      os << "the polygon's inradius " << short_number_text(s.inradius_d()) << " d is below "
         << kMinPolygonInradius_d << " d (twice Box2D's 0.01 d skin)";
      fail_at(size_key, node, os.str());
    }
    if (s.is_polygon() && !s.is_regular() && c.polygon_skin == PolygonSkin::Shrunk) {
      const auto inset = geometry::inset_vertices(s, 0.01);
      const std::string problem = polygon_problem(std::span(inset.data(), static_cast<std::size_t>(s.sides())));
      if (!problem.empty())
        fail_at(key_of(i, "vertices"), node, "too sharp a corner for physics.polygon_skin = \"shrunk\" (its outline "
                                             "moved 0.01 d inward " + problem + ")");
    }
    if (s.circumradius_d() + 0.05 >= c.arena().inradius_d())
      fail_at(size_key, node,
              "a grain of circumradius " + short_number_text(s.circumradius_d()) +
                  " d does not fit in the arena (inradius " + short_number_text(c.arena().inradius_d()) + " d)");
  }
  const bool listed = !c.grains.empty();
  int with_count = 0, with_fraction = 0;
  for (const TypeSpec& t : c.types) with_count += t.count > 0, with_fraction += t.fraction > 0;
  for (int i = 0; i < nt; ++i) {
    const TypeSpec& t = c.types[static_cast<std::size_t>(i)];
    const toml::node& node = *type_nodes[static_cast<std::size_t>(i)];
    if (listed && (t.count > 0 || t.fraction > 0))
      fail_at(key_of(i, t.count > 0 ? "count" : "fraction"), node, "the [[grains]] listed set the counts (leave it out)");
    if (!listed && t.count == 0 && t.fraction == 0) fail_at(key_of(i, "count"), node, "missing (give count or fraction)");
    if (with_count > 0 && with_fraction > 0 && t.fraction > 0)
      fail_at(key_of(i, "fraction"), node, "mixes fractions with counts (give every type a count, or every type a fraction)");
  }
  if (listed) {
    for (std::size_t g = 0; g < c.grains.size(); ++g)
      if (c.grains[g].type > nt)
        throw InputError(source + ": grains[" + std::to_string(g) + "].type: must be >= 1 and <= " + std::to_string(nt) +
                         " (the [[types]] listed) (got " + std::to_string(c.grains[g].type) + ")");
    return;
  }
  auto area_of = [&](int i) { return shape_of(c.types[static_cast<std::size_t>(i)]).area_d2(); };
  if (with_count > 0) {
    long long n = 0;
    for (const TypeSpec& t : c.types) n += t.count;
    if (phi_node)
      fail_at("scene.packing_fraction", *phi_node, "conflicts with the counts of [[types]] (give fractions instead)");
    if (n > limits::kGrainCount.hi)
      throw InputError(source + ": types: the counts add up to " + std::to_string(n) + " grains; at most " +
                       std::to_string(static_cast<int>(limits::kGrainCount.hi)));
    if (n_grains_node && c.n_grains != n)
      fail_at("scene.n_grains", *n_grains_node, std::to_string(c.n_grains) + " contradicts the " + std::to_string(n) +
                                                    " grains the [[types]] count (leave scene.n_grains out)");
    c.n_grains = static_cast<int>(n);
  } else {
    double sum = 0, mean_area = 0;
    for (int i = 0; i < nt; ++i) {
      sum += c.types[static_cast<std::size_t>(i)].fraction;
      mean_area += c.types[static_cast<std::size_t>(i)].fraction * area_of(i);
    }
    if (std::abs(sum - 1) > 1e-9)
      throw InputError(source + ": types: the fractions add up to " + shortest_number_text(sum) + ", not 1");
    if (phi_node) {
      const double n = std::round(c.target_packing_fraction * c.arena().area_d2() / mean_area);
      if (n < limits::kGrainCount.lo || n > limits::kGrainCount.hi)
        fail_at("scene.packing_fraction", *phi_node,
                "gives N = " + short_number_text(n) + " grains; N must be >= 1 and <= 5000");
      c.n_grains = static_cast<int>(n);
    }
    const auto counts = counts_from_fractions([&] {
      std::vector<double> f;
      for (const TypeSpec& t : c.types) f.push_back(t.fraction);
      return f;
    }(), c.n_grains);
    for (int i = 0; i < nt; ++i)
      if (counts[static_cast<std::size_t>(i)] == 0)
        fail_at(key_of(i, "fraction"), *type_nodes[static_cast<std::size_t>(i)],
                "gives no grain of N = " + std::to_string(c.n_grains));
  }
  // Random sequential placement jams near 0.55 for disks; beyond 0.9 no placement can work.
  const double phi = c.packing_fraction();
  if (phi > kMaxPackingFraction) {
    std::ostringstream os;
    os << source << ": types: the grains cover " << short_number_text(phi) << " of the arena (sum N_i a_i / A); at most "
       << kMaxPackingFraction << " can fit";
    throw InputError(os.str());
  }
}

std::string types_toml(const SceneConfig& c) {
  std::ostringstream os;
  const bool listed = !c.grains.empty();
  for (const TypeSpec& t : c.types) {
    os << "\n[[types]]\nname = \"" << t.name << "\"\n";
    if (!listed) {
      if (t.fraction > 0) os << "fraction = " << toml_float_text(t.fraction) << "\n";
      else os << "count = " << t.count << "\n";
    }
    if (!t.vertices.empty()) {
      os << "vertices = [";
      for (std::size_t j = 0; j < t.vertices.size(); ++j)
        os << (j ? ", " : "") << "[" << toml_float_text(t.vertices[j].x) << ", " << toml_float_text(t.vertices[j].y)
           << "]";
      os << "]\n";
    } else if (t.sides == 0) {
      os << "shape = \"disk\"\n";
    } else {
      os << "sides = " << t.sides << "\n";
    }
    if (t.diameter_d > 0) os << "diameter_d = " << toml_float_text(t.diameter_d) << "\n";
    if (t.circumradius_d > 0) os << "circumradius_d = " << toml_float_text(t.circumradius_d) << "\n";
    os << "density_kgpm2 = " << toml_float_text(t.density_kgpm2) << "\nfriction = " << toml_float_text(t.friction)
       << "\nrestitution = " << toml_float_text(t.restitution) << "\nmoment = " << toml_float_text(t.moment)
       << "\npropulsion = \"" << propulsion_name(t.propulsion) << "\"\n";
  }
  return os.str();
}

}  // namespace grain_types
}  // namespace mg
