#include "params/derived_params.hpp"

#include <algorithm>

namespace sph {

double lattice_spacing(const ParamSet& resolution) { return resolution.real("h") / resolution.real("h_over_dx"); }

RepulsionConstants repulsion_constants(const ParamSet& physics, double dx, double fluid_height) {
  RepulsionConstants c;
  c.r0 = physics.real("r0") > 0 ? physics.real("r0") : dx;
  c.D = physics.real("D") > 0 ? physics.real("D") : 5.0 * physics.real("g") * std::max(fluid_height, dx);
  return c;
}

}  // namespace sph
