#include "boundary/boundary_model.hpp"
#include "boundary/dummy_particles.hpp"
#include "boundary/repulsive_particles.hpp"
#include "boundary/repulsive_walls.hpp"

namespace sph {

std::vector<BoundaryModelInfo> boundary_models() {
  return {{RepulsiveParticles<3>::kName, RepulsiveParticles<3>::layout(),
           "eq. (6) from boundary particles, reaction eq. (8) per tagged group"},
          {RepulsiveWalls<3>::kName, RepulsiveWalls<3>::layout(),
           "eq. (6) from analytic planes and patches (distance to the wall), reaction eq. (8)"},
          {DummyParticles<3>::kName, DummyParticles<3>::layout(),
           "dummy wall particles with the fluid's pressure extrapolated (Adami et al. 2012), in the continuity "
           "and momentum sums; force per tagged group from the pressure and viscous terms"}};
}

}  // namespace sph
