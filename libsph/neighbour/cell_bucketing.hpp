#pragma once
// The counting sort shared by the neighbour grids (cell_list.hpp, sorted_cells.hpp): the
// bounding box of particles first..last), a uniform grid over it with the given inverse cell
// edge per axis, each particle's cell (x fastest), and the prefix sums start[c] of the cell
// counts. The caller places the particles in cell order from them.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace sph {

template <int D>
void bucket_by_cell(const std::array<std::vector<double>, D>& x, std::size_t first, std::size_t last,
                    const std::array<double, D>& inv, std::array<double, D>& origin,
                    std::array<std::int64_t, D>& dims, std::vector<std::uint32_t>& cell_of,
                    std::vector<std::uint32_t>& start, const char* what) {
  const std::size_t n = last - first;
  std::size_t total = 1;
  for (int d = 0; d < D; ++d) {
    const double* xd = x[d].data();
    double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
#pragma omp simd reduction(min : lo) reduction(max : hi)
    for (std::size_t i = first; i < last; ++i) {
      lo = std::min(lo, xd[i]);
      hi = std::max(hi, xd[i]);
    }
    if (n == 0) lo = hi = 0.0;
    origin[d] = lo;
    dims[d] = static_cast<std::int64_t>(std::floor((hi - lo) * inv[d])) + 1;
    total *= static_cast<std::size_t>(dims[d]);
  }
  if (total > std::max<std::size_t>(64 * n + 1024, 1u << 20))
    throw std::runtime_error(std::string(what) +
                             ": particle cloud too sparse for a uniform grid (particles far outside the domain?)");
  cell_of.resize(n);
  start.assign(total + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    std::int64_t c = 0;
    for (int d = D - 1; d >= 0; --d) {
      std::int64_t k = static_cast<std::int64_t>((x[d][first + i] - origin[d]) * inv[d]);
      k = std::clamp<std::int64_t>(k, 0, dims[d] - 1);
      c = c * dims[d] + k;
    }
    cell_of[i] = static_cast<std::uint32_t>(c);
    ++start[c + 1];
  }
  for (std::size_t c = 0; c < total; ++c) start[c + 1] += start[c];
}

}  // namespace sph
