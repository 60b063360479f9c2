#include "core/xml_text.hpp"

#include <cctype>

namespace mg {

std::string escape_xml(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default:
        // XML 1.0 has no way to write a control character but tab, LF and CR: U+FFFD instead.
        if ((static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f)
          out += "\xEF\xBF\xBD";
        else
          out += c;
    }
  }
  return out;
}

std::string percent_encode(std::string_view text) {
  static const char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if ((std::isalnum(u) && u < 0x80) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/') out += c;
    else out += {'%', kHex[u >> 4], kHex[u & 15]};
  }
  return out;
}

std::string url_of_path(std::string_view path) {
  const bool bare = !path.empty() && path[0] != '/' && path.substr(0, 3) != "../";
  return (bare ? "./" : "") + percent_encode(path);
}

}  // namespace mg
