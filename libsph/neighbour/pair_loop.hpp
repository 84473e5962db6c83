#pragma once
// The pair-loop engine: runs a pair pass (a physics functor) over every fluid particle i and its
// fluid neighbours j within 2h, on particles kept in cell order. It owns what makes the loop fast
// and deterministic, so that the physics files hold only their equations:
//   the grid        SortedCells, cells 1/kCellSub of 2h thin along x (25 % fewer candidates)
//   the schedule    CellSchedule: contiguous runs of cells per thread, then work stealing
//   the filter      NeighbourFilter per thread: candidates filtered by distance on the pass's
//                   SIMD path (simd_path_of), then run kLanes at a time
//   the SIMD lanes  per-particle sums kept in lane arrays (one horizontal sum per particle)
//   chunk sums      per chunk of cells and group, added in chunk order: the same bits on any
//                   number of threads
// A pass P provides:
//   static constexpr int kSums;                    lane sums per particle
//   Own own(i) const;                              what the pass needs of i
//   void pair(const Own&, std::size_t j, const PairGeometry& g, LaneSums<kSums> s) const;
//                                                  adds the pair's terms, s[k] += ...
//   void finish(std::uint32_t i, const Own&, const double (&sum)[kSums], Vec<D>* groups) const;
//                                                  writes i's rates from the sums; groups: the
//                                                  chunk's per-group sums (eq. 8)
// The pad entries of a lane chunk are i itself (r = 0, v_ij = 0): every pass's terms must be
// exactly zero there, and beyond 2h (the kernel is).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <omp.h>

#include "core/parallel_min.hpp"
#include "core/vec.hpp"
#include "neighbour/neighbour_filter.hpp"
#include "neighbour/simd_lanes.hpp"
#include "neighbour/sorted_cells.hpp"
#include "solver/cell_schedule.hpp"

