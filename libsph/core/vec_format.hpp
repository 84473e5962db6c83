#pragma once
// Coordinates for messages: "x, y[, z]", each value as fmt's {:g}, or with a fixed number of
// decimals (format_position: 4).
#include <cstddef>
#include <string>

#include <fmt/format.h>

#include "core/vec.hpp"

namespace sph {

// The first n values of v (a Vec or a std::vector); decimals < 0: {:g}.
template <class V>
std::string format_coords(const V& v, std::size_t n, int decimals = -1) {
  std::string s;
  for (std::size_t d = 0; d < n; ++d) {
    if (d) s += ", ";
    s += decimals < 0 ? fmt::format("{:g}", double(v[d])) : fmt::format("{:.{}f}", double(v[d]), decimals);
  }
  return s;
}

template <int D>
std::string format_position(const Vec<D>& r) {
  return format_coords(r, D, 4);
}

}  // namespace sph
