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

// Above this many particles the bounding box and the cells are computed by all threads (the
// counts and their prefix sums stay serial).
constexpr std::size_t kBucketParallelMin = 4096;

template <int D>
void bucket_by_cell(const std::array<std::vector<double>, D>& x, std::size_t first, std::size_t last,
                    const std::array<double, D>& inv, std::array<double, D>& origin,
                    std::array<std::int64_t, D>& dims, std::vector<std::uint32_t>& cell_of,
                    std::vector<std::uint32_t>& start, const char* what) {
  const std::size_t n = last - first;
  const bool parallel = n > kBucketParallelMin;
  std::array<double, D> lo, hi;
  lo.fill(std::numeric_limits<double>::max());
  hi.fill(std::numeric_limits<double>::lowest());
  {
    double lo0 = lo[0], lo1 = lo[1], lo2 = lo[D - 1], hi0 = hi[0], hi1 = hi[1], hi2 = hi[D - 1];
    const double* x0 = x[0].data();
    const double* x1 = x[1].data();
    const double* x2 = x[D - 1].data();
#pragma omp parallel for simd reduction(min : lo0, lo1, lo2) reduction(max : hi0, hi1, hi2) schedule(static) if (parallel)
    for (std::size_t i = first; i < last; ++i) {
      lo0 = std::min(lo0, x0[i]);
      hi0 = std::max(hi0, x0[i]);
      lo1 = std::min(lo1, x1[i]);
      hi1 = std::max(hi1, x1[i]);
      if constexpr (D == 3) {
        lo2 = std::min(lo2, x2[i]);
        hi2 = std::max(hi2, x2[i]);
      }
    }
    lo[0] = lo0, lo[1] = lo1, hi[0] = hi0, hi[1] = hi1;
    if constexpr (D == 3) lo[2] = lo2, hi[2] = hi2;
  }
  std::size_t total = 1;
  for (int d = 0; d < D; ++d) {
    if (n == 0) lo[d] = hi[d] = 0.0;
    origin[d] = lo[d];
    dims[d] = static_cast<std::int64_t>(std::floor((hi[d] - lo[d]) * inv[d])) + 1;
    total *= static_cast<std::size_t>(dims[d]);
  }
  if (total > std::max<std::size_t>(64 * n + 1024, 1u << 20))
    throw std::runtime_error(std::string(what) +
                             ": particle cloud too sparse for a uniform grid (particles far outside the domain?)");
  cell_of.resize(n);
  start.assign(total + 1, 0);
  std::uint32_t* co = cell_of.data();
#pragma omp parallel for schedule(static) if (parallel)
  for (std::size_t i = 0; i < n; ++i) {
    std::int64_t c = 0;
    for (int d = D - 1; d >= 0; --d) {
      std::int64_t k = static_cast<std::int64_t>((x[d][first + i] - origin[d]) * inv[d]);
      k = std::clamp<std::int64_t>(k, 0, dims[d] - 1);
      c = c * dims[d] + k;
    }
    co[i] = static_cast<std::uint32_t>(c);
  }
  for (std::size_t i = 0; i < n; ++i) ++start[co[i] + 1];
  for (std::size_t c = 0; c < total; ++c) start[c + 1] += start[c];
}

}  // namespace sph
