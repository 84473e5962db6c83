#pragma once
// Below this many fluid particles the solver's loops run on one thread: the work per loop is then
// smaller than the cost of waking and joining threads.
#include <cstddef>

namespace sph {

inline constexpr std::size_t kParallelMin = 4096;

}  // namespace sph
