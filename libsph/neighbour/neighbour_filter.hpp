#pragma once
// Pair loops over the true neighbours only. The grid rows around a particle (sorted_cells.hpp)
// hold about 8 times more candidates than neighbours within 2h in 3D; evaluating the pair
// terms (a square root and two divisions each) on every candidate cost more than the pairs
// themselves. So the candidates are first filtered by distance, 8 at a time (AVX-512 compare
// and compress, or a branch-free scalar loop), into a small buffer of indices, and body(j, l)
// then runs on the buffer in chunks of kLanes lanes (l = lane), which the compiler vectorises
// with gathered loads. The last chunk is padded with the particle itself, whose pair terms are
// all zero (r_ij = 0, v_ij = 0), so body needs no mask. No storage outlives the call.
#include <cstddef>
#include <cstdint>

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#define SPH_FILTER_AVX512 1
#endif

#include "neighbour/simd_lanes.hpp"

namespace sph {

template <int D>
class NeighbourFilter {
 public:
  static constexpr int kCap = 256;  // indices held before the buffer is flushed

  // For the particle `self` at xi: calls body(j, l) for every j of `rows` (index ranges into
  // the coordinate arrays X[0..D)) with |x_j - xi|^2 < r2max, self included (it pads the
  // chunks). Returns the number of such j, self included.
  template <class Rows, class Body>
  std::size_t run(const Rows& rows, const double* const* X, const double* xi, double r2max, std::uint32_t self,
                  Body&& body) {
    std::size_t total = 0;
    int k = 0;
    for (const auto& rg : rows) {
      std::uint32_t j = rg.begin;
#ifdef SPH_FILTER_AVX512
      const __m512d px = _mm512_set1_pd(xi[0]), py = _mm512_set1_pd(xi[1]),
                    pz = _mm512_set1_pd(xi[D - 1]), lim = _mm512_set1_pd(r2max);
      const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
      auto chunk = [&](std::uint32_t s, __mmask8 keep) __attribute__((always_inline)) {
        if (k + 8 > kCap) k = flush(k, self, total, body);
        const __m512d dx = _mm512_sub_pd(px, _mm512_loadu_pd(X[0] + s));
        const __m512d dy = _mm512_sub_pd(py, _mm512_loadu_pd(X[1] + s));
        __m512d r2 = _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx));
        if constexpr (D == 3) {
          const __m512d dz = _mm512_sub_pd(pz, _mm512_loadu_pd(X[2] + s));
          r2 = _mm512_fmadd_pd(dz, dz, r2);
        }
        const __mmask8 m = _mm512_mask_cmp_pd_mask(keep, r2, lim, _CMP_LT_OQ);
        const __m256i ids = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(s)), iota);
        // compress in a register, then store (the memory form is slow on some processors)
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(idx_ + k), _mm256_maskz_compress_epi32(m, ids));
        k += __builtin_popcount(static_cast<unsigned>(m));
      };
      for (; j + 8 <= rg.end; j += 8) chunk(j, 0xFF);
      if (j < rg.end && rg.end >= 8) {  // the 8 indices ending at the row's end, the first ones masked off
        const std::uint32_t s = rg.end - 8;
        chunk(s, static_cast<__mmask8>(0xFFu << (j - s)));
        j = rg.end;
      }
#endif
      for (; j < rg.end; ++j) {
        if (k + 1 > kCap) k = flush(k, self, total, body);
        double r2 = 0;
        for (int d = 0; d < D; ++d) {
          const double dd = xi[d] - X[d][j];
          r2 += dd * dd;
        }
        idx_[k] = j;
        k += r2 < r2max ? 1 : 0;
      }
    }
    flush(k, self, total, body);
    return total;
  }

 private:
  // Runs body on the k buffered indices (the last chunk padded with self); returns 0.
  template <class Body>
  int flush(int k, std::uint32_t self, std::size_t& total, Body& body) {
    for (int p = 0; p < kLanes; ++p) idx_[k + p] = self;
    for (int q = 0; q < k; q += kLanes) {
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) body(static_cast<std::size_t>(idx_[q + l]), l);
    }
    total += k;
    return 0;
  }

  alignas(64) std::uint32_t idx_[kCap + 8 + kLanes];
};

}  // namespace sph
