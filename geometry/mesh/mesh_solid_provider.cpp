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

struct MeshSolid final : SolidProvider {
  std::optional<SolidQuery> query;  // none for an open mesh

  bool blocks(const Vec<3>& p, double keep_dist) const override {
    if (!query) return false;
    for (int d = 0; d < 3; ++d)
      if (p[d] < lo[d] - keep_dist || p[d] > hi[d] + keep_dist) return false;
    return query->inside(p) || query->distance(p) < keep_dist;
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
    if (req.inset > 0 && req.dummy_depth <= 0) {
      if (!s->query)
        throw InputError(fmt::format("{}: inset moves the boundary particles into the solid, so it needs a closed "
                                     "mesh, and this one is open (allowed: a closed mesh, or inset = 0)", req.where));
      progress.stage("setting the boundary particles into the solid");
      for (std::size_t k = 0; k < s->points.size(); ++k) {
        // the deepest of eight depths up to inset along the inward normal: a slab thinner than twice
        // the inset gets its middle, a wedge (the roof's eaves) a point that stays inside
        double best = 0.0;
        for (int j = 1; j <= 8; ++j) {
          const Eigen::Vector3d p = ss.points[k] - (req.inset * j / 8.0) * ss.normals[k];
          const double d = s->query->inside(p) ? s->query->distance(p) : -1.0;
          if (d >= best * (1.0 - 1e-9) && d > 0) {
            best = d;
            s->points[k] = p;
          }
        }
      }
    }
    if (req.solid) {
      if (!s->query)
        throw InputError(fmt::format("{}: fill = \"solid\" needs a closed mesh, and this one is open", req.file));
      progress.stage("filling the inside");
      const int np = s->query->num_parts();
      for (const auto& p : solid_fill(m, req.spacing)) {
        // leave out interior points that would crowd the surface particles
        if (s->query->distance(p) < 0.5 * req.spacing) continue;
        int part = 0;
        for (int k = 0; k < np; ++k)
          if (s->query->inside_part(p, k)) { part = k; break; }
        s->points.push_back(p);
        s->point_part.push_back(part);
      }
    }
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", req.where, e.what()));
  }
  return s;
}

void register_mesh_loader() { set_mesh_loader(&load_mesh_solid); }

}  // namespace sph::mesh
