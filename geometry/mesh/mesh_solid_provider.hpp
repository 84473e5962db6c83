#pragma once
// The MeshLoader of the case builder (geometry/solid_provider.hpp) on this library: a [[mesh]]
// entry is loaded with load_mesh, its surface sampled with sample_surface at the boundary
// spacing (one tag per part), optionally filled with solid_fill (fill = "solid"), and the fluid
// is kept out of it with SolidQuery (inside, or closer than r0 to the surface).
// An open mesh (allow_open) has no inside: it only gives surface particles, and the builder's
// distance test against boundary particles is what keeps the fluid away from it.
#include <memory>

#include "solid_provider.hpp"

namespace sph::mesh {

std::unique_ptr<SolidProvider> load_mesh_solid(const MeshRequest& req);

// set_mesh_loader(load_mesh_solid); call once at start-up (sphgeom does).
void register_mesh_loader();

}  // namespace sph::mesh
