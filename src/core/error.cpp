#include "core/error.hpp"

#include <cstdio>

namespace mg {

bool has_control_character(std::string_view s) {
  for (const char ch : s)
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) return true;
  return false;
}

namespace {

// The length of the well-formed UTF-8 character starting s[i] (1 to 4), or 0 when the bytes
// there are not one (a stray continuation byte, a truncated or overlong sequence).
std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto u = static_cast<unsigned char>(s[i]);
  const std::size_t n = u < 0x80 ? 1 : (u >> 5) == 6 ? 2 : (u >> 4) == 14 ? 3 : (u >> 3) == 30 ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return 0;
  if (n == 2 && u < 0xC2) return 0;  // overlong
  return n;
}

}  // namespace

std::string one_line(std::string_view s) {
  std::string out;
  auto quote_byte = [&out](unsigned char u) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02x", u);
    out += buf;
  };
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char ch = s[i];
    const auto u = static_cast<unsigned char>(ch);
    if (u >= 0x80) {  // binary input (a gzip file) is quoted as \xNN, never echoed raw
      if (const std::size_t n = utf8_length(s, i)) {
        out.append(s.substr(i, n));
        i += n - 1;
      } else {
        quote_byte(u);
      }
    } else if (ch == '\n') out += "\\n";
    else if (ch == '\r') out += "\\r";
    else if (ch == '\t') out += "\\t";
    else if (u < 0x20 || u == 0x7f) quote_byte(u);
    else out += ch;
  }
  // Cut only well above the limit, so that a cut line is not cut again.
  if (out.size() > kMaxMessageBytes + 100) out = excerpt(out, kMaxMessageBytes);
  return out;
}

std::string excerpt(std::string_view s, std::size_t max_bytes) {
  if (s.size() <= max_bytes) return std::string(s);
  std::size_t cut = max_bytes;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 character
  return std::string(s.substr(0, cut)) + "... (" + std::to_string(s.size()) + " bytes)";
}

}  // namespace mg
