#pragma once
// The weakly-compressible SPH solver of Section 2: equations (1)-(6) with leapfrog
// (kick-drift-kick) time stepping, on particles sorted by cell. One template for 2D and 3D,
// and for any kernel with W(r) and dW_over_r(r).
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <omp.h>

#include "boundary/analytic_wall.hpp"
#include "body/rigid_body.hpp"
#include "boundary/repulsive_force.hpp"
#include "core/particles.hpp"
#include "fluid/artificial_viscosity.hpp"
#include "fluid/linear_eos.hpp"
#include "neighbour/cell_list.hpp"
#include "neighbour/neighbour_filter.hpp"
#include "neighbour/sorted_cells.hpp"
#include "solver/cell_schedule.hpp"
#include "solver/density_oscillation.hpp"
#include "solver/solver_params.hpp"

namespace sph {

template <int D, class Kernel>
class Simulation {
 public:
  // Below this many particles the loops run on one thread: the work per loop is then smaller
  // than the cost of waking and joining threads (measured: 1600 particles ran 3x slower on 2
  // threads than on 1 when the second core was busy).
  static constexpr std::size_t kParallelMin = 4096;
  // Fluid cells per 2h along x (sorted_cells.hpp): 4 gives 25 % fewer candidates to filter
  // than 1; on the 3D dam break the two ran equally fast within the noise of this machine.
  static constexpr int kCellSub = 4;
  static constexpr double kFiniteMax = std::numeric_limits<double>::max();
  // Fluid particles first, [0, fluid_count()), kept in cell order (re-sorted every step); then
  // the fixed boundary particles, then those of the bodies (fluid_first()).
  Particles<D> P;
  std::vector<AnalyticWall<D>> walls;
  SolverParams<D> prm;
  std::vector<std::string> tag_names;
  std::vector<RigidBody<D>> bodies;

  double time = 0.0;       // simulated time [s]
  std::int64_t steps = 0;  // steps taken
  double alpha;            // current viscosity coefficient (raised in the damping phase)

  // Rates at the current state, of the fluid particles only (index i < fluid_count()). Single
  // precision: they are sums accumulated in double and only ever multiplied by dt.
  std::array<std::vector<float>, D> acc, xsph;  // dv/dt (eq. 1), XSPH correction (eq. 2)
  std::vector<float> drho;                      // drho/dt (eq. 3)
  std::vector<Vec<D>> tag_force;                // fluid force on each boundary group (eq. 8) [N, N/m in 2D]
  std::int64_t pair_count = 0;                  // fluid-fluid pairs within 2h in the last evaluation (each once per particle)

  // Wall-clock seconds per phase, accumulated.
  double t_neigh = 0, t_force = 0, t_integrate = 0;

  Simulation(Particles<D> particles, std::vector<AnalyticWall<D>> w, SolverParams<D> p, std::vector<std::string> tags,
             std::vector<RigidBody<D>> b = {})
      : P(std::move(particles)), walls(std::move(w)), prm(p), tag_names(std::move(tags)), bodies(std::move(b)),
        alpha(p.alpha),
        kernel_(p.h), eos_(p.c, p.rho0), rep_{p.D_rep, p.r0} {
    fluid_first();
    resize();
    for (std::size_t i = 0; i < P.size(); ++i) P.p[i] = is_fluid(i) ? eos_.pressure(P.rho[i]) : 0.0;
    build_boundary_grid();
    compute_rates();
  }

  // The density-oscillation record of the last step (stability_guard.hpp) and the largest fluid
  // speed at its end.
  const OscillationStep& oscillation() const { return osc_step_; }
  double step_end_max_speed() const { return std::sqrt(end_vmax2_); }

  bool is_fluid(std::size_t i) const { return P.kind[i] == static_cast<std::uint8_t>(Kind::Fluid); }
  std::size_t fluid_count() const { return nf_; }
  const Kernel& kernel() const { return kernel_; }
  const LinearEOS& eos() const { return eos_; }

  // Largest stable step: CFL and force conditions (Monaghan 1994), or the fixed step.
  double stable_dt() const {
    if (prm.dt_fixed > 0) return prm.dt_fixed;
    double vmax2 = 0, amax2 = 0;
    const std::size_t n = nf_;
    const double* const V0 = P.v[0].data(); const double* const V1 = P.v[1].data();
    const double* const V2 = P.v[D - 1].data();
    const float* const A0 = acc[0].data(); const float* const A1 = acc[1].data(); const float* const A2 = acc[D - 1].data();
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
      vmax2 = std::max(vmax2, v2);
      amax2 = std::max(amax2, a2);
    }
    const double dt_cfl = prm.cfl * prm.h / (prm.c + std::sqrt(vmax2));
    const double dt_f = amax2 > 0 ? prm.force_factor * std::sqrt(prm.h / std::sqrt(amax2)) : dt_cfl;
    return std::min(dt_cfl, dt_f);
  }

