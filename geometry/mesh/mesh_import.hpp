#pragma once
// CAD import: reads a triangle mesh with assimp (STL ascii/binary, OBJ, PLY, OFF), places it
// in the case frame and checks that it is a usable solid boundary.
//
// Checks (each failure is an sph::InputError naming the file and what is wrong where):
//  * the file exists, is not empty, has a supported extension and assimp can parse it;
//  * it has triangles; no triangle has a NaN/Inf vertex;
//  * degenerate (zero-area) triangles: up to 5 % of them are dropped with a warning
//    (TriMesh::warnings, also printed to stderr); more than that, or all, is an error;
//  * closed and manifold: every edge of every part used by exactly two triangles.
//    Open-mesh policy: an open or non-manifold mesh is refused unless
//    MeshPlacement::allow_open is set; then it loads with TriMesh::closed = false, can be
//    sampled into boundary particles, but SolidQuery and solid_fill refuse it (the inside of
//    an open surface is undefined).
//  * orientation is made consistent and outward (positive volume); a surface that cannot be
//    oriented (Moebius-like) is refused.
// Triangle indices in messages are 0-based, in file order.
#include "obj_writer.hpp"
#include "tri_mesh.hpp"

#include <optional>
#include <string>

namespace sph::mesh {

struct MeshPlacement {
  std::string file;
  double scale = 1.0;  // applied first (CAD in mm: 0.001)
  Eigen::Vector3d translate = Eigen::Vector3d::Zero();  // applied last
  double rotate_z_deg = 0.0;  // about the z axis through the file origin, after scaling
  // Then rotations by rotate_deg (degrees about x, then y, then z) about `centre` (the file's
  // coordinates after scaling; none: the centre of the mesh's bounding box, so that a part turned
  // in place stays where it was put); all zero: no step (old case files place as before).
  Eigen::Vector3d rotate_deg = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> centre;
  // Empty: one part per named group/node/mesh of the file (OBJ "g"/"o", STL "solid name");
  // non-empty: the whole file is one part with this name.
  std::string tag;
  bool allow_open = false;  // see the open-mesh policy above
};

TriMesh load_mesh(const MeshPlacement& placement);

}  // namespace sph::mesh
