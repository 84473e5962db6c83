#include "solid_query.hpp"

#include "mesh_topology.hpp"
#include "params/input_error.hpp"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <fmt/format.h>

#include <optional>

namespace sph::mesh {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
using Side = CGAL::Side_of_triangle_mesh<Mesh, K, CGAL::Default, Tree>;

Point pt(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

// One part as a CGAL surface mesh (built from the triangle soup, which also copes with
// vertices where two shells touch).
Mesh part_mesh(const TriMesh& m, int part) {
  std::vector<Point> pts;
  std::vector<std::vector<std::size_t>> faces;
  std::vector<int> map(m.vertices.size(), -1);
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    if (part >= 0 && m.tri_part[t] != part) continue;
    std::vector<std::size_t> f;
    for (int v : m.triangles[t]) {
      if (map[v] < 0) {
        map[v] = static_cast<int>(pts.size());
        pts.push_back(pt(m.vertices[v]));
      }
      f.push_back(static_cast<std::size_t>(map[v]));
    }
    faces.push_back(std::move(f));
  }
  namespace PMP = CGAL::Polygon_mesh_processing;
  if (!PMP::is_polygon_soup_a_polygon_mesh(faces)) PMP::orient_polygon_soup(pts, faces);
  Mesh out;
  PMP::polygon_soup_to_polygon_mesh(pts, faces, out);
  return out;
}

}  // namespace

struct SolidQuery::Impl {
  struct Part {
    Mesh mesh;
    std::optional<Tree> tree;
    std::optional<Side> side;
    Eigen::Vector3d lo, hi;
  };
  std::vector<std::unique_ptr<Part>> parts;
  Mesh all;
  std::optional<Tree> all_tree;
};

SolidQuery::SolidQuery(const TriMesh& m) : impl_(std::make_unique<Impl>()) {
  if (m.triangles.empty()) throw InputError(fmt::format("{}: mesh has no triangles", m.source));
  const EdgeReport er = check_edges(m);
  if (!m.closed || !er.closed())
    throw InputError(fmt::format(
        "{}: the inside test needs a closed mesh, this one has {} boundary and {} non-manifold "
        "edges (loaded with allow_open?)",
        m.source, er.boundary_edges, er.nonmanifold_edges));
  for (int p = 0; p < static_cast<int>(m.part_names.size()); ++p) {
    auto part = std::make_unique<Impl::Part>();
    part->mesh = part_mesh(m, p);
    bounding_box(m, part->lo, part->hi, p);
    if (part->mesh.number_of_faces() > 0) {
      part->tree.emplace(faces(part->mesh).first, faces(part->mesh).second, part->mesh);
      part->tree->build();
      part->side.emplace(*part->tree);
    }
    impl_->parts.push_back(std::move(part));
  }
  impl_->all = part_mesh(m, -1);
  impl_->all_tree.emplace(faces(impl_->all).first, faces(impl_->all).second, impl_->all);
  impl_->all_tree->build();
  impl_->all_tree->accelerate_distance_queries();
  // Force the lazily built search structure now, so that concurrent queries only read.
  impl_->all_tree->squared_distance(CGAL::ORIGIN);
}

SolidQuery::~SolidQuery() = default;
SolidQuery::SolidQuery(SolidQuery&&) noexcept = default;
SolidQuery& SolidQuery::operator=(SolidQuery&&) noexcept = default;

bool SolidQuery::inside_part(const Eigen::Vector3d& p, int part) const {
  if (part < 0 || part >= static_cast<int>(impl_->parts.size())) return false;
  const auto& pp = *impl_->parts[part];
  if (!pp.side || (p.array() < pp.lo.array()).any() || (p.array() > pp.hi.array()).any())
    return false;
  return (*pp.side)(pt(p)) != CGAL::ON_UNBOUNDED_SIDE;
}

bool SolidQuery::inside(const Eigen::Vector3d& p) const {
  for (int q = 0; q < static_cast<int>(impl_->parts.size()); ++q)
    if (inside_part(p, q)) return true;
  return false;
}

double SolidQuery::distance(const Eigen::Vector3d& p) const {
  return std::sqrt(CGAL::to_double(impl_->all_tree->squared_distance(pt(p))));
}

Eigen::Vector3d SolidQuery::closest_point(const Eigen::Vector3d& p) const {
  const Point c = impl_->all_tree->closest_point(pt(p));
  return {c.x(), c.y(), c.z()};
}

int SolidQuery::num_parts() const { return static_cast<int>(impl_->parts.size()); }

}  // namespace sph::mesh
