// The Verlet step of DualSPHysics (time.scheme = "verlet"): every rate from one state, one pair
// pass per step. x(n+1) = x(n) + dt (v(n) + its XSPH correction) + dt^2/2 a(n); v(n+1) =
// v(n-1) + 2 dt a(n), rho(n+1) = rho(n-1) + 2 dt drho(n), or from v(n), rho(n) with dt every
// verlet_steps-th step (which damps the odd-even mode of the three-level scheme). The bodies
// keep their kick-drift-kick (body/): a half kick with the force of the state before, the drift,
// the pass, a half kick with the new force, as in the leapfrog.
#include <algorithm>
#include <cmath>

#include <omp.h>

#include "body/free_motion.hpp"
#include "solver/simulation.hpp"

namespace sph {

template <int D>
void Simulation<D>::verlet_step(double dt) {
  auto& timing = this->timing;
  double t0 = omp_get_wtime();
  begin_body_step(dt);
  const bool from_current =
      this->verlet_fresh || this->prm.verlet_steps <= 1 || this->steps % this->prm.verlet_steps == 0;
  this->end_vmax2 = verlet_update(dt, from_current);
  this->verlet_fresh = false;
  end_drift(dt, t0);
  t0 = omp_get_wtime();
  all_rates_pass();
  hold_open_xsph();
  hold_open_motion(dt);
  timing.forces += omp_get_wtime() - t0;
  t0 = omp_get_wtime();
  end_body_step(dt);
  timing.integration += omp_get_wtime() - t0;
}

// The fluid from step n to n+1 (from_current: v and rho from step n); v(n), rho(n) become the
// step before (kept as their differences from v(n+1), rho(n+1)); P = P(rho) (eq. 4); the
// density-oscillation record as in the leapfrog's drift.
// Returns the largest |v(n+1)|^2.
template <int D>
double Simulation<D>::verlet_update(double dt, bool from_current) {
  const std::size_t n = this->nf;
  const float loud = static_cast<float>(DensityOscillation::kLoudFraction * this->prm.rho0);
  const double half_dt2 = 0.5 * dt * dt, lever = from_current ? dt : 2.0 * dt;
  const LinearEOS eos = eos_;
  auto& P = this->P;
  int longest = 0, loudest = -1;
  double v2max = 0;
#pragma omp parallel reduction(max : longest, loudest, v2max) if (n > kParallelMin)
  {
    double* const R = P.rho.data();
    float* const R1 = this->drho_prev.data();
    const float* const rate = this->drho.data();
    float* const prev = osc_.prev().data();
    std::uint16_t* const streak = osc_.streaks().data();
    double* const Pp = P.p.data();
#pragma omp for simd schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i) {
      const double r = (from_current ? R[i] : R[i] + R1[i]) + lever * rate[i];
      const float change = static_cast<float>(r - R[i]);
      const int k = DensityOscillation::update(prev[i], streak[i], change);
      longest = std::max(longest, k);
      loudest = std::max(loudest, std::abs(change) > loud ? k : -1);
      R1[i] = -change;
      R[i] = r;
      Pp[i] = eos.pressure(r);
    }
    double* const X0 = P.x[0].data(); double* const X1 = P.x[1].data(); double* const X2 = P.x[D - 1].data();
    double* const V0 = P.v[0].data(); double* const V1 = P.v[1].data(); double* const V2 = P.v[D - 1].data();
    float* const U0 = this->dv_prev[0].data(); float* const U1 = this->dv_prev[1].data();
    float* const U2 = this->dv_prev[D - 1].data();
    const float* const A0 = this->acc[0].data(); const float* const A1 = this->acc[1].data();
    const float* const A2 = this->acc[D - 1].data();
    const float* const B0 = this->xsph[0].data(); const float* const B1 = this->xsph[1].data();
    const float* const B2 = this->xsph[D - 1].data();
#pragma omp for simd schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i) {
      const double v0 = V0[i], v1 = V1[i];
      X0[i] += dt * (v0 + B0[i]) + half_dt2 * A0[i];
      X1[i] += dt * (v1 + B1[i]) + half_dt2 * A1[i];
      const double u0 = (from_current ? v0 : v0 + U0[i]) + lever * A0[i];
      const double u1 = (from_current ? v1 : v1 + U1[i]) + lever * A1[i];
      V0[i] = u0;
      V1[i] = u1;
      U0[i] = static_cast<float>(v0 - u0);
      U1[i] = static_cast<float>(v1 - u1);
      double v2 = 0;  // the sums in the order of the dimensions, as the leapfrog's kick
      v2 += u0 * u0;
      v2 += u1 * u1;
      if constexpr (D == 3) {
        const double v2_ = V2[i];
        X2[i] += dt * (v2_ + B2[i]) + half_dt2 * A2[i];
        const double u2 = (from_current ? v2_ : v2_ + U2[i]) + lever * A2[i];
        V2[i] = u2;
        U2[i] = static_cast<float>(v2_ - u2);
        v2 += u2 * u2;
      }
      v2max = std::max(v2max, v2);
    }
  }
  record_oscillation(longest, loudest, loud);
  return v2max;
}

#define SPH_VERLET(D)                                  \
  template void Simulation<D>::verlet_step(double);   \
  template double Simulation<D>::verlet_update(double, bool);
SPH_VERLET(2)
SPH_VERLET(3)
#undef SPH_VERLET

}  // namespace sph
