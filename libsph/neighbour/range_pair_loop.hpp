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

  template <class Pass, class Near>
  void run(const Pass& p, const std::array<const double*, 3>& X, double r2max, std::size_t first, std::size_t last,
           const Near& near_rows, std::size_t groups = 0, std::vector<Vec<D>>* group_sums = nullptr) {
    constexpr int N = Pass::kSums;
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
        Vec<D>* const local = CS + k * groups;
        const std::size_t b = first + k * kChunk, e = std::min(last, b + kChunk);
        for (std::size_t i = b; i < e; ++i) {
          if constexpr (requires { p.skip(i); })  // a pass may leave particles out (e.g. walls with no fluid near)
            if (p.skip(i)) continue;
          const double xi0 = X0[i], xi1 = X1[i], xi2 = X2[i];
          const double xi[3] = {xi0, xi1, xi2};
          const auto own = p.own(static_cast<std::uint32_t>(i));
          const auto rows = near_rows(xi);
          if (PairLoop<D>::no_candidates(rows)) {  // no fluid near: zero sums (most of a tall wall)
            const double zero[N] = {};
            p.finish(static_cast<std::uint32_t>(i), own, zero, local);
            continue;
          }
          alignas(64) double acc[N][kLanes] = {};
          near.run(rows, XX, xi, r2max, static_cast<std::uint32_t>(i),
                   [&](std::size_t j, int l) __attribute__((always_inline)) {
                     PairGeometry g;
                     g.d0 = xi0 - X0[j];
                     g.d1 = xi1 - X1[j];
                     g.d2 = D == 3 ? xi2 - X2[j] : 0.0;
                     g.r2 = g.d0 * g.d0 + g.d1 * g.d1 + g.d2 * g.d2;
                     g.r = std::sqrt(g.r2);
                     p.pair(own, j, g, LaneSums<N>{acc, l});
                   });
          double sum[N];
          for (int q = 0; q < N; ++q) sum[q] = lane_sum(acc[q]);
          p.finish(static_cast<std::uint32_t>(i), own, sum, local);
        }
      }
    }
    if (group_sums) {
      group_sums->assign(groups, Vec<D>::Zero());
      for (std::size_t k = 0; k < chunks; ++k)
        for (std::size_t t = 0; t < groups; ++t) (*group_sums)[t] += CS[k * groups + t];
    }
  }

 private:
  std::vector<NeighbourFilter<D>> filters_;
  std::vector<Vec<D>> chunk_sums_;
};

}  // namespace sph