namespace sph {

// r_ij = x_i - x_j (d[2] = 0 in 2D), |r_ij|^2 and |r_ij| of a candidate pair.
struct PairGeometry {
  double d0, d1, d2, r2, r;
};

// The lane l of a particle's kSums lane arrays: s[k] is sum k's lane.
template <int N>
struct LaneSums {
  double (*a)[kLanes];
  int l;
  double& operator[](int k) const { return a[k][l]; }
};

// True when the index ranges hold no candidate.
template <class Rows>
bool no_candidates(const Rows& rows) {
  for (const auto& r : rows)
    if (r.end > r.begin) return false;
  return true;
}

// One particle i of a pass, for both engines (PairLoop, RangePairLoop): its candidates `rows`
// filtered by distance, the pair terms summed in SIMD lanes, then finish(). `other_set`: the rows
// are of another particle set, so they may hold none (zero sums, no filtering) and never i.
// Returns the neighbours found (i itself not counted).
template <int D, class Pass, class Rows>
[[gnu::always_inline]] inline std::size_t evaluate_particle(const Pass& p, NeighbourFilter<D>& near, const Rows& rows,
                                                            const double* const (&X)[3], double r2max,
                                                            std::uint32_t i, Vec<D>* groups, bool other_set) {
  constexpr int N = Pass::kSums;
  const double* const X0 = X[0];
  const double* const X1 = X[1];
  const double* const X2 = X[2];
  const double xi0 = X0[i], xi1 = X1[i], xi2 = X2[i];
  const double xi[3] = {xi0, xi1, xi2};
  const auto own = p.own(i);
  if (other_set && no_candidates(rows)) {
    const double zero[N] = {};
    p.finish(i, own, zero, groups);
    return 0;
  }
  alignas(64) double acc[N][kLanes] = {};
  constexpr SimdPath S = simd_path_of<Pass>();
  const std::size_t found = near.template run<S>(rows, X, xi, r2max, i, [&](std::size_t j, int l) __attribute__((always_inline)) {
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
  p.finish(i, own, sum, groups);
  return other_set ? found : found - 1;
}

template <int D>
class PairLoop {
 public:
  static constexpr int kCellSub = 4;  // fluid cells per 2h along x (sorted_cells.hpp)

  // Grid the fluid particles [0, n) of x with cells of interaction radius `support` (2h).
  void build(const std::array<std::vector<double>, D>& x, std::size_t n, double support) {
    n_ = n;
    grid_.build(x, n, support, kCellSub);
  }
  const SortedCells<D>& grid() const { return grid_; }
  bool parallel() const { return n_ > kParallelMin; }

  // Runs pass p over the fluid (coordinates X, radius^2 r2max); `groups` per-group sums per chunk
  // are added in chunk order into `group_sums` (resized to `groups`). Returns the pairs found
  // (each ordered pair once, i itself not counted).
  template <class Pass>
  std::int64_t run(const Pass& p, const std::array<const double*, 3>& X, double r2max, std::size_t groups = 0,
                   std::vector<Vec<D>>* group_sums = nullptr) {
    return walk(p, X, r2max, groups, group_sums, false, [&](std::size_t c) { return grid_.neighbour_rows(c); },
                [](const auto& cell_rows, const double*) -> const auto& { return cell_rows; });
  }
  // Runs pass p over the fluid with, as neighbours j, the particles of another set near each
  // fluid particle: near(xi) gives their index ranges (into the same arrays X, e.g. the
  // RangeGrid of the wall particles). The pads of a lane chunk are i itself, as in run().
  template <class Pass, class Near>
  std::int64_t run_near(const Pass& p, const std::array<const double*, 3>& X, double r2max, const Near& near,
                        std::size_t groups = 0, std::vector<Vec<D>>* group_sums = nullptr) {
    return walk(p, X, r2max, groups, group_sums, true, [](std::size_t) { return 0; },
                [&](int, const double* xi) { return near(xi); });
  }

  std::size_t memory_bytes() const {
    return grid_.memory_bytes() + chunk_sums_.capacity() * sizeof(Vec<D>);
  }

 private:
  // The engine of run() and run_near(): cell_rows(c) once per fluid cell, rows(that, xi) the
  // candidate ranges of each of its particles; other_set: they are not the fluid's (run_near).
  template <class Pass, class CellRows, class Rows>
  std::int64_t walk(const Pass& p, const std::array<const double*, 3>& X, double r2max, std::size_t groups,
                    std::vector<Vec<D>>* group_sums, bool other_set, CellRows&& cell_rows, Rows&& rows_of) {
    prepare();
    chunk_sums_.assign(schedule_.chunks() * groups, Vec<D>::Zero());
    Vec<D>* const CS = chunk_sums_.data();
    std::int64_t pairs = 0;
    const double* const X0 = X[0];
    const double* const X1 = X[1];
    const double* const X2 = X[2];
#pragma omp parallel reduction(+ : pairs) if (parallel())
    {
      NeighbourFilter<D>& near = filters_[static_cast<std::size_t>(omp_get_thread_num())];
      const double* const XX[3] = {X0, X1, X2};
      schedule_.run([&](std::size_t c0, std::size_t c1, std::size_t k) {
        Vec<D>* const local = CS + k * groups;
        for (std::size_t c = c0; c < c1; ++c) {
          const std::uint32_t b = grid_.begin(c), e = grid_.end(c);
          if (b == e) continue;
          const auto crow = cell_rows(c);
          for (std::uint32_t i = b; i < e; ++i) {
            const double xi[3] = {X0[i], X1[i], X2[i]};
            pairs += static_cast<std::int64_t>(
                evaluate_particle<D>(p, near, rows_of(crow, xi), XX, r2max, i, local, other_set));
          }
        }
      });
    }
    if (group_sums) {
      group_sums->assign(groups, Vec<D>::Zero());
      for (std::size_t k = 0; k < schedule_.chunks(); ++k)
        for (std::size_t t = 0; t < groups; ++t) (*group_sums)[t] += CS[k * groups + t];
    }
    return pairs;
  }

  // Cells per chunk: about 256 chunks, the unit of work stealing and of the chunk sums; the
  // same for any thread count.
  std::size_t chunk_cells() const { return std::max<std::size_t>(64, grid_.cells() / 256); }
  // Before a pass's parallel region: a filter per thread (kept between passes, so that its index
  // buffer is allocated once), and the cells shared out.
  void prepare() {
    const int nt = parallel() ? omp_get_max_threads() : 1;
    if (filters_.size() < static_cast<std::size_t>(omp_get_max_threads()))
      filters_.resize(static_cast<std::size_t>(omp_get_max_threads()));
    schedule_.plan(grid_.cells(), n_, [&](std::size_t c) { return grid_.begin(c); }, nt, chunk_cells());
  }

  std::size_t n_ = 0;
  SortedCells<D> grid_;
  std::vector<NeighbourFilter<D>> filters_;
  CellSchedule schedule_;
  std::vector<Vec<D>> chunk_sums_;
};

}  // namespace sph
