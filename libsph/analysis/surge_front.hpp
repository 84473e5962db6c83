#pragma once
// Surge front of a dam break: the largest horizontal (x) position of the fluid particles in
// the bottom layer (height below `layer` above the lowest fluid particle's bed level z = 0).
// Taking the bottom layer leaves out spray thrown ahead above the bed.
#include <algorithm>
#include <limits>

#include "io/frame.hpp"

namespace sph {

inline double surge_front(const Frame& f, double layer) {
  const int D = f.dim;
  double xf = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < f.size(); ++i)
    if (f.kind[i] == 0 && f.x[i * D + D - 1] < layer) xf = std::max(xf, f.x[i * D]);
  return xf;
}

}  // namespace sph
