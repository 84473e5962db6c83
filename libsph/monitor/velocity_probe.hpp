#pragma once
// Velocity probe: the fluid velocity at a point, kernel-interpolated with Shepard
// normalisation, v(r) = sum_j V_j v_j W(|r - r_j|) / sum_j V_j W(|r - r_j|) with V_j = m_j / rho_j,
// over the fluid particles within the kernel support 2h. Shepard normalisation makes the
// interpolant exact for a constant field everywhere and, on a symmetric lattice, for a linear
// one; it is NaN where no fluid particle is within 2h (the probe is dry).
// A brute-force loop over the fluid particles: meant to run at a sample interval, not every step.
#include <cmath>
#include <limits>

#include "core/particles.hpp"
#include "core/vec.hpp"

namespace sph {

template <int D, class Kernel>
Vec<D> probe_velocity(const Particles<D>& P, const Kernel& W, double h, const Vec<D>& r) {
  const double R2 = 4.0 * h * h;
  double sw = 0;
  Vec<D> sv = Vec<D>::Zero();
  for (std::size_t j = 0; j < P.size(); ++j) {
    if (P.kind[j] != static_cast<std::uint8_t>(Kind::Fluid)) continue;
    double r2 = 0;
    for (int d = 0; d < D; ++d) r2 += (P.x[d][j] - r[d]) * (P.x[d][j] - r[d]);
    if (r2 >= R2) continue;
    const double w = P.m[j] / P.rho[j] * W.W(std::sqrt(r2));
    sw += w;
    for (int d = 0; d < D; ++d) sv[d] += w * P.v[d][j];
  }
  if (!(sw > 0)) return Vec<D>::Constant(std::numeric_limits<double>::quiet_NaN());
  return sv / sw;
}

}  // namespace sph
