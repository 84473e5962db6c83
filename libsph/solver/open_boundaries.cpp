// The open boundaries of the solver (simulation.hpp, open/): the buffers held after each pass and
// the fluid an inflow creates.
#include <algorithm>
#include <limits>

#include "open/held_rates.hpp"
#include "open/inflow_layer.hpp"
#include "solver/energy_budget.hpp"
#include "solver/simulation.hpp"

namespace sph {

template <int D>
void Simulation<D>::hold_open_xsph() {
  if (!this->prm.open.empty()) hold_xsph_and_density<D>(this->prm.open, this->P, this->nf, this->xsph, this->drho, this->time);
}

template <int D>
void Simulation<D>::hold_open_motion(double dt) {
  if (!this->prm.open.empty())
    this->open_work += hold_motion<D>(this->prm.open, this->P, this->nf, this->acc, this->dv_prev, this->drho_prev, dt,
                                      this->time);
}

// An inflow's density is frozen: hydrostatic below the surface of the fluid in its box (its highest
// particle + dx/2), so that the buffer carries the pressure of the depth it feeds; set at the start
// and again at t = 0 (the water in the buffer settles in the damping phase, with a density noise
// of about 0.5 % from row to row that frozen and copied would feed the flow).
template <int D>
void Simulation<D>::hydrostatic_inflows() {
  auto& P = this->P;
  const int up = up_axis<D>();
  for (const auto& r : this->prm.open) {
    if (!r.inflow()) continue;
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < this->nf; ++i)
      if (r.contains(P.x, i)) top = std::max(top, P.x[up][i]);
    const double surface = top + 0.5 * this->prm.dx;
    for (std::size_t i = 0; i < this->nf; ++i)
      if (r.contains(P.x, i)) {
        P.rho[i] = eos_.density(this->prm.rho0 * this->prm.g * (surface - P.x[up][i]));
        P.p[i] = eos_.pressure(P.rho[i]);
      }
  }
}

template <int D>
void Simulation<D>::start_open_boundaries() {
  hydrostatic_inflows();  // as the water settled: the damping phase leaves a row-to-row density noise
  hold_open_xsph();
  hold_open_motion(0.0);  // the buffers brought to their velocity: that kinetic energy is input
}

template <int D>
typename Simulation<D>::Fed Simulation<D>::feed_inflow() {
  Fed fed;
  if (this->prm.open.empty() || this->time < 0) return fed;  // (the buffers stand still before t = 0)
  for (const auto& r : this->prm.open) {
    if (!r.inflow()) continue;
    const std::vector<std::uint32_t> layer = inflow_layer_due(r, this->P, this->nf, this->prm.dx);
    if (layer.empty()) continue;
    const auto& ids = this->P.id;
    const std::int64_t next_id = *std::max_element(ids.begin(), ids.end()) + 1;
    const Particles<D> q = upstream_copies(r, this->P, layer, this->prm.dx, next_id);
    const double e0 = energy_budget(*this).fluid();
    insert_fluid(q);
    this->open_work += energy_budget(*this).fluid() - e0;  // what the new particles bring
    fed.count += q.size();
    for (const double m : q.m) fed.mass += m;
  }
  return fed;
}

// The particles q join the fluid (at its end; the cell sort puts them in place), their rates zero.
template <int D>
void Simulation<D>::insert_fluid(const Particles<D>& q) {
  this->P.insert(this->nf, q);
  this->nf += q.size();
  this->nstatic += q.size();
  for_each_fluid_array([&](auto& a) { a.resize(this->nf, {}); });
  for (auto& b : xsph_new_) b.resize(this->nf);
  sort_particles(/*with_rates=*/true);  // the next step starts from the rates of these particles
  build_boundary_grid();
}

#define SPH_OPEN(D)                                              \
  template void Simulation<D>::hold_open_xsph();                 \
  template void Simulation<D>::hold_open_motion(double);         \
  template void Simulation<D>::start_open_boundaries();          \
  template void Simulation<D>::hydrostatic_inflows();            \
  template Simulation<D>::Fed Simulation<D>::feed_inflow();      \
  template void Simulation<D>::insert_fluid(const Particles<D>&);
SPH_OPEN(2)
SPH_OPEN(3)
#undef SPH_OPEN

}  // namespace sph
