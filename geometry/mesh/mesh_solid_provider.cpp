#include "mesh_solid_provider.hpp"

#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "load_progress.hpp"
#include "mesh_import.hpp"
#include "params/input_error.hpp"
#include "solid_fill.hpp"
#include "solid_query.hpp"
#include "surface_sampler.hpp"

namespace sph::mesh {

namespace {

// The first part whose inside holds p (0 when none does).
int part_of(const SolidQuery& q, const Eigen::Vector3d& p) {
  for (int k = 0; k < q.num_parts(); ++k)
    if (q.inside_part(p, k)) return k;
  return 0;
}

// A surface sample moved up to `inset` along its inward normal: the deepest of eight depths that
// stays inside, so a slab thinner than twice the inset gets its middle and a wedge (the roof's
// eaves) a point inside it; the sample itself where none does.
Eigen::Vector3d set_into_solid(const SolidQuery& q, const Eigen::Vector3d& p, const Eigen::Vector3d& n, double inset) {
  Eigen::Vector3d best_p = p;
  double best = 0.0;
  for (int j = 1; j <= 8; ++j) {
    const Eigen::Vector3d c = p - (inset * j / 8.0) * n;
    const double d = q.inside(c) ? q.distance(c) : -1.0;
    if (d > 0 && d >= best * (1.0 - 1e-9)) {
      best = d;
      best_p = c;
    }
  }
  return best_p;
}

struct MeshSolid final : SolidProvider {
  std::optional<SolidQuery> query;  // none for an open mesh

  bool blocks(const Vec<3>& p, double keep_dist) const override {
    if (!query) return false;
    for (int d = 0; d < 3; ++d)
      if (p[d] < lo[d] - keep_dist || p[d] > hi[d] + keep_dist) return false;
    return query->inside(p) || query->distance(p) < keep_dist - inset;
  }
  double clearance(const Vec<3>& p) const override {
    if (!query) return -1.0;
    return query->inside(p) ? 0.0 : query->distance(p);
  }
};

}  // namespace

std::unique_ptr<SolidProvider> load_mesh_solid(const MeshRequest& req) {
  auto s = std::make_unique<MeshSolid>();
  std::error_code ec;
  LoadProgress progress(fmt::format("'{}' ({:.1f} MB)", req.file,
                                    static_cast<double>(std::filesystem::file_size(req.file, ec)) / 1e6));
  try {
    progress.stage("reading and checking the triangles");
    MeshPlacement pl;
    pl.file = req.file;
    pl.scale = req.scale;
    pl.translate = req.translate;
    pl.rotate_z_deg = req.rotate_z_deg;
    pl.rotate_deg = req.rotate_deg;
    if (req.has_centre) pl.centre = req.centre;
    pl.tag = req.tag;
    pl.allow_open = req.allow_open;
    const TriMesh m = load_mesh(pl);
    bounding_box(m, s->lo, s->hi);
    s->part_names = m.part_names;
    SurfaceSamples ss;
    if (req.dummy_depth <= 0) {
      progress.stage(fmt::format("sampling the surface of {} triangles", m.triangles.size()));
      ss = sample_surface(m, req.spacing);
      s->points = ss.points;
      s->point_part = ss.part;
    }
    progress.stage("building the inside test");
    if (m.closed) s->query.emplace(m);
    if (req.dummy_depth > 0) {
      if (!s->query)
        throw InputError(fmt::format("{}: boundary = \"dummy\" fills the solid, so it needs a closed mesh, and this "
                                     "one is open (allowed: a closed mesh, or boundary = \"repulsive\")", req.file));
      progress.stage("filling the solid with dummy particles");
      const Eigen::Vector3d origin(req.dummy_anchor[0], req.dummy_anchor[1], req.dummy_anchor[2]);
      for (const auto& p : solid_fill(m, req.spacing, origin)) {
        if (s->query->distance(p) > req.dummy_depth) continue;
        s->points.push_back(p);
        s->point_part.push_back(part_of(*s->query, p));
      }
    } else if (req.inset > 0) {
      if (!s->query)
        throw InputError(fmt::format("{}: inset moves the boundary particles into the solid, so it needs a closed "
                                     "mesh, and this one is open (allowed: a closed mesh, or inset = 0)", req.where));
      progress.stage("setting the boundary particles into the solid");
      s->inset = req.inset;
      for (std::size_t k = 0; k < ss.points.size(); ++k)
        s->points[k] = set_into_solid(*s->query, ss.points[k], ss.normals[k], req.inset);
    }
    if (req.solid) {
      if (!s->query)
        throw InputError(fmt::format("{}: fill = \"solid\" needs a closed mesh, and this one is open", req.file));
      progress.stage("filling the inside");
      for (const auto& p : solid_fill(m, req.spacing)) {
        // leave out interior points that would crowd the surface particles
        if (s->query->distance(p) < 0.5 * req.spacing) continue;
        s->points.push_back(p);
        s->point_part.push_back(part_of(*s->query, p));
      }
    }
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", req.where, e.what()));
  }
  return s;
}

void register_mesh_loader() { set_mesh_loader(&load_mesh_solid); }

}  // namespace sph::mesh
