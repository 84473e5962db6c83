#pragma once
// A plain reference for the rates of the solver: the pair terms of the equation files (fluid/,
// boundary/) evaluated pair by pair over all particles (O(n^2), scalar, no grid, no reordering,
// double throughout). Slow; it exists so that a test can check the pair-loop engine and the
// passes of the solver (sorted cells, distance filter, SIMD lanes, single-precision rates)
// against the same equations.
#include <cmath>
#include <vector>

#include "boundary/analytic_wall.hpp"
#include "boundary/boundary_reaction.hpp"
#include "boundary/repulsive_force.hpp"
#include "boundary/repulsive_walls.hpp"
#include "core/particles.hpp"
#include "fluid/artificial_viscosity.hpp"
#include "fluid/continuity_equation.hpp"
#include "fluid/density_diffusion.hpp"
#include "fluid/momentum_equation.hpp"
#include "fluid/xsph_correction.hpp"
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
  const XsphCorrection xsph{prm.epsilon};
  const DeltaSphDiffusion diffusion(prm.delta, prm.h, prm.c, prm.rho0, prm.g);
  const RepulsiveForce rep{prm.D_rep, prm.r0};
  const RepulsiveWalls<D> wall_model(walls, rep);
  const std::size_t n = P.size();
  auto fluid = [&](std::size_t i) { return P.kind[i] == static_cast<std::uint8_t>(Kind::Fluid); };
  ReferenceRates<D> out;
  out.acc.assign(n, Vec<D>::Zero());
  out.xsph.assign(n, Vec<D>::Zero());
  out.drho.assign(n, 0.0);
  out.tag_force.assign(ntag, Vec<D>::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    if (!fluid(i)) continue;
    Vec<D> a = Vec<D>::Zero(), xs = Vec<D>::Zero();
    a[up_axis<D>()] = -prm.g;
    const double pi_term = MomentumEquation::pressure_term(P.p[i], P.rho[i]);
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const Vec<D> rij = P.pos(i) - P.pos(j);
      const double r = rij.norm();
      if (fluid(j)) {
        if (r >= 2.0 * prm.h) continue;
        const Vec<D> vij = P.vel(i) - P.vel(j);
        const double F = K.dW_over_r(r);
        xs += XsphCorrection::weight(P.m[j], K.W(r)) * vij;                              // eq. (2)
        const Vec<D> vbij = (P.vel(i) + xsph_old[i]) - (P.vel(j) + xsph_old[j]);
        out.drho[i] += ContinuityEquation::pair(P.m[j] * F, vbij.dot(rij));             // eq. (3)
        if (prm.delta > 0)
          out.drho[i] -= diffusion.pair(P.m[j] * F, P.rho[i], P.rho[j], rij[up_axis<D>()], r * r);
        const double Pi = visc.pi(vij.dot(rij), r * r, P.rho[i], P.rho[j]);            // eq. (5)
        a -= MomentumEquation::pair(P.m[j], pi_term, P.p[j], P.rho[j], Pi, F) * rij;     // eq. (1)
      } else if (r < prm.r0) {  // eq. (6) from a boundary particle, and its reaction, eq. (8)
        const Vec<D> f = rep.magnitude(r) / r * rij;
        a += f;
        add_reaction<D>(out.tag_force.data(), P.tag[j], P.m[i], f);
      }
    }
    wall_model.accelerate(P.pos(i), P.m[i], a, out.tag_force.data());  // eq. (6) from the walls, (8)
    out.acc[i] = a;
    out.xsph[i] = xsph.factor(P.rho[i]) * xs;
  }
  return out;
}

}  // namespace sph
