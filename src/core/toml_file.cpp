#include "core/toml_file.hpp"

#include <sstream>

#include "core/error.hpp"
#include "core/text_file.hpp"

namespace mg {

namespace {

// Refuses a key or table header of more than kMaxTomlKeyParts dotted parts before toml++
// sees it: toml++ recurses once per part, and 60000 parts (120 kB) overflow the stack. Dots
// are counted outside strings and comments, between the characters that end a key or a
// value (a newline, = , [ ] { }); a number has at most one.
void refuse_deep_keys(std::string_view text, const std::string& source) {
  int line = 1, dots = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"' || c == '\'') {  // a string, basic or literal, one-line or multi-line
      const bool multi = text.substr(i, 3) == std::string(3, c);
      const std::string_view close = text.substr(i, multi ? 3 : 1);
      std::size_t j = i + close.size();
      while (j < text.size() && text.substr(j, close.size()) != close) {
        if (text[j] == '\n') ++line;
        j += c == '"' && text[j] == '\\' && j + 1 < text.size() && text[j + 1] != '\n' ? 2 : 1;  // an escape
      }
      i = j + close.size() - 1;
      continue;
    }
    if (c == '#') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
      continue;
    }
    if (c == '.' && ++dots >= kMaxTomlKeyParts)
      throw InputError(one_line(source + ":" + std::to_string(line) + ": a key of more than " +
                                std::to_string(kMaxTomlKeyParts) + " dotted parts (nested too deep to read)"));
    if (c == '\n') ++line;
    if (c == '\n' || c == '=' || c == ',' || c == '[' || c == ']' || c == '{' || c == '}') dots = 0;
  }
}

}  // namespace

toml::table parse_toml(std::string_view text, const std::string& source) {
  refuse_deep_keys(text, source);
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(one_line(source + ":" + std::to_string(e.source().begin.line) + ": " +
                              excerpt(e.description(), 200)));
  }
}

std::optional<toml::table> try_parse_toml(std::string_view text) {
  try {
    return parse_toml(text, "");
  } catch (const InputError&) {
    return std::nullopt;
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
