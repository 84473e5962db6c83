#pragma once
// TriMesh: an indexed triangle mesh split into named parts (walls, roof, floor, ...).
// Parts are what the case builder attaches force monitors to (Liang et al. 2010, Sec. 6:
// "forces experienced by different parts of the house are monitored").
#include <Eigen/Dense>
#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace sph::mesh {

struct TriMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
  std::vector<int> tri_part;                  // part index of each triangle
  std::vector<std::string> part_names;
  std::string source;                 // file or generator, used in error messages
  bool closed = true;                 // every edge used by exactly two triangles
  std::vector<std::string> warnings;  // non-fatal notes from loading (dropped triangles, ...)
};

// Area-weighted normal (|n| = 2 * area) of triangle t.
Eigen::Vector3d triangle_cross(const TriMesh& m, int t);
double triangle_area(const TriMesh& m, int t);
// Sum of triangle areas, of one part or (part < 0) of all.
double surface_area(const TriMesh& m, int part = -1);
// Enclosed volume by the divergence theorem; positive for outward-oriented closed parts.
double signed_volume(const TriMesh& m, int part = -1);
// Index of the part with this name, -1 if none.
int find_part(const TriMesh& m, std::string_view name);
// Axis-aligned bounds of one part or (part < 0) of all vertices used by triangles.
void bounding_box(const TriMesh& m, Eigen::Vector3d& lo, Eigen::Vector3d& hi, int part = -1);
// Appends src to dst; src parts keep their names (a name already in dst is merged).
void append(TriMesh& dst, const TriMesh& src);
// The placement rule of MeshPlacement: scale, then rotate about z, then translate.
void transform_mesh(TriMesh& m, double scale, double rotate_z_deg,
                    const Eigen::Vector3d& translate);
// The rotation of MeshPlacement::rotate_deg: degrees about x, then y, then z, about `centre`.
Eigen::Matrix3d rotation_xyz(const Eigen::Vector3d& deg);
void rotate_mesh(TriMesh& m, const Eigen::Vector3d& deg, const Eigen::Vector3d& centre);

}  // namespace sph::mesh
