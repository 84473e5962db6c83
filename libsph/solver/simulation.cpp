// The solver's set-up and its rate evaluation (simulation.hpp).
#include "solver/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <omp.h>

#include "body/body_motion.hpp"
#include "boundary/repulsive_force.hpp"
#include "parallel/group_sums.hpp"
#include "solver/stable_step.hpp"

namespace sph {

template <int D>
Simulation<D>::Simulation(Particles<D> particles, std::vector<AnalyticWall<D>> walls, SolverParams<D> p,
                          std::vector<std::string> tags, std::vector<RigidBody<D>> bodies, const Comm* comm,
                          std::vector<std::uint8_t> halo)
    : eos_(p.c, p.rho0),
      passes_(rate_passes<D>(p.kernel)),
      boundary_(RepulsiveForce{p.D_rep, p.r0}),
      walls_model_(this->walls, RepulsiveForce{p.D_rep, p.r0}) {
  this->P = std::move(particles);
  this->walls = std::move(walls);
  this->prm = p;
  this->scheme_ = p.scheme;
  this->tag_names = std::move(tags);
  this->bodies = std::move(bodies);
  this->alpha = p.alpha;
  this->comm = comm;
  this->halo = std::move(halo);
  if (p.boundary == BoundaryKind::Dummy) dummy_.enable(2.0 * p.h);
  if (p.mirror.on()) {
    if (p.mirror.axis >= D || p.mirror.axis == up_axis<D>())
      throw std::invalid_argument("symmetry plane: its normal must be a horizontal axis");
    ghosts_.plane = p.mirror;
  }
  loop_.set_mirror(&this->prm.mirror);
  wall_loop_.set_mirror(&this->prm.mirror);
  fluid_first();
  resize();
  auto& P = this->P;
  for (std::size_t i = 0; i < P.size(); ++i) P.p[i] = this->is_fluid(i) ? eos_.pressure(P.rho[i]) : 0.0;
  hydrostatic_inflows();
  build_boundary_grid();
  find_body_walls();
  compute_rates();
}

// The analytic walls that carry a body's tag are its faces: they move with it.
template <int D>
void Simulation<D>::find_body_walls() {
  body_walls_.clear();
  for (std::size_t k = 0; k < this->walls.size(); ++k)
    for (std::size_t b = 0; b < this->bodies.size(); ++b)
      if (this->walls[k].tag == this->bodies[b].tag)
        body_walls_.push_back({k, b, this->walls[k].point - this->bodies[b].pos});
}

template <int D>
void Simulation<D>::sync_body_walls() {
  for (const auto& w : body_walls_) this->walls[w.wall].point = this->bodies[w.body].pos + w.offset;
}

template <int D>
double Simulation<D>::stable_dt() const {
  return stable_step(*this);
}

template <int D>
RateInputs<D> Simulation<D>::rate_inputs() {
  loop_.count_only(this->halo.empty() ? nullptr : this->halo.data());  // (a distributed run's own particles)
  return {*this, loop_, boundary_, walls_model_, dummy_, wall_loop_, tag_accel_, xsph_new_, uniform_mass_, m_fluid_,
          this->prm.mirror.on() ? &ghosts_ : nullptr};
}

template <int D>
void Simulation<D>::xsph_continuity_pass() {
  if (this->prm.mirror.on()) ghosts_.refresh(this->P, &this->xsph[this->prm.mirror.axis]);
  RateInputs<D> in = rate_inputs();
  passes_.xsph_continuity(in);
}

template <int D>
void Simulation<D>::momentum_pass() {
  set_wall_accelerations();
  if (this->prm.mirror.on()) ghosts_.refresh(this->P, nullptr);
  RateInputs<D> in = rate_inputs();
  passes_.momentum(in);
  bodies_from_forces();
}

template <int D>
void Simulation<D>::all_rates_pass() {
  set_wall_accelerations();
  if (this->prm.mirror.on()) ghosts_.refresh(this->P, &this->xsph[this->prm.mirror.axis]);
  RateInputs<D> in = rate_inputs();
  passes_.all(in);
  std::swap(this->xsph, xsph_new_);
  bodies_from_forces();
}

// The accelerations of the moving bodies' dummy walls (wall_pressure.hpp).
template <int D>
void Simulation<D>::set_wall_accelerations() {
  if (!dummy_.on() || this->bodies.empty()) return;
  tag_accel_.assign(this->tag_names.size(), Vec<D>::Zero());
  for (const auto& b : this->bodies)
    if (b.tag >= 0 && b.moving()) tag_accel_[b.tag] = b.accel(this->prm.g);
}

// The bodies' forces from the groups' (eq. 8), and the hinged bodies' moments.
template <int D>
void Simulation<D>::bodies_from_forces() {
  if (this->comm) {  // (its wait for the other ranks is not the passes' time: the load balance reads that)
    const double t0 = omp_get_wtime();
    this->tag_force = group_sums_of_all_ranks(loop_.exact_group_sums(), *this->comm);
    const double wait = omp_get_wtime() - t0;
    this->timing.forces -= wait;
    this->timing.exchange += wait;
  }
  for (auto& b : this->bodies) b.force = b.tag >= 0 ? this->tag_force[b.tag] : Vec<D>::Zero();
  body_moments();
}

// The moment about its hinge of the fluid force on each hinged body: eq. (6) between each of its
// particles and the fluid within r0 (found on the fluid grid), the reaction taken about the hinge
// (the repulsive particles only: the case builder allows a hinged body no other boundary).
template <int D>
void Simulation<D>::body_moments() {
  const auto hinged = [](const auto& b) { return b.motion && b.motion->hinge() && b.tag >= 0; };
  if (std::none_of(this->bodies.begin(), this->bodies.end(), hinged)) return;  // every step: no allocation
  std::vector<int> body_of(this->tag_names.size(), -1);
  bool any = false;
  for (std::size_t k = 0; k < this->bodies.size(); ++k) {
    auto& b = this->bodies[k];
    if (!b.motion || !b.motion->hinge() || b.tag < 0) continue;
    b.moment = 0.0;
    body_of[b.tag] = static_cast<int>(k);
    any = true;
  }
  if (!any) return;
  const auto& P = this->P;
  const RepulsiveForce rep{this->prm.D_rep, this->prm.r0};
  const double r02 = rep.r0 * rep.r0;
  for (std::size_t j = this->nstatic; j < P.size(); ++j) {
    const int k = P.tag[j] >= 0 ? body_of[P.tag[j]] : -1;
    if (k < 0) continue;
    auto& b = this->bodies[k];
    const Vec<D> xj = P.pos(j);
    for (const auto& r : loop_.grid().rows_near(xj.data()))
      for (std::uint32_t i = r.begin; i < r.end; ++i) {
        const Vec<D> rij = P.pos(i) - xj;
        const double r2 = rij.squaredNorm();
        if (r2 >= r02) continue;
        const double d = std::sqrt(r2);
        b.moment += b.motion->hinge()->moment(xj, Vec<D>(-P.m[i] * (rep.magnitude(d) / d) * rij));  // the reaction on j
      }
  }
}

template <int D>
void Simulation<D>::compute_rates() {
  sort_particles();
  const double t0 = omp_get_wtime();
  if (this->scheme_ == TimeScheme::Verlet) {
    all_rates_pass();
  } else {
    xsph_continuity_pass();
    std::swap(this->xsph, xsph_new_);
    momentum_pass();
  }
  hold_open_xsph();
  hold_open_motion(0.0);
  this->timing.forces += omp_get_wtime() - t0;
}

// The Verlet scheme's step before: the current state (none with the leapfrog).
template <int D>
void Simulation<D>::start_history() {
  const bool on = this->scheme_ == TimeScheme::Verlet;
  const std::size_t nf = on ? this->nf : 0;
  for (int d = 0; d < D; ++d)
    this->dv_prev[d].assign(nf, 0.0f);
  this->drho_prev.assign(nf, 0.0f);
  this->verlet_fresh = on;
}

template <int D>
void Simulation<D>::use_scheme(TimeScheme s) {
  if (s == this->scheme_) return;
  this->scheme_ = s;
  start_history();
}

template <int D>
void Simulation<D>::release_bodies() {
  for (auto& b : this->bodies) b.held = false;
}

template <int D>
void Simulation<D>::open_gates() {
  for (auto& w : this->walls) {
    if (!w.gate) continue;
    w.active = false;
    if (dummy_.on()) remove_boundary_group(w.tag);  // a gate of dummy particles
  }
}

// Remove the fixed boundary particles of group `tag` (a gate of dummy particles).
template <int D>
void Simulation<D>::remove_boundary_group(std::int32_t tag) {
  auto& P = this->P;
  std::vector<std::uint32_t> keep;
  keep.reserve(P.size());
  std::size_t removed = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const bool drop = i >= this->nf && i < this->nstatic && P.tag[i] == tag;
    removed += drop;
    if (!drop) keep.push_back(static_cast<std::uint32_t>(i));
  }
  if (removed == 0) return;
  P.permute(keep);
  this->nstatic -= removed;
  build_boundary_grid();
}

