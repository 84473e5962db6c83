#pragma once
// The particles of a symmetric run together with the ghosts (mirror images) of those within
// `reach` of the plane, as plain particles: for what samples the fluid by brute force at an
// interval (probes, gauges, surface pressure), so that it reads the scene's both sides.
#include "core/particles.hpp"
#include "symmetry/mirror_plane.hpp"

namespace sph {

// Into `out`, whose arrays keep their capacity from one sample to the next (no allocation).
template <int D>
void with_ghosts(const Particles<D>& P, const MirrorPlane<D>& m, double reach, Particles<D>& out) {
  out = P;
  if (!m.on()) return;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!m.reaches(P.pos(i), reach)) continue;
    Vec<D> v;
    for (int d = 0; d < D; ++d) v[d] = P.v[d][i];
    out.push(m.reflect(P.pos(i)), m.flip(v), P.m[i], P.rho[i], static_cast<Kind>(P.kind[i]), P.tag[i]);
    out.p.back() = P.p[i];
    out.id.back() = P.id[i];
  }
}
template <int D>
Particles<D> with_ghosts(const Particles<D>& P, const MirrorPlane<D>& m, double reach) {
  Particles<D> out;
  with_ghosts<D>(P, m, reach, out);
  return out;
}

}  // namespace sph
