#pragma once
// Writes a TriMesh as Wavefront OBJ with one "g <part>" group per part, so that load_mesh
// reads the parts back. Written to a temporary file next to path and renamed, so a reader
// never sees half a file. Throws sph::InputError when the file cannot be written.
#include "tri_mesh.hpp"

#include <string>

namespace sph::mesh {

void write_obj(const TriMesh& m, const std::string& path);

}  // namespace sph::mesh
