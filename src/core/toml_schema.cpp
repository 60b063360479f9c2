#include "core/toml_schema.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/toml_file.hpp"

namespace mg {

void toml_fail(const std::string& at, std::string_view key, const std::string& what) {
  throw InputError(one_line(at + ": " + std::string(key) + ": " + what));
}

void toml_unknown_key(const std::string& at, std::string_view key, const std::string& allowed,
                      const std::string& section) {
  toml_fail(at, key, "unknown key (allowed" + (section.empty() ? "" : " in [" + section + "]") + ": " + allowed + ")");
}

void toml_unknown_section(const std::string& at, std::string_view name, const std::string& allowed) {
  toml_fail(at, name, "unknown section (allowed: " + allowed + ")");
}

std::string range_text(double lo, double hi, bool lo_open) {
  std::ostringstream os;
  os << "must be " << (lo_open ? "> " : ">= ") << lo << " and <= " << hi;
  return os.str();
}

void TomlValue::fail(const std::string& what) const { toml_fail(at, key, what); }

void TomlValue::fail_got(const std::string& what) const {
  // A [section] would be shown as its lines; an inline table as written ({ a = 1 }).
  const bool section = node.is_table() && !node.as_table()->is_inline();
  fail(what + " (got " + (section ? std::string("a table") : toml_value_text(node)) + ")");
}

double TomlValue::number() const {
  if (auto v = node.value_exact<double>()) return *v;
  if (auto v = node.value_exact<std::int64_t>()) return static_cast<double>(*v);
  fail_got("must be a number");
}

double TomlValue::number(double lo, double hi, bool lo_open) const {
  const double v = number();
  if (!std::isfinite(v) || !(lo_open ? v > lo : v >= lo) || !(v <= hi)) {
    std::ostringstream os;
    os << range_text(lo, hi, lo_open) << " (got " << v << ")";
    fail(os.str());
  }
  return v;
}

std::int64_t TomlValue::integer() const {
  if (auto v = node.value_exact<std::int64_t>()) return *v;
  fail_got("must be an integer");
}

std::int64_t TomlValue::integer(std::int64_t lo, std::int64_t hi) const {
  const std::int64_t v = integer();
  if (v < lo || v > hi)
    fail("must be >= " + std::to_string(lo) + " and <= " + std::to_string(hi) + " (got " + std::to_string(v) + ")");
  return v;
}

bool TomlValue::boolean() const {
  if (auto v = node.value_exact<bool>()) return *v;
  fail_got("must be true or false");
}

std::string TomlValue::string() const {
  if (auto v = node.value_exact<std::string>()) return *v;
  fail_got("must be a string");
}

std::string TomlValue::one_of(const std::vector<std::string>& allowed) const {
  if (auto v = node.value_exact<std::string>())
    for (const std::string& a : allowed)
      if (*v == a) return a;
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
  fail_got("must be one of " + list);
}

}  // namespace mg
