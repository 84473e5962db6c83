#pragma once
// Pair loops over the true neighbours only. The grid rows around a particle (sorted_cells.hpp)
// hold about 8 times more candidates than neighbours within 2h in 3D; evaluating the pair
// terms (a square root and two divisions each) on every candidate cost more than the pairs
// themselves. So the candidates are first filtered by distance, 8 at a time (AVX-512 compare
// and compress, or a branch-free scalar loop), into a buffer of indices (sized once to the
// largest candidate count seen), and body(j, l)
// then runs on the buffer in chunks of kLanes lanes (l = lane), which the compiler vectorises
// with gathered loads. The last chunk is padded with the particle itself, whose pair terms are
// all zero (r_ij = 0, v_ij = 0), so body needs no mask.
#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#define SPH_FILTER_AVX512 1
#endif

#include "neighbour/simd_lanes.hpp"

namespace sph {

template <int D>
class NeighbourFilter {
 public:
  // For the particle `self` at xi: calls body(j, l) for every j of `rows` (index ranges into
  // the coordinate arrays X[0..D)) with |x_j - xi|^2 < r2max, self included (it pads the
  // chunks). Returns the number of such j, self included. kPad = false: no pads (the last chunk
  // runs its lanes one by one), for a query point xi that is not x_self (a ghost's).
  template <bool kPad = true, class Rows, class Body>
  std::size_t run(const Rows& rows, const double* const* X, const double* xi, double r2max, std::uint32_t self,
                  Body&& body) {
    std::size_t cand = 0;
    for (const auto& rg : rows) cand += rg.end - rg.begin;
    if (idx_.size() < cand + 8 + kLanes) idx_.resize(2 * (cand + 8 + kLanes));  // grows rarely, then stays
    std::uint32_t* idx = idx_.data();
    const std::size_t k = collect(rows, X[0], X[1], X[D - 1], xi[0], xi[1], xi[D - 1], r2max, idx);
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

 private:
  // The indices of `rows` within r2max of (x0, x1, x2) into idx (room for every candidate + 8);
  // returns how many. Its own small loop (values, no captures), so that the count and the
  // pointers stay in registers.
  template <class Rows>
  static std::size_t collect(const Rows& rows, const double* __restrict X0, const double* __restrict X1,
                             const double* __restrict X2, double x0, double x1, double x2, double r2max,
                             std::uint32_t* __restrict idx) {
    std::size_t k = 0;
#ifdef SPH_FILTER_AVX512
    const __m512d px = _mm512_set1_pd(x0), py = _mm512_set1_pd(x1), pz = _mm512_set1_pd(x2),
                  lim = _mm512_set1_pd(r2max);
    const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    auto chunk = [=](std::uint32_t s, __mmask8 keep, std::uint32_t* out) __attribute__((always_inline)) {
      const __m512d dx = _mm512_sub_pd(px, _mm512_loadu_pd(X0 + s));
      const __m512d dy = _mm512_sub_pd(py, _mm512_loadu_pd(X1 + s));
      __m512d r2 = _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx));
      if constexpr (D == 3) {
        const __m512d dz = _mm512_sub_pd(pz, _mm512_loadu_pd(X2 + s));
        r2 = _mm512_fmadd_pd(dz, dz, r2);
      }
      const __mmask8 m = _mm512_mask_cmp_pd_mask(keep, r2, lim, _CMP_LT_OQ);
      const __m256i ids = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(s)), iota);
      // compress in a register, then store (the memory form is slow on some processors)
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), _mm256_maskz_compress_epi32(m, ids));
      return static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(m)));
    };
#endif
    for (const auto& rg : rows) {
      std::uint32_t j = rg.begin;
#ifdef SPH_FILTER_AVX512
      for (; j + 8 <= rg.end; j += 8) k += chunk(j, 0xFF, idx + k);
      if (j < rg.end && rg.end >= 8) {  // the 8 indices ending at the row's end, the first ones masked off
        const std::uint32_t s = rg.end - 8;
        k += chunk(s, static_cast<__mmask8>(0xFFu << (j - s)), idx + k);
        j = rg.end;
      }
#endif
      for (; j < rg.end; ++j) {
        const double d0 = x0 - X0[j], d1 = x1 - X1[j], d2 = D == 3 ? x2 - X2[j] : 0.0;
        idx[k] = j;
        k += d0 * d0 + d1 * d1 + d2 * d2 < r2max ? 1 : 0;
      }
    }
    return k;
  }

  std::vector<std::uint32_t> idx_;  // the kept indices of one particle, then kLanes pads
};

}  // namespace sph
