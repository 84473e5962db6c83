#pragma once
// The pair-loop engine: runs a pair pass (a physics functor) over every fluid particle i and its
// fluid neighbours j within 2h, on particles kept in cell order. It owns what makes the loop fast
// and deterministic, so that the physics files hold only their equations:
//   the grid        SortedCells, cells 1/kCellSub of 2h thin along x (25 % fewer candidates)
//   the schedule    CellSchedule: contiguous runs of cells per thread, then work stealing
//   the filter      NeighbourFilter per thread: candidates filtered by distance on the pass's
//                   SIMD path (simd_path_of), then run kLanes at a time
//   the SIMD lanes  per-particle sums kept in lane arrays (one horizontal sum per particle)
//   group sums      each particle's terms per group (finish() into a zeroed scratch), then added
//                   exactly (core/exact_sum.hpp): the same bits on any number of threads and
//                   ranks; a distributed run's halo copies are not counted (count_only())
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
// With a symmetry plane (symmetry/), i's neighbours include the ghosts of the particles near
// it: found around i's mirror point, with r_ij = x_i - R(x_j), read through the pass's ghost
// view, summed into the same lanes (no pads: the ghost of i is not at r = 0).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <omp.h>

#include "core/exact_sum.hpp"
#include "core/parallel_min.hpp"
#include "core/vec.hpp"
#include "neighbour/neighbour_filter.hpp"
#include "neighbour/simd_lanes.hpp"
#include "neighbour/sorted_cells.hpp"
#include "solver/cell_schedule.hpp"
#include "symmetry/mirror_plane.hpp"

namespace sph {

// r_ij = x_i - x_j (d[2] = 0 in 2D), |r_ij|^2 and |r_ij| of a candidate pair.
struct PairGeometry {
  double d0, d1, d2, r2, r;
};

// What every fluid pass reads of a neighbour j: its velocity and density, loaded once per pair
// where two passes run in one walk (solver/passes/all_rates_pass.hpp).
struct FluidNeighbour {
  double v0, v1, v2, rho;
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

// No ghosts (no symmetry plane), or the ghosts of a run: the plane, the pass reading j as its
// ghost (symmetry/ghost_view.hpp) and rows_of(x), the candidate rows around a point.
struct NoGhosts {
  static constexpr bool on = false;
};
template <int D, class Pass, class RowsOf>
struct Ghosts {
  static constexpr bool on = true;
  const MirrorPlane<D>& plane;
  const Pass& view;
  RowsOf rows_of;
};

// One particle i of a pass, for both engines (PairLoop, RangePairLoop): its candidates `rows`
// filtered by distance, the pair terms summed in SIMD lanes, then finish(). `other_set`: the rows
// are of another particle set, so they may hold none (zero sums, no filtering) and never i.
// Returns the neighbours found (i itself not counted; ghosts counted).
template <int D, class Pass, class Rows, class G = NoGhosts>
[[gnu::always_inline]] inline std::size_t evaluate_particle(const Pass& p, NeighbourFilter<D>& near, const Rows& rows,
                                                            const double* const (&X)[3], double r2max,
                                                            std::uint32_t i, Vec<D>* groups, bool other_set,
                                                            const G& ghosts = {}) {
  constexpr int N = Pass::kSums;
  const double* const X0 = X[0];
  const double* const X1 = X[1];
  const double* const X2 = X[2];
  const double xi0 = X0[i], xi1 = X1[i], xi2 = X2[i];
  const double xi[3] = {xi0, xi1, xi2};
  const auto own = p.own(i);
  bool mirrored = false;
  if constexpr (G::on) mirrored = ghosts.plane.reaches(xi, std::sqrt(r2max));
  if (other_set && !mirrored && no_candidates(rows)) {
    const double zero[N] = {};
    p.finish(i, own, zero, groups);
    return 0;
  }
  alignas(64) double acc[N][kLanes] = {};
  constexpr SimdPath S = simd_path_of<Pass>();
  std::size_t found = near.template run<S>(rows, X, xi, r2max, i, [&](std::size_t j, int l) __attribute__((always_inline)) {
    PairGeometry g;
    g.d0 = xi0 - X0[j];
    g.d1 = xi1 - X1[j];
    g.d2 = D == 3 ? xi2 - X2[j] : 0.0;
    g.r2 = g.d0 * g.d0 + g.d1 * g.d1 + g.d2 * g.d2;
    g.r = std::sqrt(g.r2);
    p.pair(own, j, g, LaneSums<N>{acc, l});
  });
  if (!other_set) --found;  // i itself
  if constexpr (G::on) {
    if (mirrored) {  // the ghosts: r_ij = x_i - R(x_j) = S (R(x_i) - x_j)
      const int a = ghosts.plane.axis;
      double xm[3] = {xi0, xi1, xi2};
      xm[a] = ghosts.plane.reflect(xm[a]);
      const double s0 = a == 0 ? -1.0 : 1.0, s1 = a == 1 ? -1.0 : 1.0, s2 = a == 2 ? -1.0 : 1.0;
      const double m0 = xm[0], m1 = xm[1], m2 = xm[2];
      const auto& view = ghosts.view;
      found += near.template run<S, false>(ghosts.rows_of(xm), X, xm, r2max, i,
                                        [&](std::size_t j, int l) __attribute__((always_inline)) {
        PairGeometry g;
        g.d0 = s0 * (m0 - X0[j]);
        g.d1 = s1 * (m1 - X1[j]);
        g.d2 = D == 3 ? s2 * (m2 - X2[j]) : 0.0;
        g.r2 = g.d0 * g.d0 + g.d1 * g.d1 + g.d2 * g.d2;
        g.r = std::sqrt(g.r2);
        view.pair(own, j, g, LaneSums<N>{acc, l});
      });
    }
  }
  double sum[N];
  for (int q = 0; q < N; ++q) sum[q] = lane_sum(acc[q]);
  p.finish(i, own, sum, groups);
  return found;
}

template <int D>
class PairLoop {
 public:
  static constexpr int kCellSub = 4;  // fluid cells per 2h along x (sorted_cells.hpp)

