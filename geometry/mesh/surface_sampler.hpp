#pragma once
// Boundary particles on a mesh surface. Liang et al. (2010, Sec. 2) place boundary particles
// at half the initial fluid spacing "to reduce the roughness of the wall"; the caller passes
// that spacing. Each planar face region (connected coplanar triangles of one part) is covered
// by one square lattice of the given spacing, cell-centred, anchored at the projection of the
// world origin and aligned with the horizontal in-plane direction (with x for horizontal
// faces); a lattice point belongs to the region when it lies in one of its triangles. So
// shared edges of coplanar triangles never double points, faces of boxes whose sides are
// multiples of the spacing get exactly area/spacing^2 points at spacing/2 from the edges,
// and the count elsewhere is about area/spacing^2. Fully deterministic (no random numbers).
#include "tri_mesh.hpp"

#include <vector>

namespace sph::mesh {

struct SurfaceSamples {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> normals;  // outward unit normals
  std::vector<int> part;                 // index into TriMesh::part_names
};

// Orientation: a closed mesh is (re)oriented outward first (consistent winding, positive
// volume); an open one (allow_open) keeps the file's winding. Throws sph::InputError when
// spacing is not positive.
SurfaceSamples sample_surface(const TriMesh& m, double spacing);

}  // namespace sph::mesh
