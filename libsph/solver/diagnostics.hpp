#pragma once
// Whole-fluid figures of a state: energy.csv's columns, the damping phase's end criterion.
#include <algorithm>
#include <cmath>

#include "core/parallel_min.hpp"
#include "solver/solver_state.hpp"

namespace sph {

template <int D>
double kinetic_energy(const SolverState<D>& s) {  // of the fluid [J, J/m in 2D]
  double e = 0;
  const std::size_t n = s.fluid_count();
#pragma omp parallel for reduction(+ : e) schedule(static) if (n > kParallelMin)
  for (std::size_t i = 0; i < n; ++i) e += 0.5 * s.P.m[i] * s.P.vel(i).squaredNorm();
  return e;
}
template <int D>
double potential_energy(const SolverState<D>& s) {  // m g z of the fluid
  double e = 0;
  const std::size_t n = s.fluid_count();
#pragma omp parallel for reduction(+ : e) schedule(static) if (n > kParallelMin)
  for (std::size_t i = 0; i < n; ++i) e += s.P.m[i] * s.prm.g * s.P.x[up_axis<D>()][i];
  return e;
}
template <int D>
double fluid_mass(const SolverState<D>& s) {
  double m = 0;
  for (std::size_t i = 0; i < s.fluid_count(); ++i) m += s.P.m[i];
  return m;
}
template <int D>
double max_speed(const SolverState<D>& s) {
  double v2 = 0;
  const std::size_t n = s.fluid_count();
#pragma omp parallel for reduction(max : v2) schedule(static) if (n > kParallelMin)
  for (std::size_t i = 0; i < n; ++i) v2 = std::max(v2, s.P.vel(i).squaredNorm());
  return std::sqrt(v2);
}
template <int D>
double max_accel(const SolverState<D>& s) {
  double a2 = 0;
  for (std::size_t i = 0; i < s.fluid_count(); ++i) {
    double q = 0;
    for (int d = 0; d < D; ++d) q += s.acc[d][i] * s.acc[d][i];
    a2 = std::max(a2, q);
  }
  return std::sqrt(a2);
}
template <int D>
double rms_speed(const SolverState<D>& s) {
  double v2 = 0;
  const std::size_t n = s.fluid_count();
#pragma omp parallel for reduction(+ : v2) schedule(static) if (n > kParallelMin)
  for (std::size_t i = 0; i < n; ++i) v2 += s.P.vel(i).squaredNorm();
  return n ? std::sqrt(v2 / n) : 0.0;
}

}  // namespace sph
