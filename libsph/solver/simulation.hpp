#pragma once
// The weakly-compressible SPH solver of Section 2: equations (1)-(6) with leapfrog
// (kick-drift-kick) time stepping, on particles sorted by cell. One template for 2D and 3D,
// and for any kernel with W(r) and dW_over_r(r).
#include <cmath>
#include <optional>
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
#include "solver/solver_params.hpp"

namespace sph {

template <int D, class Kernel>
class Simulation {
 public:
  // Below this many particles the loops run on one thread: the work per loop is then smaller
  // than the cost of waking and joining threads (measured: 1600 particles ran 3x slower on 2
  // threads than on 1 when the second core was busy).
  static constexpr std::size_t kParallelMin = 4096;
  Particles<D> P;
  std::vector<AnalyticWall<D>> walls;
  SolverParams<D> prm;
  std::vector<std::string> tag_names;
  std::vector<RigidBody<D>> bodies;

  double time = 0.0;       // simulated time [s]
  std::int64_t steps = 0;  // steps taken
  double alpha;            // current viscosity coefficient (raised in the damping phase)

  // Rates at the current state.
  std::array<std::vector<double>, D> acc, xsph;  // dv/dt (eq. 1), XSPH correction (eq. 2)
  std::vector<double> drho;                      // drho/dt (eq. 3)
  std::vector<Vec<D>> tag_force;                 // fluid force on each boundary group (eq. 8) [N, N/m in 2D]
  std::int64_t pair_count = 0;                   // fluid-fluid pairs within 2h in the last evaluation (each once per particle)

  // Wall-clock seconds per phase, accumulated.
  double t_neigh = 0, t_force = 0, t_integrate = 0;

  Simulation(Particles<D> particles, std::vector<AnalyticWall<D>> w, SolverParams<D> p, std::vector<std::string> tags,
             std::vector<RigidBody<D>> b = {})
      : P(std::move(particles)), walls(std::move(w)), prm(p), tag_names(std::move(tags)), bodies(std::move(b)),
        alpha(p.alpha),
        kernel_(p.h), eos_(p.c, p.rho0), rep_{p.D_rep, p.r0} {
    resize();
    for (std::size_t i = 0; i < P.size(); ++i) P.p[i] = is_fluid(i) ? eos_.pressure(P.rho[i]) : 0.0;
    sort_particles();
    compute_rates();
  }

  bool is_fluid(std::size_t i) const { return P.kind[i] == static_cast<std::uint8_t>(Kind::Fluid); }
  const Kernel& kernel() const { return kernel_; }
  const LinearEOS& eos() const { return eos_; }

