#include "check/check_figures.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "core/text_file.hpp"

namespace mg::check {
namespace {

using nlohmann::json;

constexpr analysis::ShapeClass kShapes[5] = {analysis::ShapeClass::Monomer, analysis::ShapeClass::Dimer,
                                             analysis::ShapeClass::Globular, analysis::ShapeClass::Linear,
                                             analysis::ShapeClass::Branched};

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

[[noreturn]] void bad(const std::string& source, const std::string& key, const std::string& what) {
  throw InputError(source + ": " + key + ": " + what);
}

void no_unknown_keys(const json& obj, const std::set<std::string>& known, const std::string& source,
                     const std::string& prefix) {
  for (auto it = obj.begin(); it != obj.end(); ++it)
    if (!known.count(it.key())) bad(source, prefix + it.key(), "unknown key in a golden figures file");
}

const json& member(const json& obj, const std::string& key, const std::string& source, const std::string& prefix) {
  const auto it = obj.find(key);
  if (it == obj.end()) bad(source, prefix + key, "missing");
  return *it;
}

double number(const json& obj, const std::string& key, const std::string& source, const std::string& prefix = "") {
  const json& v = member(obj, key, source, prefix);
  if (!v.is_number()) bad(source, prefix + key, "expected a number, got " + v.dump());
  return v.get<double>();
}

std::int64_t integer(const json& obj, const std::string& key, const std::string& source,
                     const std::string& prefix = "") {
  const json& v = member(obj, key, source, prefix);
  if (!v.is_number_integer() || v.get<std::int64_t>() < 0)
    bad(source, prefix + key, "expected a non-negative integer, got " + v.dump());
  return v.get<std::int64_t>();
}

FigureRow real_row(const std::string& name, double actual, double golden, double tol) {
  FigureRow r{name, fmt(golden), fmt(actual), "+-" + fmt(tol)};
  r.ok = std::abs(actual - golden) <= tol;
  return r;
}

FigureRow int_row(const std::string& name, long actual, long golden, int tol) {
  FigureRow r{name, std::to_string(golden), std::to_string(actual), "+-" + std::to_string(tol)};
  r.ok = std::labs(actual - golden) <= tol;
  return r;
}

}  // namespace

Figures figures_of(const analysis::Analysis& a, const State& final_state) {
  Figures f;
  f.k1 = a.mean_degree_type1;
  f.k2 = a.mean_degree_type2;
  f.cluster_count = a.cluster_count;
  f.largest_cluster = a.largest_cluster;
  std::copy(std::begin(a.shape_counts), std::end(a.shape_counts), f.shape_counts);
  f.steps = final_state.step;
  f.time_s = final_state.time_s;
  return f;
}

std::string golden_json_text(const Figures& f) {
  json shapes = json::object();
  for (int i = 0; i < 5; ++i) shapes[analysis::shape_class_name(kShapes[i])] = f.shape_counts[i];
  const json j = {{"k1", f.k1},
                  {"k2", f.k2},
                  {"cluster_count", f.cluster_count},
                  {"largest_cluster", f.largest_cluster},
                  {"shape_counts", shapes},
                  {"steps", f.steps},
                  {"time_s", f.time_s}};
  return j.dump(2) + "\n";
}

Figures parse_golden_json(std::string_view text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(source + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  if (!j.is_object()) throw InputError(source + ": expected a JSON object of golden figures");
  no_unknown_keys(j, {"k1", "k2", "cluster_count", "largest_cluster", "shape_counts", "steps", "time_s"},
                  source, "");
  Figures f;
  f.k1 = number(j, "k1", source);
  f.k2 = number(j, "k2", source);
  f.cluster_count = static_cast<int>(integer(j, "cluster_count", source));
  f.largest_cluster = static_cast<int>(integer(j, "largest_cluster", source));
  const json& shapes = member(j, "shape_counts", source, "");
  if (!shapes.is_object()) bad(source, "shape_counts", "expected an object of counts per shape class");
  std::set<std::string> names;
  for (auto s : kShapes) names.insert(analysis::shape_class_name(s));
  no_unknown_keys(shapes, names, source, "shape_counts.");
  for (int i = 0; i < 5; ++i)
    f.shape_counts[i] =
        static_cast<int>(integer(shapes, analysis::shape_class_name(kShapes[i]), source, "shape_counts."));
  f.steps = integer(j, "steps", source);
  f.time_s = number(j, "time_s", source);
  return f;
}

Figures read_golden_json(const std::filesystem::path& path) {
  return parse_golden_json(read_text_file(path, "golden figures file", kMaxRunRecordBytes), path.string());
}

std::vector<FigureRow> compare_figures(const Figures& a, const Figures& g, const Tolerances& t) {
  std::vector<FigureRow> rows;
  rows.push_back(real_row("<k_1>", a.k1, g.k1, t.k1_abs));
  rows.push_back(real_row("<k_2>", a.k2, g.k2, t.k2_abs));
  // Every connected component, monomers included (panels and movies count clusters of two or
  // more and monomers apart, and say so).
  rows.push_back(int_row("clusters incl. monomers", a.cluster_count, g.cluster_count, t.cluster_count_abs));
  rows.push_back(int_row("largest cluster", a.largest_cluster, g.largest_cluster, t.largest_cluster_abs));
  for (int i = 0; i < 5; ++i)
    rows.push_back(int_row("shape: " + analysis::shape_class_name(kShapes[i]), a.shape_counts[i],
                           g.shape_counts[i], t.shape_count_abs));
  rows.push_back({"steps", std::to_string(g.steps), std::to_string(a.steps), "not compared", false, true});
  rows.push_back({"time (s)", fmt(g.time_s), fmt(a.time_s), "not compared", false, true});
  return rows;
}

bool figures_agree(const std::vector<FigureRow>& rows) {
  return std::all_of(rows.begin(), rows.end(), [](const FigureRow& r) { return r.ok; });
}

std::string figures_table(const std::vector<FigureRow>& rows) {
  std::size_t w[4] = {6, 6, 6, 9};
  for (const FigureRow& r : rows) {
    w[0] = std::max(w[0], r.name.size());
    w[1] = std::max(w[1], r.golden.size());
    w[2] = std::max(w[2], r.actual.size());
    w[3] = std::max(w[3], r.tolerance.size());
  }
  std::ostringstream os;
  auto cell = [&](const std::string& s, std::size_t width) { os << s << std::string(width - s.size() + 2, ' '); };
  cell("figure", w[0]), cell("golden", w[1]), cell("actual", w[2]), cell("tolerance", w[3]);
  os << "verdict\n";
  for (const FigureRow& r : rows) {
    cell(r.name, w[0]), cell(r.golden, w[1]), cell(r.actual, w[2]), cell(r.tolerance, w[3]);
    os << (!r.compared ? "-" : r.ok ? "ok" : "DIFFERS") << "\n";
  }
  return os.str();
}

std::string failing_figures_line(const std::vector<FigureRow>& rows) {
  std::string s;
  for (const FigureRow& r : rows)
    if (!r.ok) s += (s.empty() ? "" : "; ") + r.name + " " + r.golden + " -> " + r.actual + " (" + r.tolerance + ")";
  return s;
}

}  // namespace mg::check
