#pragma once
// The stability limit of eq. (6): about its zero at r0 the force is a spring of stiffness
// -df/dr = 2 D / r0^2 per unit mass, so a particle held there oscillates at omega = sqrt(2 D) / r0
// and the leapfrog is stable for dt < 2 / omega = sqrt(2) r0 / sqrt(D).
#include <cmath>
#include <limits>

#include "boundary/repulsive_force.hpp"

namespace sph {

inline double repulsive_stable_dt(const RepulsiveForce& f) {
  if (!(f.D_rep > 0)) return std::numeric_limits<double>::infinity();
  return std::sqrt(2.0) * f.r0 / std::sqrt(f.D_rep);
}

}  // namespace sph
