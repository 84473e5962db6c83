#pragma once
// The boundary-model family: what a model of a wall gives the solver, one interface for all
// (a C++ concept, checked where the momentum pass uses a model):
//   layout()            how sphgeom lays it out (particles or not, their spacing, the fluid's gap)
//   accelerate(...)     its pair contribution to dv_i/dt of a fluid particle at r_i, and the
//                       reaction on its tagged groups (eq. 8)
//   potential(r)        its potential energy per unit mass at r, for the stability guard
//   stable_dt()         the largest leapfrog step its stiffness allows
// Members: eq. (6) from boundary particles (repulsive_particles.hpp) and from analytic walls
// (repulsive_walls.hpp); boundary_models() lists them for logs and --describe.
#include <concepts>
#include <string>
#include <vector>

#include "core/vec.hpp"

namespace sph {

struct BoundaryLayout {
  bool particles = false;        // sphgeom samples the boundary with particles
  double spacing = 0.0;          // their spacing, fraction of dx (the paper: 0.5)
  double fluid_gap = 1.0;        // gap between the fluid lattice and the wall, fraction of dx (r0 = dx)
};

template <class B, int D>
concept BoundaryModel = requires(const B& b, const Vec<D>& r, double m, Vec<D>& a, Vec<D>* groups) {
  { B::kName } -> std::convertible_to<const char*>;
  { B::layout() } -> std::same_as<BoundaryLayout>;
  b.accelerate(r, m, a, groups);
  { b.potential(r) } -> std::convertible_to<double>;
  { b.stable_dt() } -> std::convertible_to<double>;
};

struct BoundaryModelInfo {
  std::string name;
  BoundaryLayout layout;
  std::string equation;  // what it computes
};

std::vector<BoundaryModelInfo> boundary_models();

}  // namespace sph
