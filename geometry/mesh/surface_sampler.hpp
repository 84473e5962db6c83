#pragma once
// Boundary particles on a mesh surface. Liang et al. (2010, Sec. 2) place boundary particles
// at half the initial fluid spacing "to reduce the roughness of the wall"; the caller passes
// that spacing. Each planar face region (connected coplanar triangles of one part) is covered
// by one square lattice of the given spacing, anchored at the projection of the world origin
// onto the plane and aligned with the horizontal in-plane direction (with x on horizontal
// faces); a lattice point belongs to the region when it lies in one of its triangles, so
// shared edges of coplanar triangles never double points.
//  * Faces normal to a coordinate axis use the cell-centred lattice: a box whose sides lie on
//    multiples of the spacing gets exactly area/spacing^2 points, spacing/2 from its edges.
//  * Other regions (a curved surface is one region per triangle) get the lattice shifted by
//    the R2 low-discrepancy sequence of the region number, so that the count of small
//    triangles is unbiased: about area/spacing^2 in total (within 1-2 % on a sphere).
// Points of neighbouring non-coplanar regions are not merged, so two points across such an
// edge may be closer than the spacing. Fully deterministic (no random numbers).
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
