// The time step: a Stormer-Verlet (kick-drift-kick) leapfrog that is symplectic for the acoustic
// pair (v, rho): half kick of v with the old pressure; drift with the XSPH velocity (eq. 2);
// density advanced a full step by eq. (3) with the half-step velocities; new accelerations
// (eqs. 1, 5, 6); second half kick. The bodies move by their BodyMotion (body/).
#include <algorithm>
#include <cmath>

#include <omp.h>

#include "body/free_motion.hpp"
#include "solver/simulation.hpp"

namespace sph {

template <int D>
void Simulation<D>::step(double dt) {
  if (this->scheme_ == TimeScheme::Verlet) return verlet_step(dt);
  auto& timing = this->timing;
  double t0 = omp_get_wtime();
  kick(0.5 * dt);
  begin_body_step(dt);
  timing.integration += omp_get_wtime() - t0;
  // XSPH and continuity at x(n) with v(n+1/2), on the neighbour grid of x(n)
  t0 = omp_get_wtime();
  xsph_continuity_pass();
  std::swap(this->xsph, xsph_new_);
  hold_open_xsph();
  timing.forces += omp_get_wtime() - t0;
  t0 = omp_get_wtime();
  drift(dt);
  end_drift(dt, t0);
  t0 = omp_get_wtime();
  momentum_pass();
  hold_open_motion(dt);
  timing.forces += omp_get_wtime() - t0;
  t0 = omp_get_wtime();
  this->end_vmax2 = kick(0.5 * dt);
  end_body_step(dt);
  timing.integration += omp_get_wtime() - t0;
}

// v += half_dt dv/dt over the fluid; returns the largest |v|^2 after it. (Through plain
// pointers: written over P.v[d][i] the loop stayed scalar.)
template <int D>
double Simulation<D>::kick(double half_dt) {
  const std::size_t n = this->nf;
  double v2max = 0;
  auto& P = this->P;
  double* const V0 = P.v[0].data(); double* const V1 = P.v[1].data(); double* const V2 = P.v[D - 1].data();
  const float* const A0 = this->acc[0].data(); const float* const A1 = this->acc[1].data();
  const float* const A2 = this->acc[D - 1].data();
#pragma omp parallel for simd schedule(static) reduction(max : v2max) if (n > kParallelMin)
  for (std::size_t i = 0; i < n; ++i) {
    const double u0 = V0[i] + half_dt * A0[i], u1 = V1[i] + half_dt * A1[i];
    V0[i] = u0;
    V1[i] = u1;
    double v2 = 0;  // the sums in the order of the dimensions (the same roundings as a loop over d)
    v2 += u0 * u0;
    v2 += u1 * u1;
    if constexpr (D == 3) {
      const double u2 = V2[i] + half_dt * A2[i];
      V2[i] = u2;
      v2 += u2 * u2;
    }
    v2max = std::max(v2max, v2);
  }
  return v2max;
}

// x += dt vbar, rho += dt drho/dt, P = P(rho) (eq. 4) over the fluid; the drift also keeps the
// record of density oscillations (density_oscillation.hpp) for the stability guard.
template <int D>
void Simulation<D>::drift(double dt) {
  const std::size_t n = this->nf;
  const float loud = static_cast<float>(DensityOscillation::kLoudFraction * this->prm.rho0);
  int longest = 0, loudest = -1;
  const LinearEOS eos = eos_;
  auto& P = this->P;
#pragma omp parallel reduction(max : longest, loudest) if (n > kParallelMin)
  {
    // the density change the drift below makes, into the record (the same static shares:
    // each thread updates the particles it then drifts, no barrier between the loops)
    double* const R = P.rho.data();
    const float* const rate = this->drho.data();
    float* const prev = osc_.prev().data();
    std::uint16_t* const streak = osc_.streaks().data();
#pragma omp for simd schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i) {
      const float change = static_cast<float>((R[i] + dt * rate[i]) - R[i]);  // 0 below rho's resolution
      const int k = DensityOscillation::update(prev[i], streak[i], change);
      longest = std::max(longest, k);
      loudest = std::max(loudest, std::abs(change) > loud ? k : -1);
    }
    double* const Pp = P.p.data();
    double* const X0 = P.x[0].data(); double* const X1 = P.x[1].data(); double* const X2 = P.x[D - 1].data();
    const double* const V0 = P.v[0].data(); const double* const V1 = P.v[1].data();
    const double* const V2 = P.v[D - 1].data();
    const float* const B0 = this->xsph[0].data(); const float* const B1 = this->xsph[1].data();
    const float* const B2 = this->xsph[D - 1].data();
#pragma omp for simd schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i) {
      const double r = R[i] + dt * rate[i];
      R[i] = r;
      Pp[i] = eos.pressure(r);
      X0[i] += dt * (V0[i] + B0[i]);
      X1[i] += dt * (V1[i] + B1[i]);
      if constexpr (D == 3) X2[i] += dt * (V2[i] + B2[i]);
    }
  }
  record_oscillation(longest, loudest, loud);
}