template <int D>
void Simulation<D>::scale_fluid_velocity(double f) {
  for (std::size_t i = 0; i < this->nf; ++i)
    for (int d = 0; d < D; ++d) this->P.v[d][i] *= f;
  for (auto& v : this->dv_prev)  // (Verlet: v(n+1) comes from v(n-1))
    for (float& u : v) u *= static_cast<float>(f);
}

// Stable partition: fluid particles first, then the fixed boundary particles, then those of
// the bodies.
template <int D>
void Simulation<D>::fluid_first() {
  auto& P = this->P;
  std::vector<std::uint32_t> perm;
  perm.reserve(P.size());
  for (Kind k : {Kind::Fluid, Kind::Boundary, Kind::Body}) {
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.kind[i] == static_cast<std::uint8_t>(k)) perm.push_back(static_cast<std::uint32_t>(i));
    if (k == Kind::Fluid) this->nf = perm.size();
    if (k == Kind::Boundary) this->nstatic = perm.size();
  }
  if (perm.size() != P.size()) throw std::invalid_argument("particles of an unknown kind");
  P.permute(perm);
}

template <int D>
void Simulation<D>::resize() {
  const std::size_t nf = this->nf;
  for (int d = 0; d < D; ++d) {
    this->acc[d].assign(nf, 0.0f);
    this->xsph[d].assign(nf, 0.0f);
    xsph_new_[d].assign(nf, 0.0f);
  }
  this->drho.assign(nf, 0.0f);
  start_history();
  osc_.reset(nf);
  this->osc_step = {};
  this->tag_force.assign(this->tag_names.size(), Vec<D>::Zero());
  // one fluid mass for all (a lattice fill): the pair loops then need not gather m_j
  const auto& P = this->P;
  m_fluid_ = nf > 0 ? P.m[0] : 0.0;
  uniform_mass_ = std::all_of(P.m.begin(), P.m.begin() + nf, [&](double m) { return m == m_fluid_; });
}

// The grids of the boundary particles: the fixed ones, built once, and those of the bodies,
// rebuilt whenever a body moves (only its own few particles then).
template <int D>
void Simulation<D>::build_boundary_grid() {
  const double t0 = omp_get_wtime();
  // dummy walls: their own grid (which puts them in cell order); the repulsive grid stays empty
  boundary_.grid_fixed(this->P, this->nf, dummy_.on() ? this->nf : this->nstatic);
  dummy_.grid_fixed(this->P, this->nf, this->nstatic);
  this->timing.neighbours += omp_get_wtime() - t0;
  build_body_grid();
}

template <int D>
void Simulation<D>::build_body_grid() {
  const double t0 = omp_get_wtime();
  boundary_.grid_bodies(this->P, this->nstatic, dummy_.on() ? this->nstatic : this->P.size());
  dummy_.grid_bodies(this->P, this->nstatic, this->P.size());
  this->timing.neighbours += omp_get_wtime() - t0;
}

template <int D>
void Simulation<D>::adopt_particles(Particles<D> Q) {
  this->P = std::move(Q);
  fluid_first();
  resize();
  build_boundary_grid();
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace sph
