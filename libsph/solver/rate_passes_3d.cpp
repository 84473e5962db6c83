// The pair passes of the 3D solver, for every kernel (rate_passes.hpp), on one SIMD path:
// compiled once per path, with SPH_SIMD_PATH_ENUM and the path's flags (libsph/CMakeLists.txt).
#include "solver/rate_passes_impl.hpp"

namespace sph {

template RatePasses<3> rate_passes_on<3, SimdPath::SPH_SIMD_PATH_ENUM>(KernelKind);

}  // namespace sph
