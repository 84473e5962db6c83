#pragma once
// An [[absorber]] zone (solver/absorbing_zone.hpp) is a box with min < max whose direction is an
// axis of the case; otherwise refused naming the entry.
#include <fmt/format.h>

#include "params/case_input.hpp"
#include "params/input_error.hpp"

namespace sph {

template <int D>
void check_absorbers(const CaseInput& in) {
  for (const ParamSet& e : in.list("absorber")) {
    const auto lo = e.vec<D>("min"), hi = e.vec<D>("max");
    for (int d = 0; d < D; ++d)
      if (!(hi[d] > lo[d])) throw InputError(e.where("max") + ": must exceed 'min' in every coordinate");
    const std::string& dir = e.str("direction");
    if (dir[1] - 'x' >= D)
      throw InputError(fmt::format("{} = \"{}\": the case is {}D; allowed: +x, -x, +y, -y", e.where("direction"), dir, D));
  }
}

}  // namespace sph
