#pragma once
// Inside test and distance to the surface of a closed TriMesh, on CGAL's AABB tree. The case
// builder uses it to chop the initial fluid lattice (Liang et al. 2010, Sec. 2: "placed on a
// rectangular lattice ... chopped by the boundaries"; the nearest fluid particle is r0 from a
// wall). CGAL stays behind the pimpl. Queries are const and safe to call from several threads
// once constructed.
#include "tri_mesh.hpp"

#include <memory>

namespace sph::mesh {

class SolidQuery {
 public:
  // Throws sph::InputError when the mesh is open or non-manifold (TriMesh::closed false or
  // any edge not used exactly twice) or has no triangles.
  explicit SolidQuery(const TriMesh& m);
  ~SolidQuery();
  SolidQuery(SolidQuery&&) noexcept;
  SolidQuery& operator=(SolidQuery&&) noexcept;

  // Inside any part (points on the surface count as inside).
  bool inside(const Eigen::Vector3d& p) const;
  // Inside the given part.
  bool inside_part(const Eigen::Vector3d& p, int part) const;
  // Unsigned distance to the nearest triangle of any part.
  double distance(const Eigen::Vector3d& p) const;
  // Nearest point on the surface.
  Eigen::Vector3d closest_point(const Eigen::Vector3d& p) const;
  int num_parts() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sph::mesh
