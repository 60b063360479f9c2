#pragma once
// The unit system of the whole program (docs/model.md "The facts"): SI with the grain diameter
// d = 1 m, so lengths "in units of d" and "in metres" are the same numbers.

#include <cmath>
#include <numbers>

namespace mg::units {
inline constexpr double kPi = std::numbers::pi;
inline constexpr double kD_m = 1.0;                   // grain diameter d
inline constexpr double kG_mps2 = 9.81;               // gravity g
inline constexpr double kArealDensity_kgpm2 = 1.0;    // grain mass per area
inline constexpr double kGrainArea_m2 = kPi / 4.0;    // disk of diameter d; triangles equal it
inline constexpr double kGrainMass_kg = kArealDensity_kgpm2 * kGrainArea_m2;
inline constexpr double kWeight_N = kGrainMass_kg * kG_mps2;  // F_w = m g
// Time unit sqrt(d/g) in seconds.
inline const double kTimeUnit_s = std::sqrt(kD_m / kG_mps2);
}  // namespace mg::units
