#pragma once
// Closed triangle surface of a union of axis-aligned boxes minus other boxes (a wall with
// door and window holes, say). The space is cut by every box plane into a rectilinear grid,
// each grid cell is in or out, and the faces between in and out cells are emitted: no
// T-junctions, every edge used twice, outward winding. The caller must avoid two cells that
// touch only along an edge (that would be non-manifold); house_model.cpp never builds one.
#include "tri_mesh.hpp"

#include <string>
#include <vector>

namespace sph::mesh {

struct Box {
  Eigen::Vector3d lo, hi;
};

TriMesh box_solid(const std::vector<Box>& add, const std::vector<Box>& cut,
                  const std::string& part_name);

}  // namespace sph::mesh
