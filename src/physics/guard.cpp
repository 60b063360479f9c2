#include "physics/guard.hpp"

#include <cmath>
#include <sstream>

namespace mg::physics {

std::string guard_message(const State& next, std::int64_t step) {
  const double R_d = next.arena.circumradius_d;
  for (std::size_t i = 0; i < next.grains.size(); ++i) {
    const Grain& g = next.grains[i];
    const bool finite = std::isfinite(g.x_d) && std::isfinite(g.y_d) && std::isfinite(g.angle_rad) &&
                        std::isfinite(g.vx_dps) && std::isfinite(g.vy_dps) && std::isfinite(g.omega_radps);
    if (finite && g.x_d * g.x_d + g.y_d * g.y_d <= R_d * R_d) continue;
    std::ostringstream os;
    os << "step " << step << ": grain " << i << (finite ? " left the arena" : " has a NaN or Inf") << " at ("
       << g.x_d << ", " << g.y_d << ")";
    return os.str();
  }
  return {};
}

}  // namespace mg::physics
