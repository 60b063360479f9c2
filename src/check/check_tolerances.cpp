#include "check/check_tolerances.hpp"

#include <functional>
#include <vector>

#include "core/text_file.hpp"
#include "core/toml_file.hpp"
#include "core/toml_schema.hpp"

namespace mg::check {
namespace {

TomlValue value(const std::string& source, const toml::node& n, std::string_view key) {
  return {toml_at(source, n), std::string(key), n};
}

double read_number(const std::string& source, const toml::node& n, std::string_view key, double lo,
                   double hi) {
  return value(source, n, key).number(lo, hi);
}

int read_int(const std::string& source, const toml::node& n, std::string_view key, int lo, int hi) {
  return static_cast<int>(value(source, n, key).integer(lo, hi));
}

bool read_bool(const std::string& source, const toml::node& n, std::string_view key) {
  return value(source, n, key).boolean();
}

struct Key {
  std::string_view name;
  std::function<void(Tolerances&, const std::string&, const toml::node&)> read;
};

const std::vector<Key>& keys() {
  static const std::vector<Key> k = {
      {"image_size_px", [](Tolerances& t, const std::string& s, const toml::node& n) {
         t.image_size_px = read_int(s, n, "image_size_px", 64, 4096); }},
      {"yiq_threshold", [](Tolerances& t, const std::string& s, const toml::node& n) {
         t.yiq_threshold = read_number(s, n, "yiq_threshold", 0, 1); }},
      {"max_diff_fraction", [](Tolerances& t, const std::string& s, const toml::node& n) {
         t.max_diff_fraction = read_number(s, n, "max_diff_fraction", 0, 1); }},
      {"max_diff_grain_fraction", [](Tolerances& t, const std::string& s, const toml::node& n) {
         t.max_diff_grain_fraction = read_number(s, n, "max_diff_grain_fraction", 0, 1e6); }},
      {"include_antialiasing", [](Tolerances& t, const std::string& s, const toml::node& n) {
         t.include_antialiasing = read_bool(s, n, "include_antialiasing"); }},
      {"k1_abs", [](Tolerances& t, const std::string& s, const toml::node& n) {
         t.k1_abs = read_number(s, n, "k1_abs", 0, 1e6); }},
      {"k2_abs", [](Tolerances& t, const std::string& s, const toml::node& n) {
         t.k2_abs = read_number(s, n, "k2_abs", 0, 1e6); }},
      {"cluster_count_abs", [](Tolerances& t, const std::string& s, const toml::node& n) {
         t.cluster_count_abs = read_int(s, n, "cluster_count_abs", 0, 1000000); }},
      {"largest_cluster_abs", [](Tolerances& t, const std::string& s, const toml::node& n) {
         t.largest_cluster_abs = read_int(s, n, "largest_cluster_abs", 0, 1000000); }},
      {"shape_count_abs", [](Tolerances& t, const std::string& s, const toml::node& n) {
         t.shape_count_abs = read_int(s, n, "shape_count_abs", 0, 1000000); }},
  };
  return k;
}

std::string known_keys() {
  std::string s;
  for (const Key& k : keys()) s += (s.empty() ? "" : ", ") + std::string(k.name);
  return s;
}

}  // namespace

Tolerances parse_tolerances(std::string_view text, const std::string& source) {
  const toml::table table = parse_toml(text, source);
  Tolerances t;
  for (const auto& [name, node] : table) {
    const Key* key = nullptr;
    for (const Key& k : keys())
      if (k.name == name.str()) key = &k;
    if (!key) toml_unknown_key(toml_at(source, node), name.str(), known_keys());
    key->read(t, source, node);
  }
  return t;
}

Tolerances load_tolerances(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / kToleranceFileName;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return {};
  return parse_tolerances(read_text_file(path, "tolerance file", kMaxTomlBytes), path.string());
}

}  // namespace mg::check
