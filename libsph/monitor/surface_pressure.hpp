#pragma once
// Pressure gauge on a surface: the pressure at a point of a wall, kernel-interpolated with Shepard
// normalisation, P(r) = sum_j V_j P_j(r) W(|r - r_j|) / sum_j V_j W(|r - r_j|), V_j = m_j / rho_j,
// each particle's pressure taken to the point with the hydrostatic gradient,
// P_j(r) = P_j + rho_j g . (r - r_j) (the particles lie behind the surface, or in front of it),
// over the particles within 2h that carry the wall's pressure: the dummy wall particles
// (boundary/dummy_particles.hpp) that have fluid within 2h (their pressure is extrapolated from
// it; a deeper row without fluid near holds none), or, with the repulsive model (no wall
// pressure), the fluid itself. NaN where none is within 2h (dry).
// A brute-force loop: meant to run at a sample interval, not every step.
#include <cmath>
#include <limits>
#include <vector>

#include "core/particles.hpp"
#include "core/vec.hpp"

namespace sph {

template <int D, class Kernel>
double surface_pressure(const Particles<D>& P, const Kernel& W, double h, double g, const Vec<D>& r,
                        bool wall_particles) {
  const double R2 = 4.0 * h * h;
  double sw = 0, sp = 0;
  auto dist2 = [&](std::size_t a, const Vec<D>& b) {
    double r2 = 0;
    for (int d = 0; d < D; ++d) r2 += (P.x[d][a] - b[d]) * (P.x[d][a] - b[d]);
    return r2;
  };
  std::vector<std::size_t> fluid_near;  // the fluid within 4h of r: all that can be within 2h of a j
  for (std::size_t k = 0; k < P.size(); ++k)
    if (P.kind[k] == static_cast<std::uint8_t>(Kind::Fluid) && dist2(k, r) < 4.0 * R2) fluid_near.push_back(k);
  for (std::size_t j = 0; j < P.size(); ++j) {
    const bool fluid = P.kind[j] == static_cast<std::uint8_t>(Kind::Fluid);
    if (fluid == wall_particles) continue;
    const double r2 = dist2(j, r);
    if (r2 >= R2) continue;
    if (wall_particles) {
      bool wet = false;
      for (std::size_t k : fluid_near) wet = wet || dist2(k, P.pos(j)) < R2;
      if (!wet) continue;
    }
    const double w = P.m[j] / P.rho[j] * W.W(std::sqrt(r2));
    sw += w;
    sp += w * (P.p[j] - P.rho[j] * g * (r[up_axis<D>()] - P.x[up_axis<D>()][j]));
  }
  return sw > 0 ? sp / sw : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace sph
