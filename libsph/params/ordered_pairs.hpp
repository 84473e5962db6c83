#pragma once
// Parameters that come as a lower and an upper bound must be in order (damping.min_time <=
// damping.max_time): checked by sphgeom on the case file and by sphrun after its --set values.
#include <fmt/format.h>

#include "params/case_input.hpp"
#include "params/input_error.hpp"

namespace sph {

inline void check_ordered_pairs(const CaseInput& in) {
  struct Pair {
    const char *section, *lo, *hi;
  };
  for (const Pair& p : {Pair{"damping", "min_time", "max_time"}}) {
    const ParamSet& s = in[p.section];
    if (s.real(p.lo) > s.real(p.hi))
      throw InputError(fmt::format("{} = {:g} is above {} = {:g}; allowed: {} <= {}", s.where(p.lo), s.real(p.lo),
                                   p.hi, s.real(p.hi), p.lo, p.hi));
  }
}

}  // namespace sph
