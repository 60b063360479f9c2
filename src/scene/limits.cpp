#include "scene/limits.hpp"

#include <cmath>

#include "core/toml_schema.hpp"

namespace mg::limits {

bool within(double v, const Bound& b) {
  if (!std::isfinite(v) || !std::isfinite(static_cast<float>(v))) return false;
  return (b.lo_open ? v > b.lo : v >= b.lo) && v <= b.hi;
}

std::string must_be(const Bound& b) { return range_text(b.lo, b.hi, b.lo_open); }

}  // namespace mg::limits
