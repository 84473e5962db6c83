#include "surface_sampler.hpp"

#include "mesh_topology.hpp"
#include "params/input_error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace sph::mesh {
namespace {

// Triangle adjacency across edges within a part (only edges used by exactly two triangles).
std::vector<std::vector<int>> neighbours(const TriMesh& m) {
  std::unordered_map<std::uint64_t, std::vector<int>> edges;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t)
    for (int k = 0; k < 3; ++k) {
      const auto u = static_cast<std::uint64_t>(m.triangles[t][k]);
      const auto v = static_cast<std::uint64_t>(m.triangles[t][(k + 1) % 3]);
      edges[std::min(u, v) << 32 | std::max(u, v)].push_back(t);
    }
  std::vector<std::vector<int>> nb(m.triangles.size());
  for (const auto& [key, ts] : edges)
    if (ts.size() == 2 && m.tri_part[ts[0]] == m.tri_part[ts[1]]) {
      nb[ts[0]].push_back(ts[1]);
      nb[ts[1]].push_back(ts[0]);
    }
  for (auto& n : nb) std::sort(n.begin(), n.end());
  return nb;
}

}  // namespace

SurfaceSamples sample_surface(const TriMesh& input, double spacing) {
  if (!(spacing > 0) || !std::isfinite(spacing))
    throw InputError(fmt::format("{}: sampling spacing must be positive, got {}", input.source,
                                 spacing));
  const double expected = surface_area(input) / (spacing * spacing);
  if (expected > 2e9)
    throw InputError(fmt::format("{}: spacing {} would give about {:.3g} boundary points",
                                 input.source, spacing, expected));
  TriMesh m = input;
  if (check_edges(m).closed()) orient_outward(m);

  Eigen::Vector3d lo, hi;
  bounding_box(m, lo, hi);
  const double len = std::max((hi - lo).norm(), spacing);
  const double plane_tol = 1e-9 * len;
  const auto nb = neighbours(m);
  const int nt = static_cast<int>(m.triangles.size());
  std::vector<Eigen::Vector3d> unit(nt);
  std::vector<char> ok(nt);
  for (int t = 0; t < nt; ++t) {
    const Eigen::Vector3d c = triangle_cross(m, t);
    ok[t] = c.norm() > 1e-14 * len * len;
    unit[t] = ok[t] ? Eigen::Vector3d(c.normalized()) : Eigen::Vector3d::Zero();
  }

  SurfaceSamples out;
  std::vector<int> region_of(nt, -1);
  std::vector<int> region;
  std::unordered_set<std::uint64_t> taken;
  int nregions = 0;
  for (int seed = 0; seed < nt; ++seed) {
    if (region_of[seed] >= 0 || !ok[seed]) continue;
    // Flood-fill the coplanar, equally oriented neighbours of the seed.
    const Eigen::Vector3d n = unit[seed];
    const double d = n.dot(m.vertices[m.triangles[seed][0]]);
    region.assign(1, seed);
    region_of[seed] = nregions;
    for (std::size_t i = 0; i < region.size(); ++i)
      for (int q : nb[region[i]]) {
        if (region_of[q] >= 0 || !ok[q] || unit[q].dot(n) < 1 - 1e-10) continue;
        bool flat = true;
        for (int v : m.triangles[q]) flat = flat && std::abs(n.dot(m.vertices[v]) - d) <= plane_tol;
        if (!flat) continue;
        region_of[q] = nregions;
        region.push_back(q);
      }
    ++nregions;
    std::sort(region.begin(), region.end());

    // In-plane frame: u horizontal (or x on horizontal faces), v = n x u.
    Eigen::Vector3d u = Eigen::Vector3d::UnitZ().cross(n);
    if (u.norm() < 0.1) u = Eigen::Vector3d::UnitX() - n.x() * n;
    u.normalize();
    const Eigen::Vector3d v = n.cross(u);
    const Eigen::Vector3d origin = d * n;  // the world origin projected onto the plane
    // Faces normal to a coordinate axis use the cell-centred lattice (i + 1/2, j + 1/2) so
    // that boxes on multiples of the spacing are covered exactly. Other regions (curved
    // surfaces are one region per triangle) get a lattice shifted by the R2 low-discrepancy
    // sequence of the region number: deterministic, and the expected count of a triangle
    // over the shifts is exactly its area / spacing^2, without bias from where the lattice
    // anchor falls relative to the triangle.
    Eigen::Vector2d shift(0.5, 0.5);
    if (n.cwiseAbs().maxCoeff() < 1 - 1e-12) {
      const double k = static_cast<double>(nregions);
      shift = Eigen::Vector2d(0.5 + 0.7548776662466927 * k, 0.5 + 0.5698402909980532 * k);
      shift -= shift.array().floor().matrix();
    }
    const int part = m.tri_part[seed];
    taken.clear();
    for (int t : region) {
      Eigen::Vector2d p2[3];
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d r = m.vertices[m.triangles[t][k]] - origin;
        p2[k] = Eigen::Vector2d(r.dot(u), r.dot(v)) / spacing;  // lattice units
      }
      const Eigen::Vector2d a = p2[0], e1 = p2[1] - a, e2 = p2[2] - a;
      const double det = e1.x() * e2.y() - e1.y() * e2.x();
      if (std::abs(det) < 1e-300) continue;
      const Eigen::Vector2d bl = a.cwiseMin(p2[1]).cwiseMin(p2[2]);
      const Eigen::Vector2d tr = a.cwiseMax(p2[1]).cwiseMax(p2[2]);
      // Lattice points sit at (i + shift.x, j + shift.y).
      const long i0 = static_cast<long>(std::ceil(bl.x() - shift.x()));
      const long i1 = static_cast<long>(std::floor(tr.x() - shift.x()));
      const long j0 = static_cast<long>(std::ceil(bl.y() - shift.y()));
      const long j1 = static_cast<long>(std::floor(tr.y() - shift.y()));
      const double eps = 1e-9;
      for (long j = j0; j <= j1; ++j)
        for (long i = i0; i <= i1; ++i) {
          const Eigen::Vector2d q(i + shift.x() - a.x(), j + shift.y() - a.y());
          const double s = (q.x() * e2.y() - q.y() * e2.x()) / det;
          const double w = (e1.x() * q.y() - e1.y() * q.x()) / det;
          if (s < -eps || w < -eps || s + w > 1 + eps) continue;
          const std::uint64_t key = static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32 |
                                    static_cast<std::uint32_t>(j);
          if (!taken.insert(key).second) continue;
          out.points.push_back(origin + spacing * ((i + shift.x()) * u + (j + shift.y()) * v));
          out.normals.push_back(n);
          out.part.push_back(part);
        }
    }
  }
  return out;
}

}  // namespace sph::mesh
