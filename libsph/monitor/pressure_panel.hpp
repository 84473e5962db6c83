#pragma once
// Force on a surface from the pressure on it (a check of eq. 8's force, without its spikes): a
// panel (a segment in 2D, a parallelogram in 3D, from `corner` along `edges`) sampled at n points
// per edge (cell centres), each point's surface pressure (surface_pressure.hpp) times its area,
// against the panel's normal n (pointing into the fluid): F = -sum_k p_k A_k n. A dry point (no
// particle within 2h) counts zero. Under a symmetry plane, a point beyond it reads the pressure at
// its mirror image, so F is the whole panel's.
#include <array>
#include <cmath>

#include "core/particles.hpp"
#include "monitor/surface_pressure.hpp"
#include "symmetry/mirror_plane.hpp"

namespace sph {

template <int D>
struct Panel {
  Vec<D> corner = Vec<D>::Zero(), normal = Vec<D>::Zero();  // normal: unit, toward the fluid
  std::array<Vec<D>, D - 1> edges{};
  int samples = 8;  // per edge
  double area() const {
    if constexpr (D == 2) {
      return edges[0].norm();
    } else {
      const Vec<D>& a = edges[0];
      const Vec<D>& b = edges[1];
      return Vec<D>(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]).norm();
    }
  }
};

template <int D>
struct PanelForce {
  Vec<D> force = Vec<D>::Zero();
  double wet = 0;  // fraction of the sample points with fluid
};

template <int D, class Kernel>
PanelForce<D> panel_force(const Particles<D>& P, const Kernel& W, double h, double g, const Panel<D>& pan,
                          bool wall_particles, const MirrorPlane<D>& mirror = {}) {
  // the particles within 4h of the panel's box (surface_pressure looks that far)
  Vec<D> lo = pan.corner, hi = pan.corner;
  auto grow = [&](const Vec<D>& q) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  };
  grow(pan.corner + pan.edges[0]);
  if constexpr (D == 3) {
    grow(pan.corner + pan.edges[1]);
    grow(pan.corner + pan.edges[0] + pan.edges[1]);
  }
  if (mirror.on() && hi[mirror.axis] > mirror.at)  // the mirror images of the points beyond the plane
    lo[mirror.axis] = std::min(lo[mirror.axis], mirror.reflect(hi[mirror.axis]));
  Particles<D> near;
  for (std::size_t i = 0; i < P.size(); ++i) {
    bool in = true;
    for (int d = 0; d < D; ++d) in = in && P.x[d][i] > lo[d] - 4 * h && P.x[d][i] < hi[d] + 4 * h;
    if (!in) continue;
    Vec<D> v;
    for (int d = 0; d < D; ++d) v[d] = P.v[d][i];
    near.push(P.pos(i), v, P.m[i], P.rho[i], static_cast<Kind>(P.kind[i]), P.tag[i]);
    near.p.back() = P.p[i];
  }
  PanelForce<D> out;
  const int n = pan.samples;
  const int n2 = D == 3 ? n : 1;
  const double dA = pan.area() / (n * n2);
  int wet = 0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n2; ++b) {
      Vec<D> r = pan.corner + ((a + 0.5) / n) * pan.edges[0];
      if constexpr (D == 3) r += ((b + 0.5) / n2) * pan.edges[1];
      if (mirror.on() && r[mirror.axis] > mirror.at) r = mirror.reflect(r);
      const double p = surface_pressure<D>(near, W, h, g, r, wall_particles);
      if (!std::isfinite(p)) continue;
      ++wet;
      out.force -= (p * dA) * pan.normal;
    }
  out.wet = static_cast<double>(wet) / (n * n2);
  return out;
}

}  // namespace sph
