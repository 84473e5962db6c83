#pragma once
// Openings of a solid too narrow for the fluid at a resolution (a door, a window, the gap under a
// raised floor): the fluid keeps `keep` from every surface (r0, or dx/2 with dummy walls), so a
// region that air reaches only through an opening of half-width below `keep` stays dry however
// the water comes. On a voxel grid over the solid's box, each voxel's clearance (distance to the
// surface outside the solid) is taken once; the regions with clearance above `keep` that do not
// connect to the grid's edge through such voxels are the closed-off ones, and the widest path
// from each to the edge (voxels added in decreasing clearance, joined by union-find) gives the
// half-width of its opening and where it is.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include "core/vec.hpp"
#include "solid_provider.hpp"

namespace sph {

struct ClosedRegion {
  double volume = 0;          // m^3 of voxels with clearance above keep, cut off
  double half_width = 0;      // of the widest opening that leads to it: the clearance there
  Vec<3> opening = Vec<3>::Zero();  // where that opening is (its narrowest voxel)
  Vec<3> inside = Vec<3>::Zero();   // the region's most open voxel
};

// Regions of at least min_volume closed off at `keep` around solid s; `max_voxels` caps the grid.
inline std::vector<ClosedRegion> closed_regions(const SolidProvider& s, double keep, double min_volume,
                                                std::size_t max_voxels = 400000) {
  std::vector<ClosedRegion> out;
  if (!(keep > 0)) return out;
  const double margin = 2.0 * keep;
  const Vec<3> lo = Vec<3>(s.lo.array() - margin), hi = Vec<3>(s.hi.array() + margin);
  const Vec<3> ext = hi - lo;
  double step = 0.25 * keep;
  step = std::max(step, std::cbrt(ext.prod() / static_cast<double>(max_voxels)));
  std::array<long, 3> n;
  for (int d = 0; d < 3; ++d) n[d] = std::max(2L, static_cast<long>(std::ceil(ext[d] / step)) + 1);
  const std::size_t N = static_cast<std::size_t>(n[0] * n[1] * n[2]);
  auto ijk = [&](std::size_t v) {  // a voxel's integer coordinates
    return std::array<long, 3>{static_cast<long>(v % n[0]), static_cast<long>((v / n[0]) % n[1]),
                               static_cast<long>(v / (n[0] * n[1]))};
  };
  auto pos = [&](std::size_t v) {
    const auto [i, j, k] = ijk(v);
    return Vec<3>(lo[0] + i * step, lo[1] + j * step, lo[2] + k * step);
  };
  std::vector<double> c(N);
  for (std::size_t v = 0; v < N; ++v) {
    c[v] = s.clearance(pos(v));
    if (c[v] < 0) return out;  // no inside test: nothing to say
  }
  auto edge = [&](std::size_t v) {
    const auto [i, j, k] = ijk(v);
    return i == 0 || j == 0 || k == 0 || i == n[0] - 1 || j == n[1] - 1 || k == n[2] - 1;
  };
  auto neighbours = [&](std::size_t v, auto&& f) {
    const auto [i, j, k] = ijk(v);
    if (i > 0) f(v - 1);
    if (i < n[0] - 1) f(v + 1);
    if (j > 0) f(v - n[0]);
    if (j < n[1] - 1) f(v + n[0]);
    if (k > 0) f(v - n[0] * n[1]);
    if (k < n[2] - 1) f(v + n[0] * n[1]);
  };
  // voxels above keep reachable from the edge through voxels above keep
  std::vector<std::uint8_t> reach(N, 0);
  std::vector<std::size_t> stack;
  for (std::size_t v = 0; v < N; ++v)
    if (edge(v) && c[v] > keep) { reach[v] = 1; stack.push_back(v); }
  while (!stack.empty()) {
    const std::size_t v = stack.back();
    stack.pop_back();
    neighbours(v, [&](std::size_t u) {
      if (!reach[u] && c[u] > keep) { reach[u] = 1; stack.push_back(u); }
    });
  }
  // the closed-off regions: components of the other voxels above keep
  std::vector<std::int32_t> comp(N, -1);
  std::vector<ClosedRegion> regions;
  std::vector<std::size_t> best;  // each region's most open voxel
  for (std::size_t v0 = 0; v0 < N; ++v0) {
    if (reach[v0] || c[v0] <= keep || comp[v0] >= 0) continue;
    const auto id = static_cast<std::int32_t>(regions.size());
    ClosedRegion r;
    std::size_t b = v0, count = 0;
    comp[v0] = id;
    stack.assign(1, v0);
    while (!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      ++count;
      if (c[v] > c[b]) b = v;
      neighbours(v, [&](std::size_t u) {
        if (comp[u] < 0 && !reach[u] && c[u] > keep) { comp[u] = id; stack.push_back(u); }
      });
    }
    r.volume = static_cast<double>(count) * step * step * step;
    r.inside = pos(b);
    regions.push_back(r);
    best.push_back(b);
  }
  if (regions.empty()) return out;
  // widest paths: union-find over the voxels in decreasing clearance; the edge is one set
  std::vector<std::size_t> order(N);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return c[a] > c[b]; });
  const std::size_t EDGE = N;
  std::vector<std::size_t> parent(N + 1);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<std::uint8_t> added(N, 0);
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<std::uint8_t> done(regions.size(), 0);
  std::size_t left = regions.size();
  for (std::size_t v : order) {
    if (c[v] <= 0 || left == 0) break;  // inside the solid: sealed regions stay unjoined
    added[v] = 1;
    if (edge(v)) parent[find(v)] = find(EDGE);
    neighbours(v, [&](std::size_t u) {
      if (added[u]) parent[find(u)] = find(v);
    });
    for (std::size_t r = 0; r < regions.size(); ++r)
      if (!done[r] && added[best[r]] && find(best[r]) == find(EDGE)) {
        done[r] = 1;
        --left;
        regions[r].half_width = c[v];
        regions[r].opening = pos(v);
      }
  }
  for (std::size_t r = 0; r < regions.size(); ++r)
    if (done[r] && regions[r].volume >= min_volume) out.push_back(regions[r]);
  return out;
}

}  // namespace sph
