#include "core/embedded.hpp"

#include <stdexcept>

namespace mg::embedded {
std::string_view file(const std::string& name) {
  auto it = files().find(name);
  if (it == files().end()) throw std::out_of_range("no embedded file named " + name);
  return it->second;
}
}  // namespace mg::embedded
