#pragma once
// Cell-linked list on a uniform grid of cell size >= the interaction radius: particles are
// bucketed by a counting sort, and each particle's neighbours are found in the 3^D cells
// around its own. One implementation for 2D and 3D.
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
class CellList {
 public:
  // Build from coordinate arrays x[d][0..n). `cell` is the cell edge (>= search radius).
  void build(const std::array<std::vector<double>, D>& x, std::size_t n, double cell) { build(x, 0, n, cell); }

  // Build from the particles first..last) only; the indices passed to f stay absolute.
  void build(const std::array<std::vector<double>, D>& x, std::size_t first, std::size_t last, double cell) {
    first_ = first;
    cell_ = cell;
    inv_ = 1.0 / cell;
    std::array<double, D> inv;
    inv.fill(inv_);
    // on one thread: built once for fixed boundaries, and every step only for the few particles
    // of moving bodies (another thread's counter array would cost memory for nothing)
    sort_by_cell<D>(x, first, last, inv, origin_, dims_, cell_of_, start_, order_, scratch_, 1, "cell list");
  }

  // Calls f(j) for every particle j in the 3^D cells around particle i (i itself included);
  // the caller checks the distance.
  template <class F>
  void for_each_candidate(std::size_t i, F&& f) const {
    std::array<std::int64_t, D> k;
    std::int64_t c = cell_of_[i - first_];
    for (int d = 0; d < D; ++d) {
      k[d] = c % dims_[d];
      c /= dims_[d];
    }
    visit(k, f);
  }

  // The same for an arbitrary point p, anywhere: a point more than one cell outside the grid
  // has no particle within a cell edge and visits nothing; one nearer is clamped to the grid.
  template <class P, class F>
  void for_each_near(const P& p, F&& f) const {
    if (order_.empty()) return;
    std::array<std::int64_t, D> k;
    for (int d = 0; d < D; ++d) {
      const double c = std::floor((p[d] - origin_[d]) * inv_);
      if (!(c >= -1.0 && c <= static_cast<double>(dims_[d]))) return;  // (NaN too)
      k[d] = std::clamp<std::int64_t>(static_cast<std::int64_t>(c), 0, dims_[d] - 1);
    }
    visit(k, f);
  }

  // Particle indices grouped by cell (a permutation for reordering the particle arrays).
  const std::vector<std::uint32_t>& order() const { return order_; }
  std::size_t cells() const { return start_.empty() ? 0 : start_.size() - 1; }
  double cell_size() const { return cell_; }
  std::size_t memory_bytes() const {
    return (cell_of_.capacity() + start_.capacity() + order_.capacity()) * 4 + scratch_.bytes();
  }

 private:
  template <class F>
  void visit(const std::array<std::int64_t, D>& k, F&& f) const {
    const std::int64_t a0 = std::max<std::int64_t>(k[0] - 1, 0), a1 = std::min(k[0] + 1, dims_[0] - 1);
    // the cells a0..a1 of one row are contiguous in the sorted order
    auto row = [&](std::int64_t r) {
      const std::uint32_t s = start_[r + a0], e = start_[r + a1 + 1];
      for (std::uint32_t q = s; q < e; ++q) f(order_[q]);
    };
    if constexpr (D == 2) {
      for (std::int64_t b = std::max<std::int64_t>(k[1] - 1, 0); b <= std::min(k[1] + 1, dims_[1] - 1); ++b)
        row(b * dims_[0]);
    } else {
      for (std::int64_t cz = std::max<std::int64_t>(k[2] - 1, 0); cz <= std::min(k[2] + 1, dims_[2] - 1); ++cz)
        for (std::int64_t b = std::max<std::int64_t>(k[1] - 1, 0); b <= std::min(k[1] + 1, dims_[1] - 1); ++b)
          row((cz * dims_[1] + b) * dims_[0]);
    }
  }

  std::size_t first_ = 0;
  double cell_ = 1.0, inv_ = 1.0;
  std::array<double, D> origin_{};
  std::array<std::int64_t, D> dims_{};
  std::vector<std::uint32_t> cell_of_, start_, order_;
  CellSortScratch scratch_;  // kept between builds: no allocation per step
};

}  // namespace sph
