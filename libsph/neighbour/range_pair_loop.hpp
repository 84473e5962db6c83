#pragma once
// The pair-loop engine for passes whose particles i are not the fluid (the dummy wall particles:
// their pressure from the fluid, their force from it): i runs over [first, last) of the arrays X,
// its neighbours j over near(xi) (e.g. the fluid grid's SortedCells::rows_near). The same pass
// interface as PairLoop (pair_loop.hpp); the pads of a lane chunk are i itself, at r = 0, which
// such a pass must weigh zero (its j is never i otherwise). Particles are taken in chunks of
// kChunk, and the per-group sums are added in chunk order: the same bits on any thread count.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <omp.h>

#include "core/parallel_min.hpp"
#include "core/vec.hpp"
#include "neighbour/neighbour_filter.hpp"
#include "neighbour/pair_loop.hpp"

namespace sph {

template <int D>
class RangePairLoop {
 public:
  static constexpr std::size_t kChunk = 256;

  // group_sums, when given (sized to `groups`), has the per-group sums added to it. ghost: the
  // pass reading j as its ghost, required while a symmetry plane is set (pair_loop.hpp).
  template <class Pass, class Near>
  void run(const Pass& p, const std::array<const double*, 3>& X, double r2max, std::size_t first, std::size_t last,
           const Near& near_rows, std::size_t groups = 0, std::vector<Vec<D>>* group_sums = nullptr,
           const Pass* ghost = nullptr) {
    if (mirror_ && !ghost) throw std::logic_error("RangePairLoop: a pass without its ghost view under a symmetry plane");
    if (mirror_)
      run_with(p, Ghosts<D, Pass, const Near&>{*mirror_, *ghost, near_rows}, X, r2max, first, last, near_rows, groups,
               group_sums);
    else
      run_with(p, NoGhosts{}, X, r2max, first, last, near_rows, groups, group_sums);
  }
  void set_mirror(const MirrorPlane<D>* m) { mirror_ = m && m->on() ? m : nullptr; }

 private:
  template <class Pass, class G, class Near>
  void run_with(const Pass& p, const G& ghosts, const std::array<const double*, 3>& X, double r2max,
                std::size_t first, std::size_t last, const Near& near_rows, std::size_t groups,
                std::vector<Vec<D>>* group_sums) {
    const std::size_t n = last > first ? last - first : 0;
    const std::size_t chunks = (n + kChunk - 1) / kChunk;
    chunk_sums_.assign(chunks * groups, Vec<D>::Zero());
    Vec<D>* const CS = chunk_sums_.data();
    const int threads = n > kParallelMin ? omp_get_max_threads() : 1;
    if (filters_.size() < static_cast<std::size_t>(threads)) filters_.resize(static_cast<std::size_t>(threads));
    const double* const X0 = X[0];
    const double* const X1 = X[1];
    const double* const X2 = X[2];
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
      NeighbourFilter<D>& near = filters_[static_cast<std::size_t>(omp_get_thread_num())];
      const double* const XX[3] = {X0, X1, X2};
#pragma omp for schedule(dynamic, 1)
      for (std::size_t k = 0; k < chunks; ++k) {
        const std::size_t b = first + k * kChunk, e = std::min(last, b + kChunk);
        for (std::size_t i = b; i < e; ++i) {
          if constexpr (requires { p.skip(i); })  // a pass may leave particles out (e.g. walls with no fluid near)
            if (p.skip(i)) continue;
          const double xi[3] = {X0[i], X1[i], X2[i]};
          evaluate_particle<D>(p, near, near_rows(xi), XX, r2max, static_cast<std::uint32_t>(i), CS + k * groups, true,
                               ghosts);
        }
      }
    }
    if (!group_sums) return;
    totals_.assign(groups, Vec<D>::Zero());  // in chunk order, then added (kept: no allocation per step)
    for (std::size_t k = 0; k < chunks; ++k)
      for (std::size_t t = 0; t < groups; ++t) totals_[t] += CS[k * groups + t];
    for (std::size_t t = 0; t < groups; ++t) (*group_sums)[t] += totals_[t];
  }

  const MirrorPlane<D>* mirror_ = nullptr;
  std::vector<NeighbourFilter<D>> filters_;
  std::vector<Vec<D>> chunk_sums_, totals_;
};

}  // namespace sph