  // Grid the fluid particles [0, n) of x with cells of interaction radius `support` (2h).
  // `fixed_origin`: the grid's origin (a distributed run's, the same on every rank).
  void build(const std::array<std::vector<double>, D>& x, std::size_t n, double support,
             const std::array<double, D>* fixed_origin = nullptr) {
    n_ = n;
    grid_.build(x, n, support, kCellSub, fixed_origin);
  }
  const SortedCells<D>& grid() const { return grid_; }
  // A distributed run: the group sums count the particles i with halo[i] == 0 only (null: all).
  void count_only(const std::uint8_t* halo) { halo_ = halo; }
  // The last run's group sums, exact (core/exact_sum.hpp): a distributed run adds the ranks'.
  const std::vector<ExactVec<D>>& exact_group_sums() const { return exact_; }
  bool parallel() const { return n_ > kParallelMin; }

  // Runs pass p over the fluid (coordinates X, radius^2 r2max); `groups` per-group sums per chunk
  // are added in chunk order into `group_sums` (resized to `groups`). Returns the pairs found
  // (each ordered pair once, i itself not counted).
  // ghost: the pass reading j as its ghost, required while a symmetry plane is set.
  template <class Pass>
  std::int64_t run(const Pass& p, const std::array<const double*, 3>& X, double r2max, std::size_t groups = 0,
                   std::vector<Vec<D>>* group_sums = nullptr, const Pass* ghost = nullptr) {
    auto near_point = [&](const double* x) { return grid_.rows_near(x); };
    return walk(p, ghost, near_point, X, r2max, groups, group_sums, false,
                [&](std::size_t c) { return grid_.neighbour_rows(c); },
                [](const auto& cell_rows, const double*) -> const auto& { return cell_rows; });
  }
  // Runs pass p over the fluid with, as neighbours j, the particles of another set near each
  // fluid particle: near(xi) gives their index ranges (into the same arrays X, e.g. the
  // RangeGrid of the wall particles). The pads of a lane chunk are i itself, as in run().
  template <class Pass, class Near>
  std::int64_t run_near(const Pass& p, const std::array<const double*, 3>& X, double r2max, const Near& near,
                        std::size_t groups = 0, std::vector<Vec<D>>* group_sums = nullptr,
                        const Pass* ghost = nullptr) {
    return walk(p, ghost, near, X, r2max, groups, group_sums, true, [](std::size_t) { return 0; },
                [&](int, const double* xi) { return near(xi); });
  }
  // The symmetry plane of the runs that follow (null or off: none).
  void set_mirror(const MirrorPlane<D>* m) { mirror_ = m && m->on() ? m : nullptr; }
  const MirrorPlane<D>* mirror() const { return mirror_; }

