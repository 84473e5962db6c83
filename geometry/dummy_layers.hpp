#pragma once
// The layout of the dummy-particle boundary model (boundary/dummy_particles.hpp): sites of a
// square lattice of spacing dx inside the solid, to the depth that the kernel support reaches
// from the first fluid row at dx/2 in front of the surface. A wall (plane or patch) gets the
// sites behind it; a patch also those within that depth beyond its edges, so that its layers
// close the corners with its neighbours; a box (a part or a body) the sites of its own lattice,
// cell-centred (dx/2 inside its faces), within that depth of its surface.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "boundary/analytic_wall.hpp"
#include "core/vec.hpp"

namespace sph {

// Layers behind a surface: the rows at dx/2, 3dx/2, ... within 2h of the surface, so that fluid
// pressed onto the wall (a block landing on the bed squeezes it out) meets a second row rather
// than a gap between the particles of one (at h = dx: two rows, the second carrying pressure
// only while fluid is within 2h of it).
inline int dummy_layer_count(double h, double dx) {
  return std::max(1, static_cast<int>(std::ceil(2.0 * h / dx - 0.5 - 1e-9)));
}

// The sites anchor + dx k inside [lo, hi] for which keep(site) holds.
template <int D, class Keep>
std::vector<Vec<D>> lattice_sites(const Vec<D>& anchor, double dx, const Vec<D>& lo, const Vec<D>& hi, Keep&& keep) {
  std::array<long, D> k0, n;
  std::size_t total = 1;
  for (int d = 0; d < D; ++d) {
    k0[d] = static_cast<long>(std::ceil((lo[d] - anchor[d]) / dx - 1e-9));
    const long k1 = static_cast<long>(std::floor((hi[d] - anchor[d]) / dx + 1e-9));
    n[d] = std::max(0L, k1 - k0[d] + 1);
    total *= static_cast<std::size_t>(n[d]);
  }
  std::vector<Vec<D>> out;
  for (std::size_t c = 0; c < total; ++c) {
    std::size_t r = c;
    Vec<D> p;
    for (int d = 0; d < D; ++d) {
      p[d] = anchor[d] + dx * static_cast<double>(k0[d] + static_cast<long>(r % n[d]));
      r /= n[d];
    }
    if (keep(p)) out.push_back(p);
  }
  return out;
}

// Where p lies relative to wall w: its depth behind the surface (negative in front), and whether
// it lies within the patch's outline grown by `grow` along its edges (a plane: always).
template <int D>
double depth_behind(const AnalyticWall<D>& w, const Vec<D>& p) {
  return -(p - w.point).dot(w.normal);
}
template <int D>
bool within_outline(const AnalyticWall<D>& w, const Vec<D>& p, double grow) {
  if (w.type == AnalyticWall<D>::Type::Plane) return true;
  const Vec<D> rel = p - w.point;
  for (int k = 0; k < D - 1; ++k) {
    const double len = w.edges[k].norm();
    const double s = rel.dot(w.edges[k]) / len;
    if (s < -grow || s > len + grow) return false;
  }
  return true;
}

// The dummy sites of wall w in the domain [lo, hi]: depth in (0, depth], within the outline
// grown by depth.
template <int D>
std::vector<Vec<D>> wall_layers(const AnalyticWall<D>& w, const Vec<D>& anchor, double dx, double depth,
                                const Vec<D>& lo, const Vec<D>& hi) {
  Vec<D> blo = lo, bhi = hi;
  if (w.type == AnalyticWall<D>::Type::Patch) {  // the patch's box, grown by the depth
    Vec<D> plo = w.point, phi = w.point;
    for (int c = 0; c < (1 << (D - 1)); ++c) {
      Vec<D> q = w.point;
      for (int k = 0; k < D - 1; ++k)
        if (c & (1 << k)) q += w.edges[k];
      plo = plo.cwiseMin(q);
      phi = phi.cwiseMax(q);
    }
    blo = blo.cwiseMax(Vec<D>(plo.array() - 2 * depth));
    bhi = bhi.cwiseMin(Vec<D>(phi.array() + 2 * depth));
  }
  for (int d = 0; d < D; ++d)  // an axis-aligned plane: only its slab
    if (std::abs(std::abs(w.normal[d]) - 1.0) < 1e-12) {
      const double a = w.point[d], b = w.point[d] - w.normal[d] * depth;
      blo[d] = std::max(blo[d], std::min(a, b) - 1e-9 * dx);
      bhi[d] = std::min(bhi[d], std::max(a, b) + 1e-9 * dx);
    }
  return lattice_sites<D>(anchor, dx, blo, bhi, [&](const Vec<D>& p) {
    const double z = depth_behind(w, p);
    return z > 1e-9 * dx && z <= depth + 1e-9 * dx && within_outline(w, p, depth);
  });
}

// The sites of the box [lo, hi]'s own cell-centred lattice within `depth` of its surface.
template <int D>
std::vector<Vec<D>> box_layers(const Vec<D>& lo, const Vec<D>& hi, double dx, double depth) {
  const Vec<D> anchor = Vec<D>(lo.array() + 0.5 * dx);
  return lattice_sites<D>(anchor, dx, lo, hi, [&](const Vec<D>& p) {
    double inner = 1e300;
    for (int d = 0; d < D; ++d) inner = std::min({inner, p[d] - lo[d], hi[d] - p[d]});
    return inner > 0 && inner <= depth + 1e-9 * dx;
  });
}

}  // namespace sph
