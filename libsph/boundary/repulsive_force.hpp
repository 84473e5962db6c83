#pragma once
// Eq. (6), the repulsive boundary force (Monaghan 1994 form with exponents 4 and 2):
//   f = D [ (r0/r)^4 - (r0/r)^2 ] n / r   for r < r0, zero beyond,
// a force per unit mass on the fluid particle, along n (from the boundary to the particle); and
// its potential (f = -dphi/dr), which the energy budget of the stability guard counts.
#include <algorithm>

namespace sph {

struct RepulsiveForce {
  double D_rep, r0;  // D [m^2/s^2] and r0 [m] of eq. (6)
  // Magnitude of f at distance r: >= 0 for r < r0, 0 beyond. Distances below 0.1 r0 (a
  // particle pressed through the wall) are clamped so the force stays finite.
  double magnitude(double r) const {
    if (r >= r0) return 0.0;
    r = std::max(r, 0.1 * r0);
    const double q2 = (r0 / r) * (r0 / r);
    return D_rep * (q2 * q2 - q2) / r;
  }
  // phi(r) = D [((r0/r)^4 - 1)/4 - ((r0/r)^2 - 1)/2], 0 at r0, clamped as the force is.
  double potential(double r) const {
    if (r >= r0) return 0.0;
    const double q2 = (r0 / std::max(r, 0.1 * r0)) * (r0 / std::max(r, 0.1 * r0));
    return D_rep * (0.25 * (q2 * q2 - 1.0) - 0.5 * (q2 - 1.0));
  }
};

}  // namespace sph