  // Largest stable step: CFL and force conditions (Monaghan 1994), or the fixed step.
  double stable_dt() const {
    if (prm.dt_fixed > 0) return prm.dt_fixed;
    double vmax2 = 0, amax2 = 0;
    const std::size_t n = P.size();
#pragma omp parallel for reduction(max : vmax2, amax2) schedule(static) if (n > kParallelMin)
    for (std::size_t i = 0; i < n; ++i) {
      if (!is_fluid(i)) continue;
      double v2 = 0, a2 = 0;
      for (int d = 0; d < D; ++d) {
        v2 += P.v[d][i] * P.v[d][i];
        a2 += acc[d][i] * acc[d][i];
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
    const std::size_t n = P.size();
#pragma omp parallel for schedule(static) if (n > kParallelMin)
    for (std::size_t i = 0; i < n; ++i) {
      if (!is_fluid(i)) continue;
      for (int d = 0; d < D; ++d) P.v[d][i] += 0.5 * dt * acc[d][i];
    }
    for (auto& b : bodies)
      if (b.moving()) b.vel += 0.5 * dt * b.accel(prm.g);
    t_integrate += omp_get_wtime() - t0;
    // XSPH and continuity at x(n) with v(n+1/2), on the neighbour grid of x(n)
    t0 = omp_get_wtime();
    xsph_continuity_pass();
    std::swap(xsph, xsph_new_);
    t_force += omp_get_wtime() - t0;
    t0 = omp_get_wtime();
#pragma omp parallel for schedule(static) if (n > kParallelMin)
    for (std::size_t i = 0; i < n; ++i) {
      if (!is_fluid(i)) continue;
      P.rho[i] += dt * drho[i];
      P.p[i] = eos_.pressure(P.rho[i]);
      for (int d = 0; d < D; ++d) P.x[d][i] += dt * (P.v[d][i] + xsph[d][i]);
    }
    move_bodies(dt);
    t_integrate += omp_get_wtime() - t0;
    ++steps;
    time += dt;
    if (steps % prm.sort_interval == 0) sort_particles();
    t0 = omp_get_wtime();
    cells_.build(P.x, P.size(), 2.0 * prm.h);
    t_neigh += omp_get_wtime() - t0;
    t0 = omp_get_wtime();
    force_pass();
    t_force += omp_get_wtime() - t0;
    t0 = omp_get_wtime();
#pragma omp parallel for schedule(static) if (n > kParallelMin)
    for (std::size_t i = 0; i < n; ++i) {
      if (!is_fluid(i)) continue;
      for (int d = 0; d < D; ++d) P.v[d][i] += 0.5 * dt * acc[d][i];
    }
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
    while (first < P.size() && (!is_fluid(first) || !pred(first))) ++first;
    if (first == P.size()) return 0;
    std::vector<std::uint32_t> keep(first);
    for (std::size_t i = 0; i < first; ++i) keep[i] = static_cast<std::uint32_t>(i);
    for (std::size_t i = first + 1; i < P.size(); ++i)
      if (!is_fluid(i) || !pred(i)) keep.push_back(static_cast<std::uint32_t>(i));
    const std::size_t removed = P.size() - keep.size();
    P.permute(keep);  // the kept indices in order: a compaction
    for (int d = 0; d < D; ++d) {
      gather(acc[d], keep);
      gather(xsph[d], keep);
      xsph_new_[d].resize(keep.size());
    }
    gather(drho, keep);
    cells_.build(P.x, P.size(), 2.0 * prm.h);
    return removed;
  }

  // Rebuild the neighbour grid and evaluate the rates at the current state (start of a run,
  // or after a change of viscosity).
  void compute_rates() {
    double t0 = omp_get_wtime();
    cells_.build(P.x, P.size(), 2.0 * prm.h);
    t_neigh += omp_get_wtime() - t0;
    t0 = omp_get_wtime();
    xsph_continuity_pass();
    std::swap(xsph, xsph_new_);
    force_pass();
    t_force += omp_get_wtime() - t0;
  }

 private:
  // Drift of the rigid bodies and their particles by dt V(n+1/2).
  void move_bodies(double dt) {
    for (auto& b : bodies) {
      if (!b.moving()) continue;
      const Vec<D> dxb = dt * b.vel;
      b.pos += dxb;
      const std::size_t n = P.size();
      for (std::size_t i = 0; i < n; ++i)
        if (P.kind[i] == static_cast<std::uint8_t>(Kind::Body) && P.tag[i] == b.tag)
          for (int d = 0; d < D; ++d) P.x[d][i] += dxb[d];
    }
  }
  void set_body_particle_velocities() {
    if (bodies.empty()) return;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.kind[i] != static_cast<std::uint8_t>(Kind::Body)) continue;
      for (const auto& b : bodies)
        if (P.tag[i] == b.tag)
          for (int d = 0; d < D; ++d) P.v[d][i] = b.vel[d];
    }
  }

 public:

  // Reorder the particle arrays by cell so that neighbours sit close in memory.
  void sort_particles() {
    const double t0 = omp_get_wtime();
    cells_.build(P.x, P.size(), 2.0 * prm.h);
    const auto& order = cells_.order();
    P.permute(order);
    for (int d = 0; d < D; ++d) {
      gather(acc[d], order);
      gather(xsph[d], order);
    }
    t_neigh += omp_get_wtime() - t0;
  }

  // Multiply every fluid velocity by f (the relaxation of the damping phase).
  void scale_fluid_velocity(double f) {
    for (std::size_t i = 0; i < P.size(); ++i)
      if (is_fluid(i))
        for (int d = 0; d < D; ++d) P.v[d][i] *= f;
  }

