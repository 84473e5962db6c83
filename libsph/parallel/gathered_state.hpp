#pragma once
// Root's copy of a distributed run's whole state (slab_exchange.hpp gathers it): every rank's own
// fluid particles in one process's order, the boundary particles, and the scalars of the run, so
// that the observers (frames, series, monitors, the stability guard, checkpoints) read what a
// run on one process would give them.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "parallel/fluid_rows.hpp"
#include "solver/density_oscillation.hpp"
#include "solver/solver_state.hpp"

namespace sph {

template <int D>
class GatheredState : public SolverState<D> {
 public:
  // The scalars, rules and boundary particles of `local` (root's own state), and the fluid from
  // `rows` (in the order of one process).
  void assign(const SolverState<D>& local, const std::vector<const std::byte*>& rows) {
    assign_scalars(local);
    SolverState<D>& s = *this;
    for (int d = 0; d < D; ++d) {  // the Verlet scheme's arrays exist where root's do
      s.dv_prev[d].assign(local.dv_prev[d].empty() ? 0 : 1, 0.0f);
    }
    s.drho_prev.assign(local.drho_prev.empty() ? 0 : 1, 0.0f);
    const std::size_t n = rows.size(), lnf = local.fluid_count(), tail = local.P.size() - lnf;
    std::vector<const void*> boundary;  // local's P arrays (the rows' shared ones, in their order)
    const_cast<Particles<D>&>(local.P).for_each_array([&](auto& a) { boundary.push_back(a.data() + lnf); });
    std::size_t off = 0, k = 0;
    for_each_row_array(s, osc_.prev(), osc_.streaks(), [&](auto& a, bool shared) {
      using T = std::decay_t<decltype(a[0])>;
      a.resize(n + (shared ? tail : 0));
      for (std::size_t q = 0; q < n; ++q) std::memcpy(&a[q], rows[q] + off, sizeof(T));
      if (shared) std::memcpy(a.data() + n, boundary[k++], tail * sizeof(T));
      off += sizeof(T);
    });
    this->nf = n;
    this->nstatic = local.static_end() - lnf + n;
    this->halo.clear();
    this->comm = nullptr;
    summarise();
  }

  // A step after which no observer reads the particles: the scalars of `local` and the fluid's
  // reductions over all ranks (the particles stay those of the last assign()).
  void assign_scalars(const SolverState<D>& local, const OscillationStep& osc, double vmax2) {
    assign_scalars(local);
    this->osc_step = osc;
    this->end_vmax2 = vmax2;
  }

 private:
  DensityOscillation osc_;

  void assign_scalars(const SolverState<D>& local) {
    SolverState<D>& s = *this;
    s.walls = local.walls;
    s.prm = local.prm;
    s.tag_names = local.tag_names;
    s.bodies = local.bodies;
    s.time = local.time;
    s.steps = local.steps;
    s.alpha = local.alpha;
    s.verlet_fresh = local.verlet_fresh;
    s.tag_force = local.tag_force;
    s.open_work = local.open_work;
    s.pair_count = local.pair_count;
    s.timing = local.timing;
    this->scheme_ = local.scheme();
  }

  // What the drift reduces over the fluid (its largest speed, the oscillation record), from the
  // gathered arrays: the same values, the same particle, as on one process.
  void summarise() {
    const std::size_t n = this->nf;
    double v2max = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double v2 = 0;
      for (int d = 0; d < D; ++d) v2 += this->P.v[d][i] * this->P.v[d][i];
      v2max = std::max(v2max, v2);
    }
    this->end_vmax2 = v2max;
    const float loud = static_cast<float>(DensityOscillation::kLoudFraction * this->prm.rho0);
    int longest = 0, loudest = -1;
    for (std::size_t i = 0; i < n; ++i) {
      const int k = osc_.streak(i);
      longest = std::max(longest, k);
      if (std::abs(osc_.last_change(i)) > loud) loudest = std::max(loudest, k);
    }
    this->osc_step = {longest, loudest, -1, 0.0};
    if (loudest >= 0) {
      const std::size_t i = osc_.first_loud(loudest, loud);
      this->osc_step.loud_id = this->P.id[i];
      this->osc_step.loud_change = osc_.last_change(i);
    }
  }
};

}  // namespace sph
