#pragma once
// Cheap sanity check of a mesh file's header before assimp sees it: OFF and PLY headers
// declare element counts, and assimp believes them (assimp-testmodels' invalid/OutOfMemory.off
// declares 3.5e9 vertices in 309 bytes and makes assimp spin for minutes). A header that
// declares more elements than the file can hold is refused with sph::InputError.
#include <cstdint>
#include <string>

namespace sph::mesh {

// ext: lower-case extension with the dot (".off", ".ply"); other formats pass unchecked.
void precheck_mesh_file(const std::string& file, const std::string& ext, std::uintmax_t size);

}  // namespace sph::mesh
