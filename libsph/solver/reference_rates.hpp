#pragma once
// A plain reference for the rates of the solver: equations (1)-(3), (5), (6) and (8) evaluated
// pair by pair over all particles (O(n^2), scalar, no grid, no reordering, no precision
// shortcuts). Slow; it exists so that a test can check the optimised passes of simulation.hpp
// (sorted cells, distance filter, SIMD lanes, single-precision rates) against it.
#include <cmath>
#include <vector>

#include "boundary/analytic_wall.hpp"
#include "boundary/repulsive_force.hpp"
#include "core/particles.hpp"
#include "fluid/artificial_viscosity.hpp"
#include "solver/solver_params.hpp"

namespace sph {

template <int D>
struct ReferenceRates {
  std::vector<Vec<D>> acc, xsph;  // per particle (zero for boundary particles)
  std::vector<double> drho;
  std::vector<Vec<D>> tag_force;
};

// xsph_old: the XSPH corrections of the previous evaluation (used by eq. 3), per particle.
template <int D, class Kernel>
ReferenceRates<D> reference_rates(const Particles<D>& P, const std::vector<AnalyticWall<D>>& walls,
                                  const SolverParams<D>& prm, double alpha, std::size_t ntag,
                                  const std::vector<Vec<D>>& xsph_old) {
  const Kernel K(prm.h);
  const ArtificialViscosity visc{alpha, prm.c, prm.h};
  const RepulsiveForce rep{prm.D_rep, prm.r0};
  const std::size_t n = P.size();
  const double rho_h = prm.rho0 * prm.g / (prm.c * prm.c);
  auto fluid = [&](std::size_t i) { return P.kind[i] == static_cast<std::uint8_t>(Kind::Fluid); };
  ReferenceRates<D> out;
  out.acc.assign(n, Vec<D>::Zero());
  out.xsph.assign(n, Vec<D>::Zero());
  out.drho.assign(n, 0.0);
  out.tag_force.assign(ntag, Vec<D>::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    if (!fluid(i)) continue;
    Vec<D> g = Vec<D>::Zero();
    g[up_axis<D>()] = -prm.g;
    out.acc[i] = g;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const Vec<D> rij = P.pos(i) - P.pos(j);
      const double r = rij.norm();
      if (fluid(j)) {
        if (r >= 2.0 * prm.h) continue;
        const Vec<D> vij = P.vel(i) - P.vel(j);
        const Vec<D> gradW = K.dW_over_r(r) * rij;
        // eq. (2)
        out.xsph[i] -= prm.epsilon * P.m[j] / P.rho[i] * vij * K.W(r);
        // eq. (3) with the XSPH velocities of the last evaluation
        const Vec<D> vbij = (P.vel(i) + xsph_old[i]) - (P.vel(j) + xsph_old[j]);
        out.drho[i] += P.m[j] * vbij.dot(gradW);
        if (prm.delta > 0) {  // delta-SPH density diffusion
          const double psi = P.rho[j] - P.rho[i] - rho_h * rij[up_axis<D>()];
          out.drho[i] -= 2.0 * prm.delta * prm.h * prm.c * (P.m[j] / P.rho[j]) * psi * K.dW_over_r(r) * r * r /
                         (r * r + 0.01 * prm.h * prm.h);
        }
        // eq. (1) with eq. (5)
        const double Pi = visc.pi(vij.dot(rij), r * r, P.rho[i], P.rho[j]);
        out.acc[i] -= P.m[j] * (P.p[i] / (P.rho[i] * P.rho[i]) + P.p[j] / (P.rho[j] * P.rho[j]) + Pi) * gradW;
      } else if (r < prm.r0) {  // eq. (6), and its reaction, eq. (8)
        const Vec<D> f = rep.magnitude(r) / r * rij;
        out.acc[i] += f;
        if (P.tag[j] >= 0) out.tag_force[P.tag[j]] -= P.m[i] * f;
      }
    }
    for (const auto& w : walls) {
      if (!w.active) continue;
      Vec<D> nrm;
      const double dist = w.distance(P.pos(i), nrm);
      if (dist >= prm.r0) continue;
      const Vec<D> f = rep.magnitude(dist) * nrm;
      out.acc[i] += f;
      if (w.tag >= 0) out.tag_force[w.tag] -= P.m[i] * f;
    }
  }
  return out;
}

}  // namespace sph
