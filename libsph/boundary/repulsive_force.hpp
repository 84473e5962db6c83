#pragma once
// Repulsive boundary force of eq. (6) (Monaghan 1994 form with exponents 4 and 2):
//   f = D [ (r0/r)^4 - (r0/r)^2 ] n / r   for r < r0, zero beyond,
// a force per unit mass on the fluid particle, along n (from the boundary to the particle).
#include <algorithm>

namespace sph {

struct RepulsiveForce {
  double D, r0;
  // Magnitude of f at distance r: >= 0 for r < r0, 0 beyond. Distances below 0.1 r0 (a
  // particle pressed through the wall) are clamped so the force stays finite.
  double magnitude(double r) const {
    if (r >= r0) return 0.0;
    r = std::max(r, 0.1 * r0);
    const double q2 = (r0 / r) * (r0 / r);
    return D * (q2 * q2 - q2) / r;
  }
};

}  // namespace sph
