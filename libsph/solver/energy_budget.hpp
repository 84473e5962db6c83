#pragma once
// Mechanical energy of a run, the quantity the stability guard and the stability tests bound:
//   fluid kinetic    sum 1/2 m |v|^2
//   fluid potential  sum m g z
//   elastic          sum m u(rho), u = C^2 (ln(rho/rho0) + rho0/rho - 1): the work of the
//                    pressure of eq. (4) on compression, du = P/rho^2 drho (u >= 0, 0 at rho0)
//   wall             the potential of the repulsive force of eq. (6) between fluid and every
//                    active analytic wall and boundary particle within r0:
//                    phi(r) = D [((r0/r)^4 - 1)/4 - ((r0/r)^2 - 1)/2] (f = -dphi/dr; 0 at r0)
//   bodies           sum 1/2 M |V|^2 + M g z of the rigid bodies (eq. 7).
// Energies in J (J/m in 2D). In a closed tank the total can only fall (viscosity, the bodies'
// stop at 2h); the leapfrog keeps it up to O(dt^2) fluctuations.
#include <algorithm>
#include <cmath>

#include "neighbour/cell_list.hpp"
#include "solver/simulation.hpp"

namespace sph {

struct EnergyBudget {
  double kinetic = 0, potential = 0, elastic = 0, wall = 0, bodies = 0;
  double fluid() const { return kinetic + potential + elastic + wall; }
  double total() const { return fluid() + bodies; }
};

// Potential of the repulsive force of eq. (6) at distance r (clamped below 0.1 r0 as the force is).
inline double repulsive_potential(double D_rep, double r0, double r) {
  if (r >= r0) return 0.0;
  const double q2 = (r0 / std::max(r, 0.1 * r0)) * (r0 / std::max(r, 0.1 * r0));
  return D_rep * (0.25 * (q2 * q2 - 1.0) - 0.5 * (q2 - 1.0));
}

// `cells` holds the grid of the boundary and body particles between calls, so that a caller
// that evaluates the budget often (the stability guard) allocates nothing once it has grown.
template <int D, class K>
EnergyBudget energy_budget(const Simulation<D, K>& s, CellList<D>& cells) {
  EnergyBudget e;
  const auto& P = s.P;
  const auto& p = s.prm;
  const double c2 = p.c * p.c;
  // the fluid particles come first (then the boundary and body particles, for the wall
  // potential, gridded where they are)
  const std::size_t nf = s.fluid_count(), n = P.size();
  if (n > nf) cells.build(P.x, nf, n, p.r0);
  for (std::size_t i = 0; i < nf; ++i) {
    const Vec<D> r = P.pos(i);
    e.kinetic += 0.5 * P.m[i] * P.vel(i).squaredNorm();
    e.potential += P.m[i] * p.g * r[up_axis<D>()];
    const double q = P.rho[i] / p.rho0;
    e.elastic += P.m[i] * c2 * (std::log(q) + 1.0 / q - 1.0);
    double phi = 0;
    for (const auto& w : s.walls) {
      if (!w.active) continue;
      Vec<D> nrm;
      phi += repulsive_potential(p.D_rep, p.r0, w.distance(r, nrm));
    }
    if (n > nf)
      cells.for_each_near(r, [&](std::uint32_t k) {
        double r2 = 0;
        for (int d = 0; d < D; ++d) r2 += (r[d] - P.x[d][k]) * (r[d] - P.x[d][k]);
        if (r2 < p.r0 * p.r0) phi += repulsive_potential(p.D_rep, p.r0, std::sqrt(r2));
      });
    e.wall += P.m[i] * phi;
  }
  for (const auto& b : s.bodies) e.bodies += 0.5 * b.mass * b.vel.squaredNorm() + b.mass * p.g * b.pos[up_axis<D>()];
  return e;
}
template <int D, class K>
EnergyBudget energy_budget(const Simulation<D, K>& s) {
  CellList<D> cells;
  return energy_budget(s, cells);
}

}  // namespace sph
