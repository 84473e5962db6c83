#pragma once
// Walls given by equations (Section 2.2, "boundary equations"): an infinite plane, or a finite
// planar patch spanned by D-1 orthogonal edge vectors from a corner (a segment in 2D, a
// rectangle in 3D). They repel fluid with eq. (6) using the distance to the wall and need
// no boundary particles.
#include <algorithm>
#include <array>
#include <cstdint>

#include "core/vec.hpp"

namespace sph {

template <int D>
struct AnalyticWall {
  enum class Type : std::uint8_t { Plane = 0, Patch = 1 };
  Type type = Type::Plane;
  Vec<D> point = Vec<D>::Zero();
  Vec<D> normal = Vec<D>::UnitX();  // unit; into the fluid
  std::array<Vec<D>, D - 1> edges = [] {  // zero for a plane (Eigen leaves {} uninitialised)
    std::array<Vec<D>, D - 1> e;
    e.fill(Vec<D>::Zero());
    return e;
  }();
  std::int32_t tag = -1;
  bool active = true;  // a gate is deactivated at t = 0
  bool gate = false;

  // Closest point of the wall to p.
  Vec<D> closest(const Vec<D>& p) const {
    const Vec<D> rel = p - point;
    if (type == Type::Plane) return p - rel.dot(normal) * normal;
    Vec<D> c = point;
    for (const auto& e : edges) c += std::clamp(rel.dot(e) / e.squaredNorm(), 0.0, 1.0) * e;
    return c;
  }
  // Distance and unit direction from the wall to p. For a plane the distance is signed
  // (negative behind the wall); a patch is two-sided.
  double distance(const Vec<D>& p, Vec<D>& n) const {
    if (type == Type::Plane) {
      n = normal;
      return (p - point).dot(normal);
    }
    const Vec<D> d = p - closest(p);
    const double r = d.norm();
    n = r > 0 ? Vec<D>(d / r) : normal;
    return r;
  }
  // True when p is behind an infinite plane (a particle that went through the wall).
  bool behind(const Vec<D>& p, double tol) const {
    return active && type == Type::Plane && (p - point).dot(normal) < -tol;
  }
};

}  // namespace sph
