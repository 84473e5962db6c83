#pragma once
// Pair loops over the true neighbours only. The grid rows around a particle (sorted_cells.hpp)
// hold about 8 times more candidates than neighbours within 2h in 3D; evaluating the pair
// terms (a square root and two divisions each) on every candidate cost more than the pairs
// themselves. So the candidates are first filtered by distance (distance_filter.hpp: AVX-512
// or AVX2 compare and compress, or a branch-free scalar loop, by the pass's SIMD path) into a
// buffer of indices (sized once to the largest candidate count seen), and body(j, l)
// then runs on the buffer in chunks of kLanes lanes (l = lane), which the compiler vectorises
// with gathered loads. The last chunk is padded with the particle itself, whose pair terms are
// all zero (r_ij = 0, v_ij = 0), so body needs no mask.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "neighbour/distance_filter.hpp"
#include "neighbour/simd_lanes.hpp"
#include "neighbour/simd_path.hpp"

namespace sph {

template <int D>
class NeighbourFilter {
 public:
  // For the particle `self` at xi: calls body(j, l) for every j of `rows` (index ranges into
  // the coordinate arrays X[0..D)) with |x_j - xi|^2 < r2max, self included (it pads the
  // chunks). Returns the number of such j, self included. S: the filter kernel
  // (distance_filter.hpp); the caller checks that the CPU has it. kPad = false: no pads (the
  // last chunk runs its lanes one by one), for a query point xi that is not x_self (a ghost's).
  template <SimdPath S = kBuildSimdPath, bool kPad = true, class Rows, class Body>
  std::size_t run(const Rows& rows, const double* const* X, const double* xi, double r2max, std::uint32_t self,
                  Body&& body) {
    std::uint32_t* idx = reserve(rows);
    const std::size_t k = collect<S>(rows, X, xi, r2max, idx);
    if constexpr (kPad) {
      for (int p = 0; p < kLanes; ++p) idx[k + p] = self;
      for (std::size_t q = 0; q < k; q += kLanes) {
#pragma omp simd
        for (int l = 0; l < kLanes; ++l) body(static_cast<std::size_t>(idx[q + l]), l);
      }
    } else {
      std::size_t q = 0;
      for (; q + kLanes <= k; q += kLanes) {
#pragma omp simd
        for (int l = 0; l < kLanes; ++l) body(static_cast<std::size_t>(idx[q + l]), l);
      }
      for (int l = 0; q + static_cast<std::size_t>(l) < k; ++l) body(static_cast<std::size_t>(idx[q + l]), l);
    }
    return k;
  }

  // The kept indices alone, in row order (for tests): a view of the buffer until the next call.
  template <SimdPath S, class Rows>
  const std::uint32_t* indices(const Rows& rows, const double* const* X, const double* xi, double r2max,
                               std::size_t& count) {
    std::uint32_t* idx = reserve(rows);
    count = collect<S>(rows, X, xi, r2max, idx);
    return idx;
  }

 private:
  template <class Rows>
  std::uint32_t* reserve(const Rows& rows) {
    std::size_t cand = 0;
    for (const auto& rg : rows) cand += rg.end - rg.begin;
    if (idx_.size() < cand + 8 + kLanes) idx_.resize(2 * (cand + 8 + kLanes));  // grows rarely, then stays
    return idx_.data();
  }

  // Path S's kernel.
  template <SimdPath S, class Rows>
  static std::size_t collect(const Rows& rows, const double* const* X, const double* xi, double r2max,
                             std::uint32_t* idx) {
#ifdef SPH_FILTER_X86
    if constexpr (S == SimdPath::Avx512)
      return filter_avx512<D>(rows, X[0], X[1], X[D - 1], xi[0], xi[1], xi[D - 1], r2max, idx);
    else if constexpr (S == SimdPath::Avx2)
      return filter_avx2<D>(rows, X[0], X[1], X[D - 1], xi[0], xi[1], xi[D - 1], r2max, idx);
    else
#endif
      return filter_scalar<D>(rows, X[0], X[1], X[D - 1], xi[0], xi[1], xi[D - 1], r2max, idx);
  }

  std::vector<std::uint32_t> idx_;  // the kept indices of one particle, then kLanes pads
};

}  // namespace sph
