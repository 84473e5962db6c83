#pragma once
// The state of a run as the solver leaves it after each step: what observers (the runner's hooks,
// monitors, checkpoints, the energy budget, the stability guard, the logs) read, through a
// const reference. The solver (simulation.hpp) is the only writer; the physics that advances it
// lives in fluid/, boundary/, body/ and the passes of solver/.
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "body/rigid_body.hpp"
#include "boundary/analytic_wall.hpp"
#include "core/particles.hpp"
#include "parallel/comm.hpp"
#include "solver/density_oscillation.hpp"
#include "solver/solver_params.hpp"

namespace sph {

// Wall-clock seconds per phase of the step, accumulated.
struct PhaseTimes {
  double neighbours = 0, forces = 0, integration = 0;
  double exchange = 0;  // a distributed run's sums over the ranks within the passes (not in forces)
};

template <int D>
struct SolverState {
  // Fluid particles first, [0, fluid_count()), kept in cell order (re-sorted every step); then
  // the fixed boundary particles, then those of the bodies.
  Particles<D> P;
  std::vector<AnalyticWall<D>> walls;
  SolverParams<D> prm;
  std::vector<std::string> tag_names;
  std::vector<RigidBody<D>> bodies;

  double time = 0.0;       // simulated time [s]
  std::int64_t steps = 0;  // steps taken
  double alpha = 0.0;      // current viscosity coefficient (raised in the damping phase)

  // Rates at the current state, of the fluid particles only (index i < fluid_count()). Single
  // precision: they are sums accumulated in double and only ever multiplied by dt.
  std::array<std::vector<float>, D> acc, xsph;  // dv/dt (eq. 1), XSPH correction (eq. 2)
  std::vector<float> drho;                      // drho/dt (eq. 3)
  // The Verlet scheme's state of the step before, of the fluid, as its difference from the current
  // one: v(n-1) - v(n), rho(n-1) - rho(n) (empty while the leapfrog runs). Single precision: a
  // difference of one step, kept to 1e-7 of itself. Whatever scales or turns v between steps does
  // the same to these. verlet_fresh: they are zero after a switch to the scheme: the next step
  // goes from v(n).
  std::array<std::vector<float>, D> dv_prev;
  std::vector<float> drho_prev;
  bool verlet_fresh = false;
  std::vector<Vec<D>> tag_force;                // fluid force on each boundary group (eq. 8) [N, N/m in 2D]
  double open_work = 0;                         // work the open boundaries' buffers did on the fluid, and the
                                                // energy of the particles an inflow created [J, J/m in 2D]
  std::int64_t pair_count = 0;                  // fluid-fluid pairs within 2h in the last evaluation (each once per particle)
  PhaseTimes timing;
  // A distributed run (parallel/slab_exchange.hpp): this rank's fluid holds its own particles and
  // copies of its neighbours' near its slab (the halo); halo[i] is 0 for its own, 1 for a copy
  // near enough that the rank computes it exactly through a step, 2 for one farther (empty: a
  // run on one process, all its own). comm: the ranks (null: one process).
  std::vector<std::uint8_t> halo;
  const Comm* comm = nullptr;

  bool is_fluid(std::size_t i) const { return P.kind[i] == static_cast<std::uint8_t>(Kind::Fluid); }
  std::size_t fluid_count() const { return nf; }
  std::size_t static_end() const { return nstatic; }  // fixed boundary particles [nf, nstatic), bodies' after
  // The density-oscillation record of the last step (stability_guard.hpp) and the largest fluid
  // speed at its end.
  const OscillationStep& oscillation() const { return osc_step; }
  double step_end_max_speed() const;
  // The time scheme of the steps now (time.scheme, but the leapfrog in the damping phase).
  TimeScheme scheme() const { return scheme_; }
  std::string tag_label(std::int32_t t) const {
    return t >= 0 && t < static_cast<std::int32_t>(tag_names.size()) ? tag_names[t] : "untagged";
  }

 protected:
  std::size_t nf = 0, nstatic = 0;
  OscillationStep osc_step;
  double end_vmax2 = 0;  // largest fluid |v|^2 at the end of the last step
  TimeScheme scheme_ = TimeScheme::Leapfrog;
};

// f(a) for each per-fluid-particle array of the state beside P that follows the particles (the
// rates, the Verlet scheme's step before when it runs), in a fixed order.
template <int D, class F>
void for_each_state_fluid_array(SolverState<D>& s, F&& f) {
  for (int d = 0; d < D; ++d) {
    f(s.acc[d]);
    f(s.xsph[d]);
    if (!s.dv_prev[d].empty()) f(s.dv_prev[d]);
  }
  if (!s.drho_prev.empty()) f(s.drho_prev);
  f(s.drho);
}

template <int D>
double SolverState<D>::step_end_max_speed() const {
  return std::sqrt(end_vmax2);
}

}  // namespace sph
