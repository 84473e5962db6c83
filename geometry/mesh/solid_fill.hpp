#pragma once
// Lattice points inside a closed TriMesh, for filling a solid with particles (e.g. a rigid
// block represented by particles). The lattice is origin + spacing * (i, j, k); the default
// origin spacing * (1/2, 1/2, 1/2) is cell-centred so that no point falls on a face of a
// solid whose faces lie on multiples of the spacing. Points on the surface are left out.
#include "tri_mesh.hpp"

#include <vector>

namespace sph::mesh {

std::vector<Eigen::Vector3d> solid_fill(const TriMesh& m, double spacing);
std::vector<Eigen::Vector3d> solid_fill(const TriMesh& m, double spacing,
                                        const Eigen::Vector3d& origin);

}  // namespace sph::mesh
