#include "solid_fill.hpp"

#include "params/input_error.hpp"
#include "solid_query.hpp"

#include <fmt/format.h>

#include <cmath>

namespace sph::mesh {

std::vector<Eigen::Vector3d> solid_fill(const TriMesh& m, double spacing) {
  return solid_fill(m, spacing, Eigen::Vector3d::Constant(0.5 * spacing));
}

std::vector<Eigen::Vector3d> solid_fill(const TriMesh& m, double spacing,
                                        const Eigen::Vector3d& origin) {
  if (!(spacing > 0) || !std::isfinite(spacing))
    throw InputError(fmt::format("{}: fill spacing must be positive, got {}", m.source, spacing));
  const SolidQuery q(m);  // refuses open meshes
  Eigen::Vector3d lo, hi;
  bounding_box(m, lo, hi);
  Eigen::Array3d n0, n1;
  for (int a = 0; a < 3; ++a) {
    n0[a] = std::ceil((lo[a] - origin[a]) / spacing);
    n1[a] = std::floor((hi[a] - origin[a]) / spacing);
  }
  const double count = (n1 - n0 + 1).max(0.0).prod();
  if (count > 2e9)
    throw InputError(fmt::format("{}: spacing {} gives {:.3g} lattice points in the bounding box",
                                 m.source, spacing, count));
  const double surface_tol = 1e-9 * spacing;
  std::vector<Eigen::Vector3d> out;
  for (long k = static_cast<long>(n0[2]); k <= static_cast<long>(n1[2]); ++k)
    for (long j = static_cast<long>(n0[1]); j <= static_cast<long>(n1[1]); ++j)
      for (long i = static_cast<long>(n0[0]); i <= static_cast<long>(n1[0]); ++i) {
        const Eigen::Vector3d p = origin + spacing * Eigen::Vector3d(i, j, k);
        if (q.inside(p) && q.distance(p) > surface_tol) out.push_back(p);
      }
  return out;
}

}  // namespace sph::mesh