  // One step of size dt, a Stormer-Verlet (kick-drift-kick) leapfrog that is symplectic for
  // the acoustic pair (v, rho): half kick of v with the old pressure; drift with the XSPH
  // velocity (eq. 2); density advanced a full step by eq. (3) with the half-step velocities;
  // new accelerations (eq. 1, 5, 6); second half kick.
  void step(double dt) {
    double t0 = omp_get_wtime();
    const std::size_t n = nf_;
    kick(0.5 * dt);
    for (auto& b : bodies)
      if (b.moving()) b.vel += 0.5 * dt * b.accel(prm.g);
    t_integrate += omp_get_wtime() - t0;
    // XSPH and continuity at x(n) with v(n+1/2), on the neighbour grid of x(n)
    t0 = omp_get_wtime();
    xsph_continuity_pass();
    std::swap(xsph, xsph_new_);
    t_force += omp_get_wtime() - t0;
    t0 = omp_get_wtime();
    // the drift also keeps the record of density oscillations (density_oscillation.hpp)
    const float loud = static_cast<float>(DensityOscillation::kLoudFraction * prm.rho0);
    int longest = 0, loudest = -1;
    const LinearEOS eos = eos_;
#pragma omp parallel reduction(max : longest, loudest) if (n > kParallelMin)
    {
      // the density change the drift below makes, into the record (the same static shares:
      // each thread updates the particles it then drifts, no barrier between the loops)
      double* const R = P.rho.data();
      const float* const rate = drho.data();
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
      const float* const W0 = xsph[0].data(); const float* const W1 = xsph[1].data();
      const float* const W2 = xsph[D - 1].data();
#pragma omp for simd schedule(static) nowait
      for (std::size_t i = 0; i < n; ++i) {
        const double r = R[i] + dt * rate[i];
        R[i] = r;
        Pp[i] = eos.pressure(r);
        X0[i] += dt * (V0[i] + W0[i]);
        X1[i] += dt * (V1[i] + W1[i]);
        if constexpr (D == 3) X2[i] += dt * (V2[i] + W2[i]);
      }
    }
    osc_step_ = {longest, loudest, -1, 0.0};
    if (loudest >= 0) {  // a step with a change above the loud threshold: find the particle
      const std::size_t i = osc_.first_loud(loudest, loud);
      osc_step_.loud_id = P.id[i];
      osc_step_.loud_change = osc_.last_change(i);
    }
    const bool bodies_moved = move_bodies(dt);
    t_integrate += omp_get_wtime() - t0;
    if (bodies_moved) build_body_grid();
    ++steps;
    time += dt;
    sort_particles();
    t0 = omp_get_wtime();
    force_pass();
    t_force += omp_get_wtime() - t0;
    t0 = omp_get_wtime();
    end_vmax2_ = kick(0.5 * dt);
    for (auto& b : bodies) {
      if (!b.moving()) continue;
      b.vel += 0.5 * dt * b.accel(prm.g);
      if (b.pos[up_axis<D>()] - b.floor < b.stop_gap) {  // Section 2.3: stop within 2h of the bottom
        b.stopped = true;
        b.vel.setZero();
      }
    }
    set_body_particle_velocities();
    t_integrate += omp_get_wtime() - t0;
  }

  // Let the rigid bodies move and open the gates (at the end of the damping phase).
  void release_bodies() {
    for (auto& b : bodies) b.held = false;
  }
  void open_gates() {
    for (auto& w : walls)
      if (w.gate) w.active = false;
  }

  // Remove the fluid particles for which pred(i) is true (outflow); returns how many.
  template <class Pred>
  std::size_t remove_fluid_if(Pred&& pred) {
    // called every step with an outflow: allocate nothing unless a particle goes
    std::size_t first = 0;
    while (first < nf_ && !pred(first)) ++first;
    if (first == nf_) return 0;
    std::vector<std::uint32_t> keep(first);
    for (std::size_t i = 0; i < first; ++i) keep[i] = static_cast<std::uint32_t>(i);
    for (std::size_t i = first + 1; i < P.size(); ++i)
      if (i >= nf_ || !pred(i)) keep.push_back(static_cast<std::uint32_t>(i));
    const std::size_t removed = P.size() - keep.size();
    P.permute(keep);  // the kept indices in order: a compaction; the fluid stays in cell order
    nf_ -= removed;
    nstatic_ -= removed;
    keep.resize(nf_);
    for (int d = 0; d < D; ++d) {
      gather(acc[d], keep);
      gather(xsph[d], keep);
      xsph_new_[d].resize(nf_);
    }
    gather(drho, keep);
    gather(osc_.prev(), keep);
    gather(osc_.streaks(), keep);
    sort_particles();
    build_boundary_grid();
    return removed;
  }

  // Replace the particles (a restart from a checkpoint): the fluid first, the rates resized
  // (their values are the caller's), the boundary grid rebuilt.
  void adopt_particles(Particles<D> Q) {
    P = std::move(Q);
    fluid_first();
    resize();
    build_boundary_grid();
  }

  // Evaluate the rates at the current state (start of a run, or after a change of viscosity).
  void compute_rates() {
    sort_particles();
    const double t0 = omp_get_wtime();
    xsph_continuity_pass();
    std::swap(xsph, xsph_new_);
    force_pass();
    t_force += omp_get_wtime() - t0;
  }

