// The pair passes of the 2D solver, for every kernel (rate_passes.hpp), on one SIMD path:
// compiled once per path, with SPH_SIMD_PATH_ENUM and the path's flags (libsph/CMakeLists.txt).
#include "solver/rate_passes_impl.hpp"

namespace sph {

template RatePasses<2> rate_passes_on<2, SimdPath::SPH_SIMD_PATH_ENUM>(KernelKind);

}  // namespace sph
