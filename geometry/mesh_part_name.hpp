#pragma once
// A mesh part's boundary group name ([mesh] prefix + the part's name, e.g. an OBJ `g` group)
// becomes a tag, and so a name in outputs (force monitors, frames): it follows the name rule
// of libsph/params/name_rule.hpp like every other name, or sphgeom refuses the case.
#include <string>

namespace sph {

// Throws InputError naming `where` (the case's [mesh] file entry), the mesh file (with the line
// of the part's `g`/`o` statement for an OBJ file), the part, the resulting name and the rule,
// unless prefix + part follows the name rule.
void check_mesh_part_name(const std::string& where, const std::string& mesh_file, const std::string& part,
                          const std::string& prefix);

}  // namespace sph
