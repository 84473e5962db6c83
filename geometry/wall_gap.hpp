#pragma once
// The gap between a fluid box's particles and a plane wall it meets (issue 20). The lattice is
// chopped within r0 of every wall, so the gap is r0 where the box is a whole number of dx long,
// and up to r0 + dx on the far face where it is not: the water falls into that gap and shoots up
// the wall. sphgeom measures it on every face and says where it exceeds r0 and by how much.
#include <algorithm>
#include <optional>
#include <vector>

#include "boundary/analytic_wall.hpp"

namespace sph {

// The smallest distance from the kept fluid points of a box [lo, hi] to an infinite plane wall
// that chops it (a corner of the box within r0 of the wall or behind it); nullopt when the wall
// is no plane, does not reach the box or no point is in front of it.
template <int D>
std::optional<double> wall_gap(const Vec<D>& lo, const Vec<D>& hi, const std::vector<Vec<D>>& points,
                               const AnalyticWall<D>& w, double r0) {
  if (w.type != AnalyticWall<D>::Type::Plane || points.empty()) return std::nullopt;
  double nearest_corner = 1e300;
  for (int c = 0; c < (1 << D); ++c) {
    Vec<D> corner;
    for (int d = 0; d < D; ++d) corner[d] = (c >> d) & 1 ? hi[d] : lo[d];
    nearest_corner = std::min(nearest_corner, (corner - w.point).dot(w.normal));
  }
  if (nearest_corner >= r0) return std::nullopt;  // the wall chops nothing of this box
  double gap = 1e300;
  for (const auto& p : points) gap = std::min(gap, (p - w.point).dot(w.normal));
  return gap > 0 && gap < 1e300 ? std::optional<double>(gap) : std::nullopt;
}

}  // namespace sph
