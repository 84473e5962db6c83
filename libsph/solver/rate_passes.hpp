#pragma once
// The pair passes of the solver, for the kernel of the run: chosen once (rate_passes()),
// compiled once per dimension (rate_passes_2d.cpp, rate_passes_3d.cpp), so that nothing else is a
// template of the kernel, and once per SIMD path (neighbour/simd_path.hpp), chosen at run time.
#include <array>
#include <vector>

#include "boundary/dummy_particles.hpp"
#include "boundary/repulsive_particles.hpp"
#include "boundary/repulsive_walls.hpp"
#include "kernel/kernel_kind.hpp"
#include "neighbour/pair_loop.hpp"
#include "neighbour/range_pair_loop.hpp"
#include "neighbour/simd_path.hpp"
#include "solver/solver_state.hpp"
#include "symmetry/ghost_view.hpp"

namespace sph {

// What the passes read and write.
template <int D>
struct RateInputs {
  SolverState<D>& s;                                // reads P, prm, alpha; writes the rates, tag_force, pair_count
  PairLoop<D>& loop;                                // the fluid grid, sorted
  const RepulsiveParticles<D>& particles;           // boundary models
  const RepulsiveWalls<D>& walls;
  const DummyParticles<D>& dummy;                   // on: the walls are dummy particles
  RangePairLoop<D>& wall_loop;                      // the pair loops over them
  const std::vector<Vec<D>>& tag_accel;             // acceleration of each group (a moving body's)
  std::array<std::vector<float>, D>& xsph_out;      // the new XSPH corrections
  bool uniform_mass;                                // every fluid particle of mass m_fluid
  double m_fluid;
  const GhostFields<D>* ghosts;                     // a symmetry plane's ghost fields (null: none)
};

template <int D>
struct RatePasses {
  // XSPH (eq. 2) into xsph_out, continuity (eq. 3, with density diffusion) into s.drho.
  void (*xsph_continuity)(RateInputs<D>&) = nullptr;
  // Momentum (eqs. 1, 5) and the boundary models (eqs. 6, 8; or the dummy walls' pressure,
  // terms and group forces) into s.acc and s.tag_force.
  void (*momentum)(RateInputs<D>&) = nullptr;
  // Both from the current state (the Verlet scheme), in one neighbour walk where it can.
  void (*all)(RateInputs<D>&) = nullptr;
};

// The passes on the SIMD path selected for this process (selected_simd_path()).
template <int D>
RatePasses<D> rate_passes(KernelKind k);

extern template RatePasses<2> rate_passes<2>(KernelKind);
extern template RatePasses<3> rate_passes<3>(KernelKind);

// The passes on path S (rate_passes_2d.cpp, rate_passes_3d.cpp, one object per path).
template <int D, SimdPath S>
RatePasses<D> rate_passes_on(KernelKind k);

}  // namespace sph
