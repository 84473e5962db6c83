#pragma once
// Eq. (8), the reaction of a boundary group: the force of the fluid on it is minus the sum of
// m_i f_i over the fluid particles it repels (f per unit mass), added up per tagged group.
#include <cstdint>

#include "core/vec.hpp"

namespace sph {

// groups: the force sums, one per tag (-1: an untagged boundary, whose reaction is not kept).
template <int D>
void add_reaction(Vec<D>* groups, std::int32_t tag, double mi, const Vec<D>& f) {
  if (tag >= 0) groups[tag] -= mi * f;
}

}  // namespace sph
