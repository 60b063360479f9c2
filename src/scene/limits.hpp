#pragma once
// The bounds shared by the config keys and the XYZ state fields that mirror them, in one
// table: a state file is trusted exactly as far as the config it could have come from.
// Every bound keeps a value finite as a float, which is what Box2D receives (a double of
// 1e39 is finite, its float is not, and Box2D aborts on it).

#include <cstdint>
#include <string>

namespace mg::limits {

struct Bound {
  double lo, hi;
  bool lo_open = false;  // lo itself excluded
};

inline constexpr Bound kGrainCount{1, 5000};          // scene.n_grains, [[grains]], an XYZ count
inline constexpr Bound kArenaSides{3, 1000};          // scene.arena_sides, arena_sides=
inline constexpr Bound kArenaDiameter_d{2, 1000};     // scene.arena_diameter_d
inline constexpr Bound kArenaCircumradius_d{1, 500};  // arena_circumradius_d= (half the diameter)
inline constexpr Bound kPosition_d{-1000, 1000};      // grains.x_d, y_d, XYZ pos (2 arena diameters)
inline constexpr Bound kAngle_rad{-1e6, 1e6};         // grains.angle_rad, XYZ angle (a run's turns add up)
inline constexpr Bound kVelocity_dps{-1e6, 1e6};      // grains.vx_dps, vy_dps, XYZ velo
inline constexpr Bound kAngularVelocity_radps{-1e6, 1e6};  // grains.omega_radps, XYZ omega
inline constexpr Bound kGrainRadius_d{0, 100, true};  // XYZ radius (circumradius; types[i].circumradius_d)
inline constexpr Bound kDipole{0, 100};               // scene.dipole_ratio, dipole_type2, XYZ |mu|
inline constexpr Bound kTime_s{0, 1e7};               // stop.t_max_s, min_time_s, XYZ Time=
inline constexpr Bound kTimeStep_s{1e-6, 0.01};       // physics.dt_s: below 1e-6 s a run takes forever
inline constexpr Bound kStep{0, 1e13};                // XYZ step= (t_max / dt at the bounds)

// Finite (as a double and as a float) and within b.
bool within(double v, const Bound& b);
// "must be >= lo and <= hi" (or "> lo"): core's range_text, the wording of every reader.
std::string must_be(const Bound& b);

}  // namespace mg::limits
