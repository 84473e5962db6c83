#pragma once
// SIMD lanes for the pair loops: sums over neighbours accumulate into arrays indexed by the
// lane (double acc[kLanes]), which the compiler keeps in vector registers across all the rows
// of a particle; one horizontal sum per particle at the end (a reduction per row cost more than
// the pairs themselves). 8 lanes on every SIMD path (simd_path.hpp: one 512-bit or two 256-bit
// registers), so that every path adds a particle's terms in the same order.
#include <cstddef>

namespace sph {

inline constexpr int kLanes = 8;

// The sum of the lanes.
inline double lane_sum(const double (&a)[kLanes]) {
  double s = 0;
  for (int l = 0; l < kLanes; ++l) s += a[l];
  return s;
}

}  // namespace sph
