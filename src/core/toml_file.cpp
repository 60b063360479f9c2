#include "core/toml_file.hpp"

#include <sstream>

#include "core/error.hpp"
#include "core/text_file.hpp"

namespace mg {

toml::table parse_toml(std::string_view text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(one_line(source + ":" + std::to_string(e.source().begin.line) + ": " +
                              excerpt(e.description(), 200)));
  }
}

toml::table load_toml_file(const std::filesystem::path& path, std::string_view what) {
  return parse_toml(read_text_file(path, what, kMaxTomlBytes), path.string());
}

std::string toml_at(const std::string& source, const toml::node& n) {
  const auto line = n.source().begin.line;
  return line > 0 ? source + ":" + std::to_string(line) : source;
}

std::string toml_value_text(const toml::node& n) {
  if (auto s = n.value_exact<std::string>()) return "\"" + excerpt(*s) + "\"";
  std::ostringstream os;
  n.visit([&](auto&& v) { os << v; });
  return excerpt(os.str());
}

std::string toml_quoted(std::string_view s) {
  std::ostringstream os;
  os << toml::value<std::string>(std::string(s));
  return os.str();
}

}  // namespace mg
