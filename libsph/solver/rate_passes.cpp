// The passes of the selected SIMD path (rate_passes.hpp).
#include "solver/rate_passes.hpp"

namespace sph {

template <int D>
RatePasses<D> rate_passes(KernelKind k) {
#ifdef SPH_SIMD_PATHS
  switch (selected_simd_path()) {
    case SimdPath::Avx512: return rate_passes_on<D, SimdPath::Avx512>(k);
    case SimdPath::Avx2: return rate_passes_on<D, SimdPath::Avx2>(k);
    case SimdPath::Scalar: break;
  }
#endif
  return rate_passes_on<D, SimdPath::Scalar>(k);
}

template RatePasses<2> rate_passes<2>(KernelKind);
template RatePasses<3> rate_passes<3>(KernelKind);

}  // namespace sph
