#pragma once
// A position as "x, y[, z]" with 4 decimals, for messages.
#include <string>

#include <fmt/format.h>

#include "core/vec.hpp"

namespace sph {

template <int D>
std::string format_position(const Vec<D>& r) {
  std::string s;
  for (int d = 0; d < D; ++d) s += fmt::format("{}{:.4f}", d ? ", " : "", r[d]);
  return s;
}

}  // namespace sph
