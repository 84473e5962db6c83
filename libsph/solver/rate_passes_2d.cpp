// The pair passes of the 2D solver, for every kernel (rate_passes.hpp).
#include "solver/rate_passes_impl.hpp"

namespace sph {

template RatePasses<2> rate_passes<2>(KernelKind);

}  // namespace sph
