#pragma once
// Where an inflow (open_region.hpp) creates particles: its buffer moves on its lattice at U, so
// the layer nearest the upstream face moves away from it; once that layer is a lattice spacing
// dx from the face, a copy of it one spacing upstream (same transverse positions, velocity,
// density and mass) enters the buffer. The layer is found from the positions alone (no state:
// a restart finds the same one).
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/particles.hpp"
#include "open/open_region.hpp"

namespace sph {

// The fluid particles of the layer to copy (empty when none is due).
template <int D>
std::vector<std::uint32_t> inflow_layer_due(const OpenRegion<D>& r, const Particles<D>& P, std::size_t nf, double dx) {
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < nf; ++i)
    if (r.contains(P.x, i)) nearest = std::min(nearest, r.from_upstream(P.x[r.axis][i]));
  std::vector<std::uint32_t> layer;
  if (!(nearest >= dx * (1.0 - 1e-9))) return layer;  // (none in the box: infinity, due, but nothing to copy)
  for (std::size_t i = 0; i < nf; ++i)
    if (r.contains(P.x, i) && r.from_upstream(P.x[r.axis][i]) < nearest + 0.5 * dx)
      layer.push_back(static_cast<std::uint32_t>(i));
  return layer;
}

// The copies of `layer` one spacing upstream, with new ids from next_id on.
template <int D>
Particles<D> upstream_copies(const OpenRegion<D>& r, const Particles<D>& P, const std::vector<std::uint32_t>& layer,
                             double dx, std::int64_t next_id) {
  Particles<D> q;
  const double shift = r.speed > 0 ? -dx : dx;
  for (const std::uint32_t i : layer) {
    Vec<D> x = P.pos(i);
    x[r.axis] += shift;
    q.push(x, P.vel(i), P.m[i], P.rho[i], Kind::Fluid, P.tag[i]);
    q.p.back() = P.p[i];
    q.id.back() = next_id++;
  }
  return q;
}

}  // namespace sph
