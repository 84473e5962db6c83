#pragma once
// Removing points closer than a tolerance to an earlier point (first one wins), in O(n) with
// a hash of grid cells. Deterministic: keeps input order.
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/vec.hpp"

namespace sph {

template <int D>
std::vector<std::size_t> unique_points(const std::vector<Vec<D>>& pts, double tol) {
  auto key = [&](const std::array<std::int64_t, D>& k) {
    std::uint64_t h = 1469598103934665603ull;
    for (int d = 0; d < D; ++d) h = (h ^ static_cast<std::uint64_t>(k[d])) * 1099511628211ull;
    return h;
  };
  std::unordered_multimap<std::uint64_t, std::size_t> grid;
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    std::array<std::int64_t, D> c;
    for (int d = 0; d < D; ++d) c[d] = static_cast<std::int64_t>(std::floor(pts[i][d] / tol));
    bool dup = false;
    const int ncell = D == 2 ? 9 : 27;
    for (int o = 0; o < ncell && !dup; ++o) {
      std::array<std::int64_t, D> k;
      int r = o;
      for (int d = 0; d < D; ++d) {
        k[d] = c[d] + (r % 3) - 1;
        r /= 3;
      }
      auto range = grid.equal_range(key(k));
      for (auto it = range.first; it != range.second; ++it)
        if ((pts[it->second] - pts[i]).norm() < tol) {
          dup = true;
          break;
        }
    }
    if (!dup) {
      grid.emplace(key(c), i);
      keep.push_back(i);
    }
  }
  return keep;
}

}  // namespace sph
