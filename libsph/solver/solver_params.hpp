#pragma once
// Numbers the solver needs, resolved from the case parameters (defaults applied).
#include <cstdint>

#include "core/vec.hpp"
#include "kernel/kernel_kind.hpp"

namespace sph {

template <int D>
struct SolverParams {
  double h = 0.01, dx = 0.01;
  double g = 9.8, rho0 = 1000.0, c = 20.0;
  double alpha = 0.001, epsilon = 0.5;
  double delta = 0.0;  // density diffusion coefficient (0 = off)
  double D_rep = 0.0, r0 = 0.01;  // eq. (6)
  double cfl = 0.25, force_factor = 0.25, dt_fixed = 0.0;
  Vec<D> dom_min = Vec<D>::Constant(-1e30), dom_max = Vec<D>::Constant(1e30);
  KernelKind kernel = KernelKind::CubicSpline;
};

}  // namespace sph
