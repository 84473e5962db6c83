#pragma once
// A cell grid over the particles [first, last) of a particle set that is not the fluid (the
// dummy wall particles of a boundary model): build() puts that range in cell order (stable, so
// a range already in order stays as it is) and rows_near(x) gives the index ranges (into the
// whole set) of its cells around any point. The pair-loop engine walks them beside the fluid's.
#include <array>
#include <cstdint>
#include <vector>

#include "core/particles.hpp"
#include "neighbour/sorted_cells.hpp"

namespace sph {

template <int D>
class RangeGrid {
 public:
  using Range = typename SortedCells<D>::Range;
  static constexpr int kRows = SortedCells<D>::kRows;

  // Grid [first, last) of P with cells of edge `support` (the interaction radius) and reorder
  // every array of P in that range to cell order.
  void build(Particles<D>& P, std::size_t first, std::size_t last, double support) {
    first_ = static_cast<std::uint32_t>(first);
    n_ = last - first;
    for (int d = 0; d < D; ++d) x_[d].assign(P.x[d].begin() + first, P.x[d].begin() + last);
    cells_.build(x_, n_, support, 1, 1);
    if (cells_.identity()) return;
    const auto& o = cells_.order();
    auto reorder = [&](auto& a) {
      using T = typename std::decay_t<decltype(a)>::value_type;
      std::vector<T> tmp(n_);
      for (std::size_t q = 0; q < n_; ++q) tmp[q] = a[first + o[q]];
      std::copy(tmp.begin(), tmp.end(), a.begin() + first);
    };
    for (int d = 0; d < D; ++d) {
      reorder(P.x[d]);
      reorder(P.v[d]);
    }
    reorder(P.rho); reorder(P.p); reorder(P.m); reorder(P.kind); reorder(P.tag); reorder(P.id);
  }
  bool empty() const { return n_ == 0; }
  std::size_t first() const { return first_; }
  std::size_t last() const { return first_ + n_; }
  std::array<Range, kRows> rows_near(const double* xi) const {
    if (n_ == 0) {
      std::array<Range, kRows> r;
      r.fill({first_, first_});
      return r;
    }
    return cells_.rows_near(xi, first_);
  }
  std::size_t memory_bytes() const { return cells_.memory_bytes() + D * x_[0].capacity() * sizeof(double); }

 private:
  std::uint32_t first_ = 0;
  std::size_t n_ = 0;
  std::array<std::vector<double>, D> x_;  // the range's coordinates (the grid sorts them)
  SortedCells<D> cells_;
};

}  // namespace sph