  std::size_t memory_bytes() const {
    return grid_.memory_bytes() + (chunk_sums_.capacity() + exact_.capacity()) * sizeof(ExactVec<D>);
  }

 private:
  // The engine of run() and run_near(): cell_rows(c) once per fluid cell, rows(that, xi) the
  // candidate ranges of each of its particles; other_set: they are not the fluid's (run_near).
  template <class Pass, class NearPoint, class CellRows, class Rows>
  std::int64_t walk(const Pass& p, const Pass* ghost, const NearPoint& near_point, const std::array<const double*, 3>& X,
                    double r2max, std::size_t groups, std::vector<Vec<D>>* group_sums, bool other_set,
                    CellRows&& cell_rows, Rows&& rows_of) {
    if (mirror_ && !ghost) throw std::logic_error("PairLoop: a pass without its ghost view under a symmetry plane");
    if (mirror_) {
      const Ghosts<D, Pass, const NearPoint&> g{*mirror_, *ghost, near_point};
      return walk_with(p, g, X, r2max, groups, group_sums, other_set, cell_rows, rows_of);
    }
    return walk_with(p, NoGhosts{}, X, r2max, groups, group_sums, other_set, cell_rows, rows_of);
  }
  template <class Pass, class G, class CellRows, class Rows>
  std::int64_t walk_with(const Pass& p, const G& ghosts, const std::array<const double*, 3>& X, double r2max,
                         std::size_t groups, std::vector<Vec<D>>* group_sums, bool other_set, CellRows& cell_rows,
                         Rows& rows_of) {
    prepare();
    chunk_sums_.assign(schedule_.chunks() * groups, ExactVec<D>{});
    ExactVec<D>* const CS = chunk_sums_.data();
    const std::uint8_t* const halo = halo_;
    std::int64_t pairs = 0;
    const double* const X0 = X[0];
    const double* const X1 = X[1];
    const double* const X2 = X[2];
#pragma omp parallel reduction(+ : pairs) if (parallel())
    {
      NeighbourFilter<D>& near = filters_[static_cast<std::size_t>(omp_get_thread_num())];
      const double* const XX[3] = {X0, X1, X2};
      std::vector<Vec<D>>& mine = scratch_[static_cast<std::size_t>(omp_get_thread_num())];  // i's terms per group
      mine.assign(groups, Vec<D>::Zero());
      schedule_.run([&](std::size_t c0, std::size_t c1, std::size_t k) {
        ExactVec<D>* const local = CS + k * groups;
        for (std::size_t c = c0; c < c1; ++c) {
          const std::uint32_t b = grid_.begin(c), e = grid_.end(c);
          if (b == e) continue;
          const auto crow = cell_rows(c);
          for (std::uint32_t i = b; i < e; ++i) {
            const double xi[3] = {X0[i], X1[i], X2[i]};
            pairs += static_cast<std::int64_t>(
                evaluate_particle<D>(p, near, rows_of(crow, xi), XX, r2max, i, mine.data(), other_set, ghosts));
            for (std::size_t t = 0; t < groups; ++t)
              if (mine[t] != Vec<D>::Zero()) {
                if (!halo || !halo[i]) local[t].add(mine[t]);
                mine[t].setZero();
              }
          }
        }
      });
    }
    if (group_sums) {
      exact_.assign(groups, ExactVec<D>{});
      for (std::size_t k = 0; k < schedule_.chunks(); ++k)
        for (std::size_t t = 0; t < groups; ++t) exact_[t].add(CS[k * groups + t]);
      group_sums->resize(groups);
      for (std::size_t t = 0; t < groups; ++t) (*group_sums)[t] = exact_[t].value();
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
    if (filters_.size() < static_cast<std::size_t>(omp_get_max_threads())) {
      filters_.resize(static_cast<std::size_t>(omp_get_max_threads()));
      scratch_.resize(filters_.size());
    }
    schedule_.plan(grid_.cells(), n_, [&](std::size_t c) { return grid_.begin(c); }, nt, chunk_cells());
  }

  std::size_t n_ = 0;
  const MirrorPlane<D>* mirror_ = nullptr;
  SortedCells<D> grid_;
  std::vector<NeighbourFilter<D>> filters_;
  std::vector<std::vector<Vec<D>>> scratch_;  // per thread: a particle's terms per group (kept: no allocation per pass)
  CellSchedule schedule_;
  std::vector<ExactVec<D>> chunk_sums_, exact_;
  const std::uint8_t* halo_ = nullptr;
};

}  // namespace sph
