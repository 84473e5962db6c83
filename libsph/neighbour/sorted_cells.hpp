#pragma once
// Cell grid over particles that are stored in cell order: after build() the caller reorders
// its arrays by order(); the particles of cell c are then the contiguous index range
// [begin(c), end(c)), and the 3 cells of a grid row around a cell are one contiguous range
// too. The inner pair loops run over such ranges without indirection, which the compiler
// vectorises. One implementation for 2D and 3D.
//
// The cells are `sub` times thinner along x than the interaction radius R (their other edges
// are R): the row around a particle then spans 2 sub + 1 cells, (2 + 1/sub) R along x instead
// of 3 R, and holds fewer candidates (sub = 4: 25 % fewer) for the same number of rows.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "neighbour/cell_bucketing.hpp"

namespace sph {

template <int D>
class SortedCells {
 public:
  static constexpr int kRows = D == 2 ? 3 : 9;  // grid rows (of 3 cells) around a cell
  struct Range {
    std::uint32_t begin, end;
  };

  // Bucket the particles 0..n) by a counting sort (stable: particles already in order stay
  // in order) on `threads` threads (cell_bucketing.hpp). `cell` is the interaction radius, `sub`
  // the number of cells per radius along x.
  // `fixed_origin`: the grid's origin (sort_by_cell), else the particles' lower corner.
  void build(const std::array<std::vector<double>, D>& x, std::size_t n, double cell, int sub = 1,
             const std::array<double, D>* fixed_origin = nullptr) {
    build(x, n, cell, sub, sort_threads(n), fixed_origin);
  }
  void build(const std::array<std::vector<double>, D>& x, std::size_t n, double cell, int sub, int threads,
             const std::array<double, D>* fixed_origin = nullptr) {
    sub_ = sub;
    for (int d = 0; d < D; ++d) inv_[d] = (d == 0 ? sub : 1) / cell;
    sort_by_cell<D>(x, 0, n, inv_, origin_, dims_, cell_of_, start_, order_, scratch_, threads, "cell grid",
                    fixed_origin);
    find_moved(n, threads);
  }

  // The permutation that puts the particles in cell order (position q holds particle order()[q]).
  const std::vector<std::uint32_t>& order() const { return order_; }
  // True when the particles were already in cell order (no reordering needed).
  bool identity() const { return moved_.empty(); }
  // The positions q with order()[q] != q, as runs [begin, end) (fixed positions between them
  // closer than kMovedGap are included; runs are at most kMovedRun long), and the offset of
  // each run in a packed buffer (moved_offset()[k], with moved_offset().back() the total).
  // Between two steps few particles change cell (a fifth to a quarter of them in the bench
  // cases, in a few runs), and only those positions need reordering.
  const std::vector<Range>& moved() const { return moved_; }
  const std::vector<std::size_t>& moved_offset() const { return moved_off_; }

  std::size_t cells() const { return start_.empty() ? 0 : start_.size() - 1; }
  const std::array<double, D>& origin() const { return origin_; }
  const std::array<double, D>& inverse_edge() const { return inv_; }
  std::uint32_t begin(std::size_t c) const { return start_[c]; }
  std::uint32_t end(std::size_t c) const { return start_[c + 1]; }

  // The kRows ranges of sorted particles in the cells around cell c that can hold a particle
  // within the interaction radius (clipped at the grid edge; rows outside the grid are empty).
  // (Always inlined: called once per cell of the pair passes, and the ranges then stay in registers.)
  [[gnu::always_inline]] std::array<Range, kRows> neighbour_rows(std::size_t c) const {
    std::array<std::int64_t, D> k;
    std::int64_t cc = static_cast<std::int64_t>(c);
    for (int d = 0; d < D; ++d) {
      k[d] = cc % dims_[d];
      cc /= dims_[d];
    }
    return rows_around(k, 0);
  }

