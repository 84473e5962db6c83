#pragma once
// Fluid lattice (Section 2.4): the sites min + cell index * cell + motif of a lattice
// (core/lattice.hpp) inside the box [min, max]; for the square lattice, min + i dx per axis.
#include <array>
#include <cmath>
#include <vector>

#include "core/lattice.hpp"

namespace sph {

template <int D>
std::vector<Vec<D>> lattice_points(const Vec<D>& lo, const Vec<D>& hi, const Lattice<D>& L) {
  std::array<long, D> n;
  std::size_t total = 1;
  for (int d = 0; d < D; ++d) {
    n[d] = hi[d] >= lo[d] ? static_cast<long>(std::floor((hi[d] - lo[d]) / L.cell[d] + 1e-9)) + 1 : 0;
    total *= static_cast<std::size_t>(n[d]);
  }
  std::vector<Vec<D>> out;
  out.reserve(total * L.motif.size());
  for (std::size_t c = 0; c < total; ++c) {
    std::size_t r = c;
    Vec<D> corner;
    for (int d = 0; d < D; ++d) {
      corner[d] = lo[d] + static_cast<double>(r % n[d]) * L.cell[d];
      r /= n[d];
    }
    for (const auto& m : L.motif) {
      const Vec<D> p = corner + m;
      bool inside = true;
      for (int d = 0; d < D; ++d) inside = inside && p[d] <= hi[d] + 1e-9 * L.cell[d];
      if (inside) out.push_back(p);
    }
  }
  return out;
}

}  // namespace sph
