#include "solid_provider.hpp"

namespace sph {

namespace {
MeshLoader& loader_slot() {
  static MeshLoader loader;
  return loader;
}
}  // namespace

void set_mesh_loader(MeshLoader loader) { loader_slot() = std::move(loader); }
const MeshLoader& mesh_loader() { return loader_slot(); }

}  // namespace sph
