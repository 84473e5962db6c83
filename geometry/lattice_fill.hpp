#pragma once
// Fluid lattice (Section 2.4): points min + i dx (per axis) inside the box [min, max].
#include <cmath>
#include <vector>

#include "core/vec.hpp"

namespace sph {

template <int D>
std::vector<Vec<D>> lattice_points(const Vec<D>& lo, const Vec<D>& hi, double dx) {
  std::array<long, D> n;
  std::size_t total = 1;
  for (int d = 0; d < D; ++d) {
    n[d] = hi[d] >= lo[d] ? static_cast<long>(std::floor((hi[d] - lo[d]) / dx + 1e-9)) + 1 : 0;
    total *= static_cast<std::size_t>(n[d]);
  }
  std::vector<Vec<D>> out;
  out.reserve(total);
  std::array<long, D> k{};
  for (std::size_t c = 0; c < total; ++c) {
    std::size_t r = c;
    Vec<D> p;
    for (int d = 0; d < D; ++d) {
      k[d] = static_cast<long>(r % n[d]);
      r /= n[d];
      p[d] = lo[d] + k[d] * dx;
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace sph
