#pragma once
// Boundary particles on flat pieces of wall (Section 2.2: spacing dx/2 by default): a patch
// spanned by D-1 edge vectors from a corner (segment in 2D, parallelogram in 3D), and the
// surface of an axis-aligned box.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/vec.hpp"

namespace sph {

// Grid of points on the patch, edges included; each edge is divided into equal steps no
// longer than `spacing`.
template <int D>
std::vector<Vec<D>> sample_patch(const Vec<D>& corner, const std::array<Vec<D>, D - 1>& edges, double spacing) {
  std::array<long, D - 1> n;
  std::size_t total = 1;
  for (int e = 0; e < D - 1; ++e) {
    n[e] = std::max(1L, static_cast<long>(std::ceil(edges[e].norm() / spacing - 1e-9)));
    total *= static_cast<std::size_t>(n[e] + 1);
  }
  std::vector<Vec<D>> out;
  out.reserve(total);
  for (std::size_t c = 0; c < total; ++c) {
    std::size_t r = c;
    Vec<D> p = corner;
    for (int e = 0; e < D - 1; ++e) {
      const long k = static_cast<long>(r % (n[e] + 1));
      r /= (n[e] + 1);
      p += (static_cast<double>(k) / n[e]) * edges[e];
    }
    out.push_back(p);
  }
  return out;
}

// The 2*D faces of the box [lo, hi]; points on shared edges appear more than once (the
// caller removes duplicates).
template <int D>
std::vector<Vec<D>> sample_box_surface(const Vec<D>& lo, const Vec<D>& hi, double spacing) {
  std::vector<Vec<D>> out;
  for (int axis = 0; axis < D; ++axis)
    for (int side = 0; side < 2; ++side) {
      Vec<D> corner = lo;
      corner[axis] = side ? hi[axis] : lo[axis];
      std::array<Vec<D>, D - 1> edges;
      int e = 0;
      for (int d = 0; d < D; ++d) {
        if (d == axis) continue;
        edges[e] = Vec<D>::Zero();
        edges[e][d] = hi[d] - lo[d];
        ++e;
      }
      auto pts = sample_patch<D>(corner, edges, spacing);
      out.insert(out.end(), pts.begin(), pts.end());
    }
  return out;
}

}  // namespace sph
