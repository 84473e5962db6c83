#pragma once
// Which boundary model a case's walls, parts and bodies use ([physics] boundary): the paper's
// repulsive force of eq. (6) (repulsive_particles.hpp, repulsive_walls.hpp), or dummy wall
// particles that carry the fluid's pressure (dummy_particles.hpp).
#include <cstdint>
#include <stdexcept>
#include <string>

namespace sph {

enum class BoundaryKind : std::uint8_t { Repulsive = 0, Dummy = 1 };

inline const char* boundary_kind_name(BoundaryKind k) { return k == BoundaryKind::Dummy ? "dummy" : "repulsive"; }
inline BoundaryKind boundary_kind(const std::string& s) {
  if (s == "repulsive") return BoundaryKind::Repulsive;
  if (s == "dummy") return BoundaryKind::Dummy;
  throw std::invalid_argument("unknown boundary model '" + s + "' (allowed: repulsive, dummy)");
}

}  // namespace sph
