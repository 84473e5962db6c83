// The pair passes of the 3D solver, for every kernel (rate_passes.hpp).
#include "solver/rate_passes_impl.hpp"

namespace sph {

template RatePasses<3> rate_passes<3>(KernelKind);

}  // namespace sph
