#pragma once
// The magnetic force between two vertical point dipoles in the plane (docs/model.md "The facts"):
//   F on a from b = k mu_a mu_b (r_a - r_b) / |r_a - r_b|^5,  r in d,  k = 1.62 F_w (newtons),
// with signed dipoles mu (type 1 positive, type 2 negative): like signs repel, unlike attract.
// This evaluator is the only place the law is written; every loop in magnetic.cpp calls it.

#include <cmath>

namespace mg::physics {

// Adds the force on a from b to (fx, fy). dx, dy = r_a - r_b in d; kmm = k mu_a mu_b in N.
template <class T>
inline void add_dipole_force(T dx, T dy, T kmm, T& fx, T& fy) {
  const T r2 = dx * dx + dy * dy;
  const T inv_r5 = T(1) / (r2 * r2 * std::sqrt(r2));
  const T f = kmm * inv_r5;
  fx += f * dx;
  fy += f * dy;
}

}  // namespace mg::physics
