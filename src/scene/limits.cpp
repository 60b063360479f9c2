#include "scene/limits.hpp"

#include <cmath>
#include <sstream>

namespace mg::limits {

bool within(double v, const Bound& b) {
  if (!std::isfinite(v) || !std::isfinite(static_cast<float>(v))) return false;
  return (b.lo_open ? v > b.lo : v >= b.lo) && v <= b.hi;
}

std::string must_be(const Bound& b) {
  std::ostringstream os;
  os << "must be " << (b.lo_open ? "> " : ">= ") << b.lo << " and <= " << b.hi;
  return os.str();
}

}  // namespace mg::limits
