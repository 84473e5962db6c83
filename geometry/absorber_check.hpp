#pragma once
// An [[absorber]] zone (solver/absorbing_zone.hpp) is a box with min < max whose direction is an
// axis of the case; otherwise refused naming the entry.
#include <fmt/format.h>

#include "params/case_input.hpp"
#include "params/input_error.hpp"
#include "placement_checks.hpp"

namespace sph {

template <int D>
void check_absorbers(const CaseInput& in) {
  for (const ParamSet& e : in.list("absorber")) {
    box_corners<D>(e);
    const std::string& dir = e.str("direction");
    if (dir[1] - 'x' >= D)
      throw InputError(fmt::format("{} = \"{}\": the case is {}D; allowed: +x, -x, +y, -y", e.where("direction"), dir, D));
  }
}

}  // namespace sph