// After the fluid's drift (its integration time from t0): fluid across the symmetry plane back,
// the bodies moved, the step counted, the fluid sorted by cell again.
template <int D>
void Simulation<D>::end_drift(double dt, double t0) {
  if (this->prm.mirror.on()) reflect_crossing();
  const bool bodies_moved = move_bodies(dt);
  this->timing.integration += omp_get_wtime() - t0;
  if (bodies_moved) build_body_grid();
  ++this->steps;
  this->time += dt;
  sort_particles();
}

// The step's density-oscillation record for the stability guard: the longest streak, and the
// particle of the loudest, if any change was above the loud threshold.
template <int D>
void Simulation<D>::record_oscillation(int longest, int loudest, float loud) {
  this->osc_step = {longest, loudest, -1, 0.0};
  if (loudest >= 0) {
    const std::size_t i = osc_.first_loud(loudest, loud);
    this->osc_step.loud_id = this->P.id[i];
    this->osc_step.loud_change = osc_.last_change(i);
  }
}

// The first half kick of the moving bodies, with the force of the state before (their analytic
// faces first put where they are: a restart restores the bodies after the solver is built).
template <int D>
void Simulation<D>::begin_body_step(double dt) {
  sync_body_walls();
  for (auto& b : this->bodies)
    if (b.moving()) motion_of(b).kick(b, this->time, 0.5 * dt, this->prm.g);
}

// The second half kick of the moving bodies with the force of the new state, the end of their
// step, and their particles' velocities.
template <int D>
void Simulation<D>::end_body_step(double dt) {
  for (auto& b : this->bodies) {
    if (!b.moving()) continue;
    const BodyMotion<D>& m = motion_of(b);
    m.kick(b, this->time - 0.5 * dt, 0.5 * dt, this->prm.g);
    m.end_step(b);
  }
  set_body_particle_velocities();
}

// Drift of the rigid bodies and their particles; true if any moved.
template <int D>
bool Simulation<D>::move_bodies(double dt) {
  bool moved = false;
  auto& P = this->P;
  for (auto& b : this->bodies) {
    if (!b.moving()) continue;
    moved = true;
    const BodyMotion<D>& m = motion_of(b);
    const Vec<D> dxb = m.displacement(b, this->time, dt);
    b.pos += dxb;
    for (std::size_t i = this->nstatic; i < P.size(); ++i)
      if (P.tag[i] == b.tag)
        for (int d = 0; d < D; ++d) P.x[d][i] += dxb[d];
    if (const Hinge<D>* hinge = m.hinge()) {  // then turned about the hinge (body/hinged_motion.hpp)
      const double da = m.turn(b, this->time, dt), c = std::cos(da), s = std::sin(da);
      b.angle += da;
      b.pos = hinge->turn(b.pos, c, s);
      for (std::size_t i = this->nstatic; i < P.size(); ++i)
        if (P.tag[i] == b.tag) {
          const Vec<D> x = hinge->turn(P.pos(i), c, s);
          for (int d = 0; d < D; ++d) P.x[d][i] = x[d];
        }
    }
  }
  if (moved) sync_body_walls();  // their analytic faces, if any
  return moved;
}

template <int D>
void Simulation<D>::set_body_particle_velocities() {
  auto& P = this->P;
  for (std::size_t i = this->nstatic; i < P.size(); ++i)
    for (const auto& b : this->bodies)
      if (P.tag[i] == b.tag) {
        const Hinge<D>* hinge = b.motion ? b.motion->hinge() : nullptr;
        const Vec<D> v = hinge ? Vec<D>(b.vel + hinge->velocity(P.pos(i), b.omega)) : b.vel;  // omega x r
        for (int d = 0; d < D; ++d) P.v[d][i] = v[d];
      }
}

// A fluid particle beyond the symmetry plane is its ghost's place: the particle takes it (position
// reflected, normal velocity and XSPH correction negated) and its ghost the particle's.
template <int D>
void Simulation<D>::reflect_crossing() {
  const MirrorPlane<D>& m = this->prm.mirror;
  auto& P = this->P;
  const int a = m.axis;
  for (std::size_t i = 0; i < this->nf; ++i)
    if (P.x[a][i] > m.at) {
      P.x[a][i] = m.reflect(P.x[a][i]);
      P.v[a][i] = -P.v[a][i];
      this->xsph[a][i] = -this->xsph[a][i];
      if (!this->dv_prev[a].empty()) this->dv_prev[a][i] = -this->dv_prev[a][i];
    }
}

#define SPH_LEAPFROG(D)                                  \
  template void Simulation<D>::step(double);            \
  template double Simulation<D>::kick(double);          \
  template void Simulation<D>::drift(double);           \
  template bool Simulation<D>::move_bodies(double);     \
  template void Simulation<D>::set_body_particle_velocities();  \
  template void Simulation<D>::reflect_crossing();      \
  template void Simulation<D>::record_oscillation(int, int, float); \
  template void Simulation<D>::begin_body_step(double); \
  template void Simulation<D>::end_body_step(double); \
  template void Simulation<D>::end_drift(double, double);
SPH_LEAPFROG(2)
SPH_LEAPFROG(3)
#undef SPH_LEAPFROG

}  // namespace sph
