#pragma once
// The content hash of the project's files: 64-bit FNV-1a (not cryptographic; it tells a
// changed or truncated file from the one written, and one resolved config from another).

#include <cstdint>
#include <string>
#include <string_view>

namespace mg {

// 64-bit FNV-1a of `text`, as 16 lower-case hex digits.
std::string fnv1a_hex(std::string_view text);

// The same hash over text given in pieces (a file streamed as it is written): hex() after
// update(a), update(b) is fnv1a_hex(a + b).
class Fnv1a {
 public:
  void update(std::string_view text);
  std::string hex() const;

 private:
  std::uint64_t h_ = 14695981039346656037ull;
};
// Whether `s` is a hash as fnv1a_hex writes it: 16 lowercase hexadecimal digits.
bool is_fnv1a_hex(std::string_view s);

}  // namespace mg
