#pragma once
// The hook through which the case builder (sphgeometry) uses a CAD mesh ([[mesh]] entries)
// without depending on the mesh library (sphmesh: assimp, CGAL), which itself links
// sphgeometry. sphmesh implements a MeshLoader (sph::mesh::register_mesh_loader() in
// geometry/mesh/mesh_solid_provider.hpp); a tool that wants [[mesh]] support registers it at
// start-up. Without a registered loader a case with [[mesh]] is refused with an InputError.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/vec.hpp"

namespace sph {

// One [[mesh]] entry, read and checked by the case builder.
struct MeshRequest {
  std::string file;        // resolved path (relative paths are taken from the case file's directory)
  std::string where;       // "case.toml:12: [mesh] file", for error messages
  double scale = 1.0;
  Vec<3> translate = Vec<3>::Zero();
  double rotate_z_deg = 0.0;
  Vec<3> rotate_deg = Vec<3>::Zero();  // about x, then y, then z, about centre
  bool has_centre = false;             // no centre: the mesh's bounding-box centre
  Vec<3> centre = Vec<3>::Zero();
  std::string tag;         // empty: one tag per named part of the mesh
  bool solid = false;      // fill = "solid": boundary particles inside as well as on the surface
  bool allow_open = false;
  double spacing = 0.0;    // boundary particle spacing ds
  double inset = 0.0;      // m: surface samples moved this deep into the solid (at most to its middle)
  // > 0: dummy wall particles instead (physics.boundary = "dummy"): the sites anchor + spacing k
  // inside the solid within this depth of its surface, no surface samples
  double dummy_depth = 0.0;
  Vec<3> dummy_anchor = Vec<3>::Zero();
};

// A loaded solid: its boundary particles (with part tags) and the test that keeps the fluid out.
struct SolidProvider {
  virtual ~SolidProvider() = default;
  std::vector<Vec<3>> points;           // boundary particles, deterministic order
  std::vector<int> point_part;          // index into part_names, one per point
  std::vector<std::string> part_names;  // tags
  double inset = 0.0;                   // m: how deep below the surface its surface particles sit
  // True when a fluid particle at p must be removed: inside the solid, or closer than
  // keep_dist to its surface particles (keep_dist - inset to the surface).
  virtual bool blocks(const Vec<3>& p, double keep_dist) const = 0;
  // Distance from p to the surface where p is outside the solid, 0 inside; a negative value
  // where the solid has no inside test (an open mesh).
  virtual double clearance(const Vec<3>& p) const = 0;
  // The solid's bounding box.
  Vec<3> lo = Vec<3>::Zero(), hi = Vec<3>::Zero();
};

// Throws sph::InputError (naming req.where and the file) for a mesh that cannot be used.
using MeshLoader = std::function<std::unique_ptr<SolidProvider>(const MeshRequest& req)>;

void set_mesh_loader(MeshLoader loader);  // empty: no mesh support
const MeshLoader& mesh_loader();

}  // namespace sph
