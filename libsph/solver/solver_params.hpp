#pragma once
// Numbers the solver needs, resolved from the case parameters. Filled from a case by
// solver_params() (setup.hpp), or default_solver_params() (default_params.hpp) without one: the
// defaults live only in the schema (case_schema.cpp), so the members here are only zero-initialised.
#include <cstdint>
#include <vector>

#include "boundary/boundary_kind.hpp"
#include "core/vec.hpp"
#include "kernel/kernel_kind.hpp"
#include "open/open_region.hpp"
#include "solver/time_scheme.hpp"
#include "symmetry/mirror_plane.hpp"

namespace sph {

template <int D>
struct SolverParams {
  double h{}, dx{};                  // resolution.h, the lattice spacing
  double g{}, rho0{}, c{};           // physics.g, rho0, c
  double alpha{}, epsilon{};         // physics.alpha, epsilon
  double delta{};                    // physics.delta: density diffusion (0 = off)
  double D_rep{}, r0{};              // eq. (6), resolved (params/derived_params.hpp)
  double cfl{}, force_factor{}, dt_fixed{};  // time.cfl, force_factor, dt
  TimeScheme scheme{};               // time.scheme
  int verlet_steps{};                // time.verlet_steps
  Vec<D> dom_min = Vec<D>::Zero(), dom_max = Vec<D>::Zero();  // domain.min, max
  KernelKind kernel{};               // physics.kernel
  BoundaryKind boundary{};           // physics.boundary
  MirrorPlane<D> mirror;             // domain.symmetry_axis, symmetry_at (axis -1: none)
  std::vector<OpenRegion<D>> open;   // [[inflow]] and velocity [[outflow]] buffers
};

}  // namespace sph
