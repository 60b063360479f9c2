#pragma once
// The content hash of the project's files: 64-bit FNV-1a (not cryptographic; it tells a
// changed or truncated file from the one written, and one resolved config from another).

#include <string>
#include <string_view>

namespace mg {

// 64-bit FNV-1a of `text`, as 16 lower-case hex digits.
std::string fnv1a_hex(std::string_view text);
// Whether `s` is a hash as fnv1a_hex writes it: 16 lowercase hexadecimal digits.
bool is_fnv1a_hex(std::string_view s);

}  // namespace mg
