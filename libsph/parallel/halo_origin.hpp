#pragma once
// The origin of a distributed run's fluid grid: the lower corner of all ranks' fluid, the same
// bits as one process's box (min is exact in any order). Each rank takes its own particles and
// the halo copies it computes exactly (halo <= 1): the far copies' positions drift off through
// a step (their neighbours are not all there), and every particle is some rank's own.
#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "parallel/comm.hpp"

namespace sph {

template <int D>
std::array<double, D> halo_origin(const std::array<std::vector<double>, D>& x, std::size_t n,
                                  const std::vector<std::uint8_t>& halo, const Comm& comm) {
  std::array<double, D> o;
  o.fill(std::numeric_limits<double>::max());
  for (std::size_t i = 0; i < n; ++i)
    if (halo.empty() || halo[i] <= 1)
      for (int d = 0; d < D; ++d) o[d] = std::min(o[d], x[d][i]);
  comm.min(o.data(), D);
  return o;
}

}  // namespace sph
