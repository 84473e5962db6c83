#pragma once
// Mechanical energy of a run, the quantity the stability guard and the stability tests bound:
//   fluid kinetic    sum 1/2 m |v|^2
//   fluid potential  sum m g z
//   elastic          sum m u(rho), u = C^2 (ln(rho/rho0) + rho0/rho - 1): the work of the
//                    pressure of eq. (4) on compression, du = P/rho^2 drho (u >= 0, 0 at rho0)
//   wall             sum m phi of the boundary models (their potential(), boundary_model.hpp):
//                    eq. (6) between fluid and every active analytic wall and boundary particle;
//                    none with dummy walls (dummy_particles.hpp), whose work is the fluid's pressure
//   bodies           sum 1/2 M |V|^2 + M g z of the free rigid bodies (eq. 7)
//   input            the work the prescribed bodies have done on the fluid (body/prescribed_motion.hpp),
//                    and the open boundaries' (open/held_rates.hpp: their buffers' hold, an inflow's new fluid)
// Energies in J (J/m in 2D). In a closed tank total() - input can only fall (viscosity, the
// bodies' stop at 2h); the leapfrog keeps it up to O(dt^2) fluctuations.
#include <algorithm>
#include <cmath>

#include "body/body_motion.hpp"
#include "boundary/repulsive_particles.hpp"
#include "boundary/repulsive_walls.hpp"
#include "solver/solver_state.hpp"

namespace sph {

struct EnergyBudget {
  double kinetic = 0, potential = 0, elastic = 0, wall = 0, bodies = 0, input = 0;
  double fluid() const { return kinetic + potential + elastic + wall; }
  double total() const { return fluid() + bodies; }
  double created() const { return total() - input; }  // what the guard compares with its value at t = 0
};

// `cells` holds the boundary and body particles, gridded where they are, between calls, so that a
// caller that evaluates the budget often (the stability guard) allocates nothing once it has grown.
template <int D>
EnergyBudget energy_budget(const SolverState<D>& s, RepulsiveParticles<D>& cells) {
  EnergyBudget e;
  const auto& P = s.P;
  const auto& p = s.prm;
  const double c2 = p.c * p.c;
  const std::size_t nf = s.fluid_count(), n = P.size();
  cells.set_force({p.D_rep, p.r0});
  cells.grid_fixed(P, nf, p.boundary == BoundaryKind::Repulsive ? n : nf);  // dummy walls store no energy
  const RepulsiveWalls<D> walls(s.walls, {p.D_rep, p.r0});
  for (std::size_t i = 0; i < nf; ++i) {
    const Vec<D> r = P.pos(i);
    e.kinetic += 0.5 * P.m[i] * P.vel(i).squaredNorm();
    e.potential += P.m[i] * p.g * r[up_axis<D>()];
    const double q = P.rho[i] / p.rho0;
    e.elastic += P.m[i] * c2 * (std::log(q) + 1.0 / q - 1.0);
    e.wall += P.m[i] * cells.potential(r, walls.potential(r));
  }
  e.input = s.open_work;
  for (const auto& b : s.bodies) {
    if (b.motion && b.motion->prescribed()) {
      e.input += b.work_in;
      continue;
    }
    e.bodies += 0.5 * b.mass * b.vel.squaredNorm() + b.mass * p.g * b.pos[up_axis<D>()];
  }
  return e;
}
template <int D>
EnergyBudget energy_budget(const SolverState<D>& s) {
  RepulsiveParticles<D> cells;
  return energy_budget(s, cells);
}

}  // namespace sph
