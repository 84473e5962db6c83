#pragma once
// SIMD lanes for the pair loops: sums over neighbours accumulate into arrays indexed by the
// lane (double acc[kLanes]), which the compiler keeps in vector registers across all the rows
// of a particle; one horizontal sum per particle at the end (a reduction per row cost more than
// the pairs themselves).
#include <cstddef>

namespace sph {

#if defined(__AVX512F__)
inline constexpr int kLanes = 8;  // doubles per 512-bit register
#else
inline constexpr int kLanes = 4;
#endif

// The sum of the lanes.
inline double lane_sum(const double (&a)[kLanes]) {
  double s = 0;
  for (int l = 0; l < kLanes; ++l) s += a[l];
  return s;
}

}  // namespace sph
