#pragma once
// Whole-fluid figures of a state: energy.csv's columns, the damping phase's end criterion.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "core/exact_sum.hpp"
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
// (of a distributed run's own particles: the halo copies are their owners')
template <int D>
double max_accel(const SolverState<D>& s) {
  double a2 = 0;
  for (std::size_t i = 0; i < s.fluid_count(); ++i) {
    if (!s.halo.empty() && s.halo[i]) continue;
    double q = 0;
    for (int d = 0; d < D; ++d) q += s.acc[d][i] * s.acc[d][i];
    a2 = std::max(a2, q);
  }
  return std::sqrt(a2);
}
// The sum of |v|^2 over the fluid (a distributed run's own particles), exact (core/exact_sum.hpp):
// the same bits on any number of threads and ranks, and how many particles it took.
template <int D>
std::pair<ExactSum, std::int64_t> speed_square_sum(const SolverState<D>& s) {
  const std::size_t n = s.fluid_count();
  ExactSum total;
  std::int64_t count = 0;
#pragma omp parallel if (n > kParallelMin)
  {
    ExactSum mine;
    std::int64_t k = 0;
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i) {
      if (!s.halo.empty() && s.halo[i]) continue;
      mine.add(s.P.vel(i).squaredNorm());
      ++k;
    }
#pragma omp critical
    {
      total.add(mine);
      count += k;
    }
  }
  return {total, count};
}
template <int D>
double rms_speed(const SolverState<D>& s) {
  const auto [sum, n] = speed_square_sum(s);
  return n ? std::sqrt(sum.value() / static_cast<double>(n)) : 0.0;
}

}  // namespace sph