  // Re-bucket the fluid by cell and reorder its arrays (stable: a particle that stays in its
  // cell keeps its place), so that the particles of a grid row are contiguous in memory.
  void sort_particles() {
    const double t0 = omp_get_wtime();
    grid_.build(P.x, nf_, 2.0 * prm.h, kCellSub);
    if (!grid_.identity()) {
      const ReorderBuffer buf = reorder_buffer(grid_.moved_offset().back());
      int crossing = 0;
#pragma omp parallel if (nf_ > kParallelMin)
      {
        const auto [lo, hi] = thread_share(nf_, static_cast<std::size_t>(omp_get_num_threads()),
                                           static_cast<std::size_t>(omp_get_thread_num()));
        if (gather_moved(buf, P.x[0], lo, hi)) {
#pragma omp atomic write
          crossing = 1;
        }
#pragma omp barrier
        put_back_moved(buf, P.x[0], lo, hi);
        int any;  // read after the barrier: the same on every thread
#pragma omp atomic read
        any = crossing;
        const bool sync = any != 0;
        for (int d = 0; d < D; ++d) {
          if (d > 0) reorder(buf, P.x[d], lo, hi, sync);
          reorder(buf, P.v[d], lo, hi, sync);
          reorder(buf, xsph[d], lo, hi, sync);  // the XSPH velocities of the last evaluation (eq. 3)
        }
        reorder(buf, P.rho, lo, hi, sync);
        reorder(buf, P.p, lo, hi, sync);
        reorder(buf, P.m, lo, hi, sync);
        reorder(buf, P.id, lo, hi, sync);
        reorder(buf, osc_.prev(), lo, hi, sync);
        reorder(buf, osc_.streaks(), lo, hi, sync);
      }
    }
    t_neigh += omp_get_wtime() - t0;
  }