  // The kRows ranges, shifted by `base`, of the cells around the point xi, which need not lie in
  // the grid: for a point of another particle set (walls near the fluid, fluid near a wall).
  // Rows beyond the grid are empty ({base, base}).
  std::array<Range, kRows> rows_near(const double* xi, std::uint32_t base = 0) const {
    std::array<Range, kRows> rows;
    rows.fill({base, base});
    if (start_.empty()) return rows;
    std::array<std::int64_t, D> k;
    for (int d = 0; d < D; ++d) {
      const double c = std::floor((xi[d] - origin_[d]) * inv_[d]);
      if (!(c > -4.0 * sub_ && c < static_cast<double>(dims_[d]) + 4.0 * sub_)) return rows;  // far, or NaN
      k[d] = static_cast<std::int64_t>(c);
    }
    return rows_around(k, base);
  }

  std::size_t memory_bytes() const {
    std::size_t runs = 0;
    for (const auto& r : runs_) runs += r.capacity() * sizeof(Range);
    return cell_of_.capacity() * 4 + start_.capacity() * 4 + order_.capacity() * 4 + scratch_.bytes() + runs +
           moved_.capacity() * sizeof(Range) + moved_off_.capacity() * sizeof(std::size_t);
  }

 private:
  // The rows around the cell of integer coordinates k (which may lie outside the grid), shifted
  // by base; those beyond the grid empty.
  [[gnu::always_inline]] std::array<Range, kRows> rows_around(const std::array<std::int64_t, D>& k,
                                                              std::uint32_t base) const {
    std::array<Range, kRows> rows;
    rows.fill({base, base});
    const std::int64_t a0 = std::max<std::int64_t>(k[0] - sub_, 0), a1 = std::min<std::int64_t>(k[0] + sub_, dims_[0] - 1);
    if (a0 > a1) return rows;
    int r = 0;
    auto row = [&](std::int64_t b, std::int64_t z) {
      const int q = r++;
      if (b < 0 || b >= dims_[1] || z < 0 || (D == 3 && z >= dims_[D - 1])) return;
      const std::int64_t cell = (z * dims_[1] + b) * dims_[0];
      rows[q] = {base + start_[cell + a0], base + start_[cell + a1 + 1]};
    };
    if constexpr (D == 2) {
      for (std::int64_t b = k[1] - 1; b <= k[1] + 1; ++b) row(b, 0);
    } else {
      for (std::int64_t z = k[2] - 1; z <= k[2] + 1; ++z)
        for (std::int64_t b = k[1] - 1; b <= k[1] + 1; ++b) row(b, z);
    }
    return rows;
  }

  static constexpr std::size_t kMovedGap = 32, kMovedRun = 4096;
  // Each thread finds the runs in its share of the positions (runs end at the shares' bounds),
  // then they are joined in thread order.
  void find_moved(std::size_t n, int threads) {
    const std::size_t req = static_cast<std::size_t>(std::max(1, threads));
    if (runs_.size() < req) runs_.resize(req);
    const std::uint32_t* o = order_.data();
    auto part = [&](const std::size_t T, const std::size_t t) {
      const auto [lo, hi] = thread_share(n, T, t);
      auto& runs = runs_[t];
      runs.clear();
      for (std::size_t q = lo; q < hi;) {
        if (o[q] == q) {
          ++q;
          continue;
        }
        const std::size_t a = q;
        std::size_t e = q + 1;  // one past the last moved position of the run
        for (++q; q < hi && q < e + kMovedGap && q < a + kMovedRun; ++q)
          if (o[q] != q) e = q + 1;
        runs.push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(e)});
        q = std::max(q, e);
      }
#pragma omp barrier
#pragma omp single
      {
        moved_.clear();
        moved_off_.assign(1, 0);
        for (std::size_t k = 0; k < T; ++k)
          for (const Range& r : runs_[k]) {
            moved_.push_back(r);
            moved_off_.push_back(moved_off_.back() + (r.end - r.begin));
          }
      }
    };
    if (req > 1) {
#pragma omp parallel num_threads(req)
      part(static_cast<std::size_t>(omp_get_num_threads()), static_cast<std::size_t>(omp_get_thread_num()));
    } else {
      part(1, 0);
    }
  }

  std::array<double, D> inv_{};
  int sub_ = 1;
  std::array<double, D> origin_{};
  std::array<std::int64_t, D> dims_{};
  std::vector<std::uint32_t> cell_of_, start_, order_;
  CellSortScratch scratch_;
  std::vector<std::vector<Range>> runs_;  // per thread (find_moved)
  std::vector<Range> moved_;
  std::vector<std::size_t> moved_off_;
};

}  // namespace sph
