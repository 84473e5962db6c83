#pragma once
// The symmetry plane of a case ([domain] symmetry_axis, symmetry_at) as a MirrorPlane.
#include <fmt/format.h>

#include "params/input_error.hpp"
#include "params/param_set.hpp"
#include "symmetry/mirror_plane.hpp"

namespace sph {

template <int D>
MirrorPlane<D> mirror_plane(const ParamSet& dom) {
  MirrorPlane<D> m;
  const std::string a = dom.str("symmetry_axis");
  if (a == "none") return m;
  m.axis = a == "x" ? 0 : 1;
  if (m.axis == up_axis<D>())
    throw InputError(fmt::format("{}: symmetry_axis = \"{}\" is the vertical in {}D; allowed: {}", dom.where("symmetry_axis"),
                                 a, D, D == 2 ? "\"none\", \"x\"" : "\"none\", \"x\", \"y\""));
  m.at = dom.real("symmetry_at");
  return m;
}

}  // namespace sph