 private:
  // Drift of the rigid bodies and their particles by dt V(n+1/2); true if any moved.
  bool move_bodies(double dt) {
    bool moved = false;
    for (auto& b : bodies) {
      if (!b.moving()) continue;
      moved = true;
      const Vec<D> dxb = dt * b.vel;
      b.pos += dxb;
      for (std::size_t i = nstatic_; i < P.size(); ++i)
        if (P.tag[i] == b.tag)
          for (int d = 0; d < D; ++d) P.x[d][i] += dxb[d];
    }
    return moved;
  }
  void set_body_particle_velocities() {
    for (std::size_t i = nstatic_; i < P.size(); ++i)
      for (const auto& b : bodies)
        if (P.tag[i] == b.tag)
          for (int d = 0; d < D; ++d) P.v[d][i] = b.vel[d];
  }
  // v += h dv/dt over the fluid; returns the largest |v|^2 after it. (Through plain pointers, as
  // in the drift and stable_dt(): written over P.v[d][i] the loop stayed scalar.)
  double kick(double h) {
    const std::size_t n = nf_;
    double v2max = 0;
    double* const V0 = P.v[0].data(); double* const V1 = P.v[1].data(); double* const V2 = P.v[D - 1].data();
    const float* const A0 = acc[0].data(); const float* const A1 = acc[1].data(); const float* const A2 = acc[D - 1].data();
#pragma omp parallel for simd schedule(static) reduction(max : v2max) if (n > kParallelMin)
    for (std::size_t i = 0; i < n; ++i) {
      const double u0 = V0[i] + h * A0[i], u1 = V1[i] + h * A1[i];
      V0[i] = u0;
      V1[i] = u1;
      double v2 = 0;  // the sums in the order of the dimensions (the same roundings as a loop over d)
      v2 += u0 * u0;
      v2 += u1 * u1;
      if constexpr (D == 3) {
        const double u2 = V2[i] + h * A2[i];
        V2[i] = u2;
        v2 += u2 * u2;
      }
      v2max = std::max(v2max, v2);
    }
    return v2max;
  }
  // Stable partition: fluid particles first, then the fixed boundary particles, then those of
  // the bodies.
  void fluid_first() {
    std::vector<std::uint32_t> perm;
    perm.reserve(P.size());
    for (Kind k : {Kind::Fluid, Kind::Boundary, Kind::Body}) {
      for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == static_cast<std::uint8_t>(k)) perm.push_back(static_cast<std::uint32_t>(i));
      if (k == Kind::Fluid) nf_ = perm.size();
      if (k == Kind::Boundary) nstatic_ = perm.size();
    }
    if (perm.size() != P.size()) throw std::invalid_argument("particles of an unknown kind");
    P.permute(perm);
  }
  // The grids of the boundary particles: the fixed ones, built once, and those of the bodies,
  // rebuilt whenever a body moves (only its own few particles then).
  void build_boundary_grid() {
    const double t0 = omp_get_wtime();
    bgrid_.build(P.x, nf_, nstatic_, std::max(prm.r0, 1e-6));
    t_neigh += omp_get_wtime() - t0;
    build_body_grid();
  }
  void build_body_grid() {
    const double t0 = omp_get_wtime();
    body_grid_.build(P.x, nstatic_, P.size(), std::max(prm.r0, 1e-6));
    t_neigh += omp_get_wtime() - t0;
  }
  // The reorder's buffer, kSlot bytes per moved position, in two parts: the XSPH output arrays
  // xsph_new_[0] and [1], which hold nothing from the swap after an XSPH pass to the next pass
  // (the cell sort comes between the two), slots [0, half) in the first and [half, 2 half) in
  // the second; scratch_ only where they cannot hold every moved slot (an odd fluid count with
  // every particle moved).
  struct ReorderBuffer {
    std::array<std::byte*, 2> part{};
    std::size_t half = 0;  // slots in the first part
  };
  ReorderBuffer reorder_buffer(std::size_t moved) {
    const std::size_t half = xsph_new_[0].size() * sizeof(float) / kSlot;
    if (moved <= 2 * half)
      return {{reinterpret_cast<std::byte*>(xsph_new_[0].data()), reinterpret_cast<std::byte*>(xsph_new_[1].data())}, half};
    if (scratch_.size() < moved * kSlot) scratch_.resize(moved * kSlot);
    return {{scratch_.data(), nullptr}, moved};
  }
  // a[q] = a[order[q]] for the moved positions q of the cell sort (SortedCells::moved(); the
  // others have order[q] = q), through the reorder buffer; called by every thread of the
  // parallel region in sort_particles(), which moves the positions [lo, hi) of its share of the
  // static fluid loops (whose data are in its cache): gather_moved() into the buffer, then
  // put_back_moved().
  // Where a source order[q] lies in another thread's share (gather_moved() says so, for the first
  // array), a barrier between the two keeps it from being overwritten before it is read; the
  // put-back needs none, since the next array's gather writes only the parts of the buffer the
  // calling thread has already put back. Most steps no source crosses a share (the particles
  // that change places do so within a few positions), and then no thread waits for another.
  // (Element k sits at byte 8 k of the buffer whatever its type, so that the parts of float and
  // double arrays are the same bytes.)
  // f(q0, q1, t) for the moved positions [q0, q1) in [lo, hi) whose slots lie in one part of
  // the buffer, t pointing at the slot of q0 (as T, kSlot bytes apart).
  template <class T, class F>
  void for_each_moved(const ReorderBuffer& buf, std::size_t lo, std::size_t hi, F&& f) const {
    constexpr std::size_t stride = kSlot / sizeof(T);
    T* const part0 = reinterpret_cast<T*>(buf.part[0]);
    T* const part1 = reinterpret_cast<T*>(buf.part[1]);
    const std::size_t half = buf.half;
    const auto& runs = grid_.moved();
    const std::size_t* off = grid_.moved_offset().data();
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const std::size_t b = std::max<std::size_t>(runs[k].begin, lo), e = std::min<std::size_t>(runs[k].end, hi);
      if (b >= e) continue;
      const std::size_t s = off[k] + (b - runs[k].begin);  // slot of b
      const std::size_t split = s < half ? std::min(e, b + (half - s)) : b;  // first q in the second part
      if (b < split) f(b, split, part0 + stride * s);
      if (split < e) f(split, e, part1 + stride * (s + (split - b) - half));
    }
  }
  template <class T>
  bool gather_moved(const ReorderBuffer& buf, const std::vector<T>& a, std::size_t lo, std::size_t hi) {
    static_assert(kSlot % sizeof(T) == 0);
    constexpr std::size_t stride = kSlot / sizeof(T);
    const T* const src = a.data();
    const std::uint32_t* const o = grid_.order().data();
    bool outside = false;
    for_each_moved<T>(buf, lo, hi, [&](std::size_t q0, std::size_t q1, T* t) {
      for (std::size_t q = q0; q < q1; ++q) {
        outside |= o[q] < lo || o[q] >= hi;
        t[stride * (q - q0)] = src[o[q]];
      }
    });
    return outside;
  }
  template <class T>
  void put_back_moved(const ReorderBuffer& buf, std::vector<T>& a, std::size_t lo, std::size_t hi) {
    constexpr std::size_t stride = kSlot / sizeof(T);
    T* const dst = a.data();
    for_each_moved<T>(buf, lo, hi, [&](std::size_t q0, std::size_t q1, const T* t) {
      for (std::size_t q = q0; q < q1; ++q) dst[q] = t[stride * (q - q0)];
    });
  }
  template <class T>
  void reorder(const ReorderBuffer& buf, std::vector<T>& a, std::size_t lo, std::size_t hi, bool crossing) {
    gather_moved(buf, a, lo, hi);
    if (crossing) {
#pragma omp barrier
    }
    put_back_moved(buf, a, lo, hi);
  }

 public:
  // Multiply every fluid velocity by f (the relaxation of the damping phase).
  void scale_fluid_velocity(double f) {
    for (std::size_t i = 0; i < nf_; ++i)
      for (int d = 0; d < D; ++d) P.v[d][i] *= f;
  }

  // Diagnostics -----------------------------------------------------------------------------
  double kinetic_energy() const {  // of the fluid [J, J/m in 2D]
    double e = 0;
    const std::size_t n = nf_;
#pragma omp parallel for reduction(+ : e) schedule(static) if (n > kParallelMin)
    for (std::size_t i = 0; i < n; ++i) e += 0.5 * P.m[i] * P.vel(i).squaredNorm();
    return e;
  }
  double potential_energy() const {  // m g z of the fluid
    double e = 0;
    const std::size_t n = nf_;
#pragma omp parallel for reduction(+ : e) schedule(static) if (n > kParallelMin)
    for (std::size_t i = 0; i < n; ++i) e += P.m[i] * prm.g * P.x[up_axis<D>()][i];
    return e;
  }
  double fluid_mass() const {
    double s = 0;
    for (std::size_t i = 0; i < nf_; ++i) s += P.m[i];
    return s;
  }
  double max_speed() const {
    double v2 = 0;
    const std::size_t n = nf_;
#pragma omp parallel for reduction(max : v2) schedule(static) if (n > kParallelMin)
    for (std::size_t i = 0; i < n; ++i) v2 = std::max(v2, P.vel(i).squaredNorm());
    return std::sqrt(v2);
  }
  double max_accel() const {
    double a2 = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (is_fluid(i)) {
        double s = 0;
        for (int d = 0; d < D; ++d) s += acc[d][i] * acc[d][i];
        a2 = std::max(a2, s);
      }
    return std::sqrt(a2);
  }
  double rms_speed() const {
    double v2 = 0;
    const std::size_t n = nf_;
#pragma omp parallel for reduction(+ : v2) schedule(static) if (n > kParallelMin)
    for (std::size_t i = 0; i < n; ++i) v2 += P.vel(i).squaredNorm();
    return n ? std::sqrt(v2 / n) : 0.0;
  }

  // A description of what went wrong, or nothing: NaN/Inf, a density far from rho0, a fluid
  // particle outside the domain or behind a wall plane.
  std::optional<std::string> check_state() const {
    // a parallel, vectorised scan for the first suspicious particle (branch-free: the planes
    // of the active plane walls, up to kScanPlanes of them, as normal and offset; the other
    // walls are checked particle by particle below), then the serial check of it
    constexpr int kScanPlanes = 16;
    std::array<std::array<double, D + 1>, kScanPlanes> plane;
    int planes = 0;
    bool more_walls = false;
    for (const auto& w : walls) {
      if (!w.active || w.type != AnalyticWall<D>::Type::Plane) continue;
      if (planes == kScanPlanes) {
        more_walls = true;
        break;
      }
      for (int d = 0; d < D; ++d) plane[planes][d] = w.normal[d];
      plane[planes++][D] = w.point.dot(w.normal) - 0.5 * prm.dx;
    }
    const std::size_t n = nf_;
    std::size_t first = n;
    const double rho_lo = 0.7 * prm.rho0, rho_hi = 1.3 * prm.rho0;
    const double* rho = P.rho.data();
    std::array<const double*, D> x, v;
    for (int d = 0; d < D; ++d) x[d] = P.x[d].data(), v[d] = P.v[d].data();
    constexpr std::size_t B = 256;  // particles per block: each test is one vectorised loop over it
    const std::size_t blocks = (n + B - 1) / B;
#pragma omp parallel for reduction(min : first) schedule(static) if (n > kParallelMin)
    for (std::size_t blk = 0; blk < blocks; ++blk) {
      const std::size_t b = blk * B, m = std::min(B, n - b);
      alignas(64) std::int32_t ok[B];
#pragma omp simd
      for (std::size_t l = 0; l < m; ++l) ok[l] = (rho[b + l] >= rho_lo) & (rho[b + l] <= rho_hi);  // false for NaN
      for (int d = 0; d < D; ++d) {
        const double* xd = x[d] + b;
        const double* vd = v[d] + b;
        const double lo = prm.dom_min[d], hi = prm.dom_max[d];
#pragma omp simd
        for (std::size_t l = 0; l < m; ++l) ok[l] &= (xd[l] >= lo) & (xd[l] <= hi) & (std::abs(vd[l]) <= kFiniteMax);
      }
      const double* x0 = x[0] + b;
      const double* x1 = x[1] + b;
      const double* x2 = x[D - 1] + b;
      for (int k = 0; k < planes; ++k) {
        const double n0 = plane[k][0], n1 = plane[k][1], n2 = plane[k][D - 1], off = plane[k][D];
#pragma omp simd
        for (std::size_t l = 0; l < m; ++l) {
          double s = x0[l] * n0 + x1[l] * n1 - off;
          if constexpr (D == 3) s += x2[l] * n2;
          ok[l] &= s >= 0.0;
        }
      }
      std::int32_t all = 1;
#pragma omp simd reduction(& : all)
      for (std::size_t l = 0; l < m; ++l) all &= ok[l];
      if (!all)
        for (std::size_t l = 0; l < m; ++l)
          if (!ok[l]) {
            first = std::min(first, b + l);
            break;
          }
    }
    if (more_walls)  // beyond kScanPlanes plane walls: the rest particle by particle
      for (std::size_t i = 0; i < first; ++i)
        for (const auto& w : walls)
          if (w.behind(P.pos(i), 0.5 * prm.dx)) {
            first = i;
            break;
          }
    for (std::size_t i = first; i < n; ++i) {
      bool finite = std::isfinite(P.rho[i]);
      for (int d = 0; d < D; ++d) finite = finite && std::isfinite(P.x[d][i]) && std::isfinite(P.v[d][i]);
      if (!finite)
        return fmt::format("particle {} has a non-finite position, velocity or density at t = {:.6f} s", P.id[i], time);
      const double ratio = P.rho[i] / prm.rho0;
      if (ratio < 0.7 || ratio > 1.3)
        return fmt::format("particle {} has density {:.1f} kg/m^3 ({:+.0f} % from rho0) at t = {:.6f} s: the "
                           "pressure field has blown up ({}, or raise physics.c or physics.alpha)",
                           P.id[i], P.rho[i], 100 * (ratio - 1), time,
                           prm.dt_fixed > 0 ? "reduce the fixed time.dt" : "reduce time.cfl");
      const Vec<D> r = P.pos(i);
      for (int d = 0; d < D; ++d)
        if (r[d] < prm.dom_min[d] || r[d] > prm.dom_max[d])
          return fmt::format("fluid particle {} left the domain at ({}) at t = {:.6f} s", P.id[i], fmt_vec(r), time);
      for (std::size_t w = 0; w < walls.size(); ++w)
        if (walls[w].behind(r, 0.5 * prm.dx))
          return fmt::format("fluid particle {} went through wall {} ('{}') at ({}) at t = {:.6f} s; raise "
                             "physics.D or reduce time.cfl", P.id[i], w, tag_label(walls[w].tag), fmt_vec(r), time);
    }
    return std::nullopt;
  }

  std::string tag_label(std::int32_t t) const {
    return t >= 0 && t < static_cast<std::int32_t>(tag_names.size()) ? tag_names[t] : "untagged";
  }
  static std::string fmt_vec(const Vec<D>& r) {
    std::string s;
    for (int d = 0; d < D; ++d) s += fmt::format("{}{:.4f}", d ? ", " : "", r[d]);
    return s;
  }

  // Bytes held by the particle arrays, the rates and the neighbour grids.
  std::size_t memory_bytes() const {
    std::size_t b = 0;
    auto add = [&](const auto& v) { b += v.capacity() * sizeof(typename std::decay_t<decltype(v)>::value_type); };
    for (int d = 0; d < D; ++d) {
      add(P.x[d]); add(P.v[d]); add(acc[d]); add(xsph[d]); add(xsph_new_[d]);
    }
    add(P.rho); add(P.p); add(P.m); add(P.kind); add(P.tag); add(P.id); add(drho); add(chunk_force_);
    return b + osc_.memory_bytes() + scratch_.capacity() + grid_.memory_bytes() + bgrid_.memory_bytes() + body_grid_.memory_bytes();
  }

 private:
  Kernel kernel_;
  LinearEOS eos_;
  RepulsiveForce rep_;
  SortedCells<D> grid_;   // fluid particles, which are kept in its cell order
  CellList<D> bgrid_;     // fixed boundary particles (cell edge r0)
  CellList<D> body_grid_; // body particles (cell edge r0)
  std::array<std::vector<float>, D> xsph_new_;
  static constexpr std::size_t kSlot = 8;  // bytes per element in the reorder's buffer, whatever its type
  std::vector<std::byte> scratch_;  // the reorder's buffer where xsph_new_ cannot hold it (reorder_buffer())
  std::vector<NeighbourFilter<D>> filters_;  // one per thread (filter())
  CellSchedule schedule_;                     // the cells of the pair passes among the threads
  std::vector<Vec<D>> chunk_force_;           // eq. (8) per chunk of cells and boundary group
  DensityOscillation osc_;          // density-change record of the fluid, in particle order
  OscillationStep osc_step_;        // what the last drift found in it
  double end_vmax2_ = 0;            // largest fluid |v|^2 at the end of the last step
  std::size_t nf_ = 0;              // fluid particles: indices 0..nf_)
  std::size_t nstatic_ = 0;         // fixed boundary particles nf_..nstatic_), body particles after
  double m_fluid_ = 0.0;            // the mass of every fluid particle, if uniform_mass_
  bool uniform_mass_ = false;

  void resize() {
    for (int d = 0; d < D; ++d) {
      acc[d].assign(nf_, 0.0f);
      xsph[d].assign(nf_, 0.0f);
      xsph_new_[d].assign(nf_, 0.0f);
    }
    drho.assign(nf_, 0.0f);
    osc_.reset(nf_);
    osc_step_ = {};
    tag_force.assign(tag_names.size(), Vec<D>::Zero());
    // one fluid mass for all (a lattice fill): the pair loops then need not gather m_j
    m_fluid_ = nf_ > 0 ? P.m[0] : 0.0;
    uniform_mass_ = std::all_of(P.m.begin(), P.m.begin() + nf_, [&](double m) { return m == m_fluid_; });
  }

  // The pair loops below run, for each fluid particle i of a cell, over the contiguous ranges
  // of the grid rows around it (particles sorted by cell), including i itself (whose terms are
  // zero: r_ij = 0, v_ij = 0) and candidates beyond 2h (the kernel and its gradient are exactly
  // zero there). Branch-free bodies, so that the compiler vectorises them (omp simd).

  // Cells per chunk of the pair passes (solver/cell_schedule.hpp): about 256 chunks, the unit of
  // work stealing and of the boundary-group force sums; the same for any thread count.
  std::size_t pass_chunk() const { return std::max<std::size_t>(64, grid_.cells() / 256); }

  // The calling thread's neighbour filter: kept between passes, so that its index buffer is
  // allocated once, not in every pass of every step.
  NeighbourFilter<D>& filter() { return filters_[static_cast<std::size_t>(omp_get_thread_num())]; }
  // Before the parallel region of a pair pass: a filter per thread, and the cells shared out.
  void prepare_pass() {
    const int nt = nf_ > kParallelMin ? omp_get_max_threads() : 1;
    if (filters_.size() < static_cast<std::size_t>(omp_get_max_threads()))
      filters_.resize(static_cast<std::size_t>(omp_get_max_threads()));
    schedule_.plan(grid_.cells(), nf_, [&](std::size_t c) { return grid_.begin(c); }, nt, pass_chunk());
  }

  // The loop of the pair passes, called inside their parallel region by every thread: body(i,
  // rows, k) for every fluid particle i, in cell order, with the grid rows around its cell and
  // the chunk k of cells it is in; each thread sweeps its own run of chunks, then helps with the
  // others' (CellSchedule). No barrier at the end (the parallel region's).
  template <class Body>
  void for_each_fluid(Body&& body) {
    schedule_.run([&](std::size_t c0, std::size_t c1, std::size_t k) {
      for (std::size_t c = c0; c < c1; ++c) {
        const std::uint32_t b = grid_.begin(c), e = grid_.end(c);
        if (b == e) continue;
        const auto rows = grid_.neighbour_rows(c);
        for (std::uint32_t i = b; i < e; ++i) body(i, rows, k);
      }
    });
  }

  // XSPH correction of eq. (2), vbar_i - v_i = -eps sum_j m_j / rho_i (v_i - v_j) W_ij, into
  // xsph_new_; and continuity, eq. (3), drho_i/dt = sum_j m_j (vbar_i - vbar_j) . grad_i W_ij,
  // with the XSPH velocities of the last evaluation; plus, if physics.delta > 0, the density
  // diffusion of delta-SPH.
  void xsph_continuity_pass() {
    if (prm.delta > 0)
      uniform_mass_ ? xsph_continuity<true, true>() : xsph_continuity<true, false>();
    else
      uniform_mass_ ? xsph_continuity<false, true>() : xsph_continuity<false, false>();
  }

  template <bool Delta, bool UniformMass>
  void xsph_continuity() {
    constexpr int up = up_axis<D>();
    const double dcoef = 2.0 * prm.delta * prm.h * prm.c;    // delta-SPH
    const double rho_h = prm.rho0 * prm.g / (prm.c * prm.c);  // hydrostatic density gradient
    const double eta2 = 0.01 * prm.h * prm.h;
    const double* X0 = P.x[0].data(); const double* X1 = P.x[1].data(); const double* X2 = P.x[D - 1].data();
    const double* V0 = P.v[0].data(); const double* V1 = P.v[1].data(); const double* V2 = P.v[D - 1].data();
    const float* W0 = xsph[0].data(); const float* W1 = xsph[1].data(); const float* W2 = xsph[D - 1].data();
    const double* R = P.rho.data();
    const double* M = P.m.data();
    const double m0 = m_fluid_;
    float* O0 = xsph_new_[0].data(); float* O1 = xsph_new_[1].data(); float* O2 = xsph_new_[D - 1].data();
    float* DR = drho.data();
    const Kernel K = kernel_;
    const double eps = prm.epsilon;
    const double* const X[3] = {X0, X1, X2};
    const double h2max = 4.0 * prm.h * prm.h;
    prepare_pass();
#pragma omp parallel if (nf_ > kParallelMin)
    {
    NeighbourFilter<D>& near = filter();
    for_each_fluid([&](std::uint32_t i, const auto& rows, std::size_t) __attribute__((always_inline)) {
      const double xi0 = X0[i], xi1 = X1[i], xi2 = X2[i];
      const double xi[3] = {xi0, xi1, xi2};
      const double vi0 = V0[i], vi1 = V1[i], vi2 = V2[i];
      const double bi0 = vi0 + W0[i], bi1 = vi1 + W1[i], bi2 = vi2 + W2[i];
      const double rhoi = R[i];
      alignas(64) double s0[kLanes] = {}, s1[kLanes] = {}, s2[kLanes] = {}, dr[kLanes] = {};
      near.run(rows, X, xi, h2max, i, [&](std::size_t j, int l) __attribute__((always_inline)) {
        const double d0 = xi0 - X0[j], d1 = xi1 - X1[j], d2 = D == 3 ? xi2 - X2[j] : 0.0;
        const double r2 = d0 * d0 + d1 * d1 + d2 * d2;
        const double r = std::sqrt(r2);
        const double mj = UniformMass ? m0 : M[j];
        const double mw = mj * K.W(r);
        const double mF = mj * K.dW_over_r(r);
        s0[l] += mw * (vi0 - V0[j]);
        s1[l] += mw * (vi1 - V1[j]);
        if constexpr (D == 3) s2[l] += mw * (vi2 - V2[j]);
        double vb = (bi0 - V0[j] - W0[j]) * d0 + (bi1 - V1[j] - W1[j]) * d1;
        if constexpr (D == 3) vb += (bi2 - V2[j] - W2[j]) * d2;
        double sum = mF * vb;
        if constexpr (Delta) {  // psi_ij . grad_i W_ij, psi_ij = 2 (rho_j - rho_i - hydrostatic) r_ji / r^2
          const double drho_ij = R[j] - rhoi - rho_h * (up == 2 ? d2 : d1);
          sum -= dcoef * (mF / R[j]) * drho_ij * r2 / (r2 + eta2);
        }
        dr[l] += sum;
      });
      const double f = -eps / rhoi;
      O0[i] = static_cast<float>(f * lane_sum(s0));
      O1[i] = static_cast<float>(f * lane_sum(s1));
      if constexpr (D == 3) O2[i] = static_cast<float>(f * lane_sum(s2));
      DR[i] = static_cast<float>(lane_sum(dr));
    });
    }
  }

  // Momentum: eq. (1) with the viscosity of eq. (5) and the repulsive force of eq. (6) from
  // boundary particles and analytic walls; the reaction on each boundary group is eq. (8).
  void force_pass() {
    if (uniform_mass_)
      force_pass_impl<true>();
    else
      force_pass_impl<false>();
  }
  template <bool UniformMass>
  void force_pass_impl() {
    constexpr int up = up_axis<D>();
    const double h2max = 4.0 * prm.h * prm.h;
    const double r02 = prm.r0 * prm.r0;
    const ArtificialViscosity visc{alpha, prm.c, prm.h};
    const std::size_t ntag = tag_names.size();
    std::int64_t pairs = 0;
    const double* X0 = P.x[0].data(); const double* X1 = P.x[1].data(); const double* X2 = P.x[D - 1].data();
    const double* V0 = P.v[0].data(); const double* V1 = P.v[1].data(); const double* V2 = P.v[D - 1].data();
    const double* R = P.rho.data();
    const double* Pp = P.p.data();
    const double* M = P.m.data();
    const double m0 = m_fluid_;
    const Kernel K = kernel_;
    const bool boundary = nstatic_ > nf_, body = P.size() > nstatic_;
    prepare_pass();
    // eq. (8) per chunk of cells, added up in chunk order below: the same bits on any number of
    // threads
    chunk_force_.assign(schedule_.chunks() * ntag, Vec<D>::Zero());
    Vec<D>* const CF = chunk_force_.data();
#pragma omp parallel reduction(+ : pairs) if (nf_ > kParallelMin)
    {
      NeighbourFilter<D>& near = filter();
      const double* const X[3] = {X0, X1, X2};
      for_each_fluid([&](std::uint32_t i, const auto& rows, std::size_t chunk) __attribute__((always_inline)) {
        Vec<D>* const local = CF + chunk * ntag;
        const double xi0 = X0[i], xi1 = X1[i], xi2 = X2[i];
        const double xi[3] = {xi0, xi1, xi2};
        const double vi0 = V0[i], vi1 = V1[i], vi2 = V2[i];
        const double rhoi = R[i], pi_ = Pp[i] / (rhoi * rhoi);
        alignas(64) double a0[kLanes] = {}, a1[kLanes] = {}, a2[kLanes] = {};
        const std::size_t found = near.run(rows, X, xi, h2max, i, [&](std::size_t j, int l) __attribute__((always_inline)) {
          const double d0 = xi0 - X0[j], d1 = xi1 - X1[j], d2 = D == 3 ? xi2 - X2[j] : 0.0;
          const double r2 = d0 * d0 + d1 * d1 + d2 * d2;
          const double r = std::sqrt(r2);
          const double F = K.dW_over_r(r);
          double vr = (vi0 - V0[j]) * d0 + (vi1 - V1[j]) * d1;
          if constexpr (D == 3) vr += (vi2 - V2[j]) * d2;
          const double rhoj = R[j];
          const double Pi = visc.pi(vr, r2, rhoi, rhoj);  // eq. (5)
          const double coef = (UniformMass ? m0 : M[j]) * (pi_ + Pp[j] / (rhoj * rhoj) + Pi) * F;
          a0[l] -= coef * d0;
          a1[l] -= coef * d1;
          if constexpr (D == 3) a2[l] -= coef * d2;
        });
        pairs += static_cast<std::int64_t>(found) - 1;  // not i itself
        Vec<D> a;
        a[0] = lane_sum(a0);
        a[1] = lane_sum(a1);
        if constexpr (D == 3) a[2] = lane_sum(a2);
        a[up] -= prm.g;
        const Vec<D> ri = P.pos(i);
        auto repel = [&](std::uint32_t j) {
          Vec<D> rij;
          for (int d = 0; d < D; ++d) rij[d] = ri[d] - P.x[d][j];
          const double r2 = rij.squaredNorm();
          if (r2 >= r02) return;
          const double r = std::sqrt(r2);
          const Vec<D> f = (rep_.magnitude(r) / r) * rij;  // eq. (6), n = rij / r
          a += f;
          if (P.tag[j] >= 0) local[P.tag[j]] -= M[i] * f;  // eq. (8)
        };
        if (boundary) bgrid_.for_each_near(ri, repel);
        if (body) body_grid_.for_each_near(ri, repel);
        for (const auto& w : walls) {
          if (!w.active) continue;
          Vec<D> nrm;
          const double dist = w.distance(ri, nrm);
          if (dist >= prm.r0) continue;
          const Vec<D> f = rep_.magnitude(dist) * nrm;
          a += f;
          if (w.tag >= 0) local[w.tag] -= M[i] * f;
        }
        for (int d = 0; d < D; ++d) acc[d][i] = static_cast<float>(a[d]);
      });
    }
    std::vector<Vec<D>>& tf = tag_force;
    std::fill(tf.begin(), tf.end(), Vec<D>::Zero());
    for (std::size_t k = 0; k < schedule_.chunks(); ++k)
      for (std::size_t t = 0; t < ntag; ++t) tf[t] += CF[k * ntag + t];
    pair_count = pairs;
    for (auto& b : bodies) b.force = b.tag >= 0 ? tf[b.tag] : Vec<D>::Zero();
  }
};

}  // namespace sph
