#include "core/fnv_hash.hpp"

#include <cstdint>
#include <cstdio>

namespace mg {

void Fnv1a::update(std::string_view text) {
  for (unsigned char c : text) {
    h_ ^= c;
    h_ *= 1099511628211ull;
  }
}

std::string Fnv1a::hex() const {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
  return buf;
}

std::string fnv1a_hex(std::string_view text) {
  Fnv1a h;
  h.update(text);
  return h.hex();
}

bool is_fnv1a_hex(std::string_view s) {
  return s.size() == 16 && s.find_first_not_of("0123456789abcdef") == std::string_view::npos;
}

}  // namespace mg
