// The order of the fluid arrays: the cell sort of every step, and the compaction of an outflow.
#include <omp.h>

#include "parallel/halo_origin.hpp"
#include "solver/cell_schedule.hpp"
#include "solver/simulation.hpp"

namespace sph {

template <int D>
void Simulation<D>::sort_particles(bool with_rates, const std::array<double, D>* origin) {
  const double t0 = omp_get_wtime();
  auto& P = this->P;
  const std::size_t nf = this->nf;
  if (this->comm) {  // every rank's grid on the same cells (parallel/halo_origin.hpp)
    const std::array<double, D> o = origin ? *origin : halo_origin<D>(P.x, nf, this->halo, *this->comm);
    loop_.build(P.x, nf, 2.0 * this->prm.h, &o);
  } else {
    loop_.build(P.x, nf, 2.0 * this->prm.h);
  }
  const SortedCells<D>& g = loop_.grid();
  if (!g.identity()) {
    // the XSPH output arrays hold nothing from the swap after an XSPH pass to the next pass (the
    // cell sort comes between the two): they are the reorder's buffer
    using R = CellReorder<D>;
    const typename R::Buffer buf =
        reorder_.buffer(g.moved_offset().back(), reinterpret_cast<std::byte*>(xsph_new_[0].data()),
                        reinterpret_cast<std::byte*>(xsph_new_[1].data()), xsph_new_[0].size() * sizeof(float));
    int crossing = 0;
#pragma omp parallel if (nf > kParallelMin)
    {
      const auto [lo, hi] = thread_share(nf, static_cast<std::size_t>(omp_get_num_threads()),
                                         static_cast<std::size_t>(omp_get_thread_num()));
      if (R::gather(g, buf, P.x[0], lo, hi)) {
#pragma omp atomic write
        crossing = 1;
      }
#pragma omp barrier
      R::put_back(g, buf, P.x[0], lo, hi);
      int any;  // read after the barrier: the same on every thread
#pragma omp atomic read
      any = crossing;
      const bool sync = any != 0;
      for (int d = 0; d < D; ++d) {
        if (d > 0) R::reorder(g, buf, P.x[d], lo, hi, sync);
        R::reorder(g, buf, P.v[d], lo, hi, sync);
        R::reorder(g, buf, this->xsph[d], lo, hi, sync);  // the XSPH velocities of the last evaluation (eq. 3)
        if (!this->dv_prev[d].empty()) R::reorder(g, buf, this->dv_prev[d], lo, hi, sync);
        if (with_rates) R::reorder(g, buf, this->acc[d], lo, hi, sync);
      }
      if (with_rates) R::reorder(g, buf, this->drho, lo, hi, sync);
      if (!this->drho_prev.empty()) R::reorder(g, buf, this->drho_prev, lo, hi, sync);
      R::reorder(g, buf, P.rho, lo, hi, sync);
      R::reorder(g, buf, P.p, lo, hi, sync);
      R::reorder(g, buf, P.m, lo, hi, sync);
      R::reorder(g, buf, P.id, lo, hi, sync);
      R::reorder(g, buf, osc_.prev(), lo, hi, sync);
      R::reorder(g, buf, osc_.streaks(), lo, hi, sync);
      if (!this->halo.empty()) R::reorder(g, buf, this->halo, lo, hi, sync);
    }
  }
  this->timing.neighbours += omp_get_wtime() - t0;
}

// Keep the particles `keep` (increasing indices: a compaction, the fluid stays in cell order).
template <int D>
std::size_t Simulation<D>::compact(const std::vector<std::uint32_t>& keep_all) {
  auto& P = this->P;
  const std::size_t removed = P.size() - keep_all.size();
  P.permute(keep_all);
  this->nf -= removed;
  this->nstatic -= removed;
  std::vector<std::uint32_t> keep(keep_all.begin(), keep_all.begin() + static_cast<std::ptrdiff_t>(this->nf));
  for_each_fluid_array([&](auto& a) { gather(a, keep); });
  for (auto& b : xsph_new_) b.resize(this->nf);
  sort_particles(/*with_rates=*/true);
  build_boundary_grid();
  return removed;
}

template void Simulation<2>::sort_particles(bool, const std::array<double, 2>*);
template void Simulation<3>::sort_particles(bool, const std::array<double, 3>*);
template std::size_t Simulation<2>::compact(const std::vector<std::uint32_t>&);
template std::size_t Simulation<3>::compact(const std::vector<std::uint32_t>&);

}  // namespace sph