  // Diagnostics -----------------------------------------------------------------------------
  double kinetic_energy() const {  // of the fluid [J, J/m in 2D]
    double e = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (is_fluid(i)) e += 0.5 * P.m[i] * P.vel(i).squaredNorm();
    return e;
  }
  double potential_energy() const {  // m g z of the fluid
    double e = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (is_fluid(i)) e += P.m[i] * prm.g * P.x[up_axis<D>()][i];
    return e;
  }
  double fluid_mass() const {
    double s = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (is_fluid(i)) s += P.m[i];
    return s;
  }
  double max_speed() const {
    double v2 = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (is_fluid(i)) v2 = std::max(v2, P.vel(i).squaredNorm());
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
    std::size_t k = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (is_fluid(i)) {
        v2 += P.vel(i).squaredNorm();
        ++k;
      }
    return k ? std::sqrt(v2 / k) : 0.0;
  }

  // A description of what went wrong, or nothing: NaN/Inf, a density far from rho0, a fluid
  // particle outside the domain or behind a wall plane.
  std::optional<std::string> check_state() const {
    const std::size_t n = P.size();
    for (std::size_t i = 0; i < n; ++i) {
      if (!is_fluid(i)) continue;
      bool finite = std::isfinite(P.rho[i]);
      for (int d = 0; d < D; ++d) finite = finite && std::isfinite(P.x[d][i]) && std::isfinite(P.v[d][i]);
      if (!finite)
        return fmt::format("particle {} has a non-finite position, velocity or density at t = {:.6f} s", P.id[i], time);
      const double ratio = P.rho[i] / prm.rho0;
      if (ratio < 0.7 || ratio > 1.3)
        return fmt::format("particle {} has density {:.1f} kg/m^3 ({:+.0f} % from rho0) at t = {:.6f} s: the "
                           "pressure field has blown up (reduce time.cfl, or raise physics.c or physics.alpha)",
                           P.id[i], P.rho[i], 100 * (ratio - 1), time);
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

  std::size_t memory_bytes() const {
    std::size_t per = (4 * D + 3) * sizeof(double) + 1 + 4 + 8;  // particles
    per += (3 * D + 1) * sizeof(double);                            // rates
    return per * P.size() + cells_.memory_bytes();
  }

 private:
  Kernel kernel_;
  LinearEOS eos_;
  RepulsiveForce rep_;
  CellList<D> cells_;
  std::array<std::vector<double>, D> xsph_new_;

  void resize() {
    const std::size_t n = P.size();
    for (int d = 0; d < D; ++d) {
      acc[d].assign(n, 0.0);
      xsph[d].assign(n, 0.0);
      xsph_new_[d].assign(n, 0.0);
    }
    drho.assign(n, 0.0);
    tag_force.assign(tag_names.size(), Vec<D>::Zero());
  }

  // XSPH correction of eq. (2), vbar_i - v_i = -eps sum_j m_j / rho_i (v_i - v_j) W_ij, into
  // xsph_new_; and continuity, eq. (3), drho_i/dt = sum_j m_j (vbar_i - vbar_j) . grad_i W_ij,
  // with the XSPH velocities of the last evaluation.
  void xsph_continuity_pass() {
    const std::size_t n = P.size();
    const double h2max = 4.0 * prm.h * prm.h;
    const double dcoef = 2.0 * prm.delta * prm.h * prm.c;                // delta-SPH
    const double rho_h = prm.rho0 * prm.g / (prm.c * prm.c);              // hydrostatic density gradient
#pragma omp parallel for schedule(dynamic, 256) if (n > kParallelMin)
    for (std::size_t i = 0; i < n; ++i) {
      if (!is_fluid(i)) continue;
      const Vec<D> ri = P.pos(i), vi = P.vel(i);
      const double rhoi = P.rho[i];
      Vec<D> vbi;
      for (int d = 0; d < D; ++d) vbi[d] = vi[d] + xsph[d][i];
      Vec<D> s = Vec<D>::Zero();
      double dr = 0;
      cells_.for_each_candidate(i, [&](std::uint32_t j) {
        if (j == i || !is_fluid(j)) return;
        Vec<D> rij;
        for (int d = 0; d < D; ++d) rij[d] = ri[d] - P.x[d][j];
        const double r2 = rij.squaredNorm();
        if (r2 >= h2max) return;
        const double r = std::sqrt(r2);
        Vec<D> vij, vbij;
        for (int d = 0; d < D; ++d) {
          vij[d] = vi[d] - P.v[d][j];
          vbij[d] = vbi[d] - (P.v[d][j] + xsph[d][j]);
        }
        s += (P.m[j] * kernel_.W(r)) * vij;
        const double F = kernel_.dW_over_r(r);
        dr += P.m[j] * F * vbij.dot(rij);
        if (dcoef > 0) {  // psi_ij . grad_i W_ij with psi_ij = 2 (rho_j - rho_i - hydrostatic) r_ji / r^2
          const double drho_ij = P.rho[j] - rhoi - rho_h * rij[up_axis<D>()];
          dr -= dcoef * (P.m[j] / P.rho[j]) * drho_ij * F * r2 / (r2 + 0.01 * prm.h * prm.h);
        }
      });
      s *= -prm.epsilon / P.rho[i];
      for (int d = 0; d < D; ++d) xsph_new_[d][i] = s[d];
      drho[i] = dr;
    }
  }

  // Momentum: eq. (1) with the viscosity of eq. (5) and the repulsive force of eq. (6); the
  // reaction on each boundary group is eq. (8).
  void force_pass() {
    const std::size_t n = P.size();
    const double h2max = 4.0 * prm.h * prm.h;
    const ArtificialViscosity visc{alpha, prm.c, prm.h};
    const std::size_t ntag = tag_names.size();
    std::vector<Vec<D>> tf(ntag, Vec<D>::Zero());
    std::int64_t pairs = 0;
    Vec<D> gvec = Vec<D>::Zero();
    gvec[up_axis<D>()] = -prm.g;
#pragma omp parallel reduction(+ : pairs) if (n > kParallelMin)
    {
      std::vector<Vec<D>> local(ntag, Vec<D>::Zero());
#pragma omp for schedule(dynamic, 256)
      for (std::size_t i = 0; i < n; ++i) {
        if (!is_fluid(i)) continue;
        const Vec<D> ri = P.pos(i), vi = P.vel(i);
        const double rhoi = P.rho[i], pi_ = P.p[i] / (rhoi * rhoi);
        Vec<D> a = gvec;
        cells_.for_each_candidate(i, [&](std::uint32_t j) {
          if (j == i) return;
          Vec<D> rij;
          for (int d = 0; d < D; ++d) rij[d] = ri[d] - P.x[d][j];
          const double r2 = rij.squaredNorm();
          if (r2 >= h2max) return;
          if (is_fluid(j)) {
            ++pairs;
            const double r = std::sqrt(r2);
            const Vec<D> gradW = kernel_.dW_over_r(r) * rij;
            Vec<D> vij;
            for (int d = 0; d < D; ++d) vij[d] = vi[d] - P.v[d][j];
            const double rhoj = P.rho[j];
            const double Pi = visc.pi(vij.dot(rij), r2, rhoi, rhoj);
            a -= (P.m[j] * (pi_ + P.p[j] / (rhoj * rhoj) + Pi)) * gradW;
          } else if (r2 < prm.r0 * prm.r0) {
            const double r = std::sqrt(r2);
            const Vec<D> f = (rep_.magnitude(r) / r) * rij;  // eq. (6), n = rij / r
            a += f;
            if (P.tag[j] >= 0) local[P.tag[j]] -= P.m[i] * f;  // eq. (8)
          }
        });
        for (const auto& w : walls) {
          if (!w.active) continue;
          Vec<D> nrm;
          const double dist = w.distance(ri, nrm);
          if (dist >= prm.r0) continue;
          const Vec<D> f = rep_.magnitude(dist) * nrm;
          a += f;
          if (w.tag >= 0) local[w.tag] -= P.m[i] * f;
        }
        for (int d = 0; d < D; ++d) acc[d][i] = a[d];
      }
#pragma omp critical
      for (std::size_t t = 0; t < ntag; ++t) tf[t] += local[t];
    }
    tag_force = tf;
    pair_count = pairs;
    for (auto& b : bodies) b.force = b.tag >= 0 ? tf[b.tag] : Vec<D>::Zero();
  }
};

}  // namespace sph
