#pragma once
// The rates of the fluid in the open regions (open_region.hpp), held after each pass: no XSPH
// correction, no acceleration, the velocity U (rising over a ramp from t = 0), and in an inflow
// no density rate, so that the buffer's particles move on their lattice at U whatever the fluid
// beside them does. The hold is a force: the work it does on the fluid (-m a.U per unit time,
// with a the acceleration the pass gave, and the kinetic energy of bringing a particle that
// enters to U) goes to the stability guard's budget as input, as a paddle's does.
#include <array>
#include <cstddef>
#include <vector>

#include "core/particles.hpp"
#include "open/open_region.hpp"

namespace sph {

// The region holding fluid particle i, or nullptr.
template <int D>
const OpenRegion<D>* holding_region(const std::vector<OpenRegion<D>>& regions, const Particles<D>& P, std::size_t i) {
  for (const auto& r : regions)
    if (r.contains(P.x, i)) return &r;
  return nullptr;
}

// Before t = 0 (the damping phase) a buffer holds only the flow's axis, at rest: it stands as the
// water's end while the water in it settles with the rest, its density free; it is then frozen
// as it settled (the lattice an inflow copies, with the pressure of the water beside it).

// After a pass that gave the XSPH correction and the density rate, at time t.
template <int D>
void hold_xsph_and_density(const std::vector<OpenRegion<D>>& regions, const Particles<D>& P, std::size_t nf,
                           std::array<std::vector<float>, D>& xsph, std::vector<float>& drho, double t) {
  for (std::size_t i = 0; i < nf; ++i)
    if (const OpenRegion<D>* r = holding_region(regions, P, i)) {
      if (t < 0) {
        xsph[r->axis][i] = 0.0f;
        continue;
      }
      for (int d = 0; d < D; ++d) xsph[d][i] = 0.0f;
      if (r->inflow()) drho[i] = 0.0f;
    }
}

// After a pass that gave the accelerations: the work the hold does over a step dt [J, J/m in 2D].
// prev_v, prev_rho: the Verlet scheme's step before (empty with the leapfrog), held with the rest.
// t: the time the velocity is held at (OpenRegion::velocity_at, rising over its ramp from t = 0).
template <int D>
double hold_motion(const std::vector<OpenRegion<D>>& regions, Particles<D>& P, std::size_t nf,
                   std::array<std::vector<float>, D>& acc, std::array<std::vector<float>, D>& prev_v,
                   std::vector<float>& prev_rho, double dt, double t) {
  double work = 0;
  for (std::size_t i = 0; i < nf; ++i) {
    const OpenRegion<D>* r = holding_region(regions, P, i);
    if (!r) continue;
    const Vec<D> u = r->velocity_at(t);
    double power = 0, v2 = 0, u2 = 0;
    for (int d = 0; d < D; ++d) {
      if (t < 0 && d != r->axis) continue;
      power -= acc[d][i] * u[d];
      v2 += P.v[d][i] * P.v[d][i];
      u2 += u[d] * u[d];
      acc[d][i] = 0.0f;
      P.v[d][i] = u[d];
      if (!prev_v[d].empty()) prev_v[d][i] = 0.0f;
    }
    if (t >= 0 && r->inflow() && !prev_rho.empty()) prev_rho[i] = 0.0f;
    work += P.m[i] * (power * dt + 0.5 * (u2 - v2));
  }
  return work;
}

}  // namespace sph
