#pragma once
// Edge-use analysis and outward orientation of a TriMesh. A part is a closed solid when every
// edge of it is used by exactly two of its triangles; only then are the inside test and the
// solid fill defined, and only then can "outward" be decided by the sign of the volume.
#include "tri_mesh.hpp"

namespace sph::mesh {

struct EdgeReport {
  int edges = 0;               // distinct undirected edges (per part)
  int boundary_edges = 0;      // used by one triangle: the mesh is open there
  int nonmanifold_edges = 0;   // used by three or more triangles
  int misoriented_edges = 0;   // used twice in the same direction
  // One example of each problem: end points of the edge and the part it belongs to.
  Eigen::Vector3d boundary_a, boundary_b, nonmanifold_a, nonmanifold_b;
  int boundary_part = -1, nonmanifold_part = -1;
  bool closed() const { return boundary_edges == 0 && nonmanifold_edges == 0; }
};

// Counts edge uses per part (edges are keyed by part and vertex indices, so parts sharing
// vertices are still checked on their own).
EdgeReport check_edges(const TriMesh& m);

struct OrientResult {
  int flipped = 0;           // triangles whose winding was reversed
  bool orientable = true;    // false: some connected surface cannot be oriented consistently
};

// Makes the winding consistent across manifold edges of each connected surface, then, for
// closed surfaces, outward: a shell's volume is made positive, or negative when it lies
// inside an odd number of other shells of the same part (a cavity).
OrientResult orient_outward(TriMesh& m);

}  // namespace sph::mesh
