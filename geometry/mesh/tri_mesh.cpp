#include "tri_mesh.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

namespace sph::mesh {

Eigen::Vector3d triangle_cross(const TriMesh& m, int t) {
  const auto& tri = m.triangles[t];
  const Eigen::Vector3d& a = m.vertices[tri[0]];
  return (m.vertices[tri[1]] - a).cross(m.vertices[tri[2]] - a);
}

double triangle_area(const TriMesh& m, int t) { return 0.5 * triangle_cross(m, t).norm(); }

double surface_area(const TriMesh& m, int part) {
  double a = 0.0;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t)
    if (part < 0 || m.tri_part[t] == part) a += triangle_area(m, t);
  return a;
}

double signed_volume(const TriMesh& m, int part) {
  // Reference point at the bounding-box centre keeps the sum well conditioned.
  Eigen::Vector3d lo, hi;
  bounding_box(m, lo, hi, part);
  const Eigen::Vector3d c = 0.5 * (lo + hi);
  double v = 0.0;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) {
    if (part >= 0 && m.tri_part[t] != part) continue;
    const auto& tri = m.triangles[t];
    v += (m.vertices[tri[0]] - c).dot((m.vertices[tri[1]] - c).cross(m.vertices[tri[2]] - c));
  }
  return v / 6.0;
}

int find_part(const TriMesh& m, std::string_view name) {
  for (int p = 0; p < static_cast<int>(m.part_names.size()); ++p)
    if (m.part_names[p] == name) return p;
  return -1;
}

void bounding_box(const TriMesh& m, Eigen::Vector3d& lo, Eigen::Vector3d& hi, int part) {
  lo.setConstant(std::numeric_limits<double>::infinity());
  hi.setConstant(-std::numeric_limits<double>::infinity());
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) {
    if (part >= 0 && m.tri_part[t] != part) continue;
    for (int v : m.triangles[t]) {
      lo = lo.cwiseMin(m.vertices[v]);
      hi = hi.cwiseMax(m.vertices[v]);
    }
  }
  if (lo.x() > hi.x()) lo.setZero(), hi.setZero();
}

void append(TriMesh& dst, const TriMesh& src) {
  const int off = static_cast<int>(dst.vertices.size());
  dst.vertices.insert(dst.vertices.end(), src.vertices.begin(), src.vertices.end());
  std::vector<int> part_map(src.part_names.size());
  for (std::size_t p = 0; p < src.part_names.size(); ++p) {
    int q = find_part(dst, src.part_names[p]);
    if (q < 0) {
      q = static_cast<int>(dst.part_names.size());
      dst.part_names.push_back(src.part_names[p]);
    }
    part_map[p] = q;
  }
  for (std::size_t t = 0; t < src.triangles.size(); ++t) {
    const auto& s = src.triangles[t];
    dst.triangles.push_back({s[0] + off, s[1] + off, s[2] + off});
    dst.tri_part.push_back(part_map[src.tri_part[t]]);
  }
  dst.closed = dst.closed && src.closed;
  dst.warnings.insert(dst.warnings.end(), src.warnings.begin(), src.warnings.end());
}

Eigen::Matrix3d rotation_xyz(const Eigen::Vector3d& deg) {
  const double k = M_PI / 180.0;
  return (Eigen::AngleAxisd(deg.z() * k, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(deg.y() * k, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(deg.x() * k, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

void rotate_mesh(TriMesh& m, const Eigen::Vector3d& deg, const Eigen::Vector3d& centre) {
  const Eigen::Matrix3d r = rotation_xyz(deg);
  for (auto& v : m.vertices) v = centre + r * (v - centre);
}

void transform_mesh(TriMesh& m, double scale, double rotate_z_deg,
                    const Eigen::Vector3d& translate) {
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(rotate_z_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (auto& v : m.vertices) v = r * (scale * v) + translate;
  if (scale < 0)  // a mirror turns the orientation inside out
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
}

}  // namespace sph::mesh
