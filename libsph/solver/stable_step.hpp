#pragma once
// The largest stable step of a state: the CFL and force conditions (Monaghan 1994), or the fixed
// step. (Of the solver's own state, or of root's gathered one in a distributed run.)
#include <algorithm>
#include <cmath>

#include "core/parallel_min.hpp"
#include "solver/solver_state.hpp"

namespace sph {

// The largest |v|^2 and |dv/dt|^2 of the fluid (a distributed run's: of this rank's own).
struct StepMaxima {
  double v2 = 0, a2 = 0;
};
template <int D>
StepMaxima step_maxima(const SolverState<D>& s) {
  double vmax2 = 0, amax2 = 0;
  const std::size_t n = s.fluid_count();
  const auto& P = s.P;
  const double* const V0 = P.v[0].data(); const double* const V1 = P.v[1].data();
  const double* const V2 = P.v[D - 1].data();
  const float* const A0 = s.acc[0].data(); const float* const A1 = s.acc[1].data();
  const float* const A2 = s.acc[D - 1].data();
  const std::uint8_t* const H = s.halo.empty() ? nullptr : s.halo.data();
#pragma omp parallel for simd reduction(max : vmax2, amax2) schedule(static) if (n > kParallelMin)
  for (std::size_t i = 0; i < n; ++i) {
    // the sums in the order of the dimensions (the same roundings as a loop over d)
    double v2 = 0, a2 = 0;
    v2 += V0[i] * V0[i];
    a2 += double(A0[i]) * A0[i];
    v2 += V1[i] * V1[i];
    a2 += double(A1[i]) * A1[i];
    if constexpr (D == 3) {
      v2 += V2[i] * V2[i];
      a2 += double(A2[i]) * A2[i];
    }
    const double own = (H && H[i]) ? 0.0 : 1.0;  // a halo copy counts where its owner is
    vmax2 = std::max(vmax2, own * v2);
    amax2 = std::max(amax2, own * a2);
  }
  return {vmax2, amax2};
}

// The step of those maxima: the CFL and force conditions.
template <int D>
double stable_step_of(const SolverParams<D>& prm, const StepMaxima& m) {
  const double dt_cfl = prm.cfl * prm.h / (prm.c + std::sqrt(m.v2));
  const double dt_f = m.a2 > 0 ? prm.force_factor * std::sqrt(prm.h / std::sqrt(m.a2)) : dt_cfl;
  return std::min(dt_cfl, dt_f);
}

template <int D>
double stable_step(const SolverState<D>& s) {
  if (s.prm.dt_fixed > 0) return s.prm.dt_fixed;
  return stable_step_of(s.prm, step_maxima(s));
}

}  // namespace sph
