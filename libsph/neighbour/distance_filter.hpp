#pragma once
// The distance filter of NeighbourFilter (neighbour_filter.hpp), one kernel per SIMD path: the
// indices j of `rows` (index ranges into the coordinate arrays X0, X1, X2; X2 unused in 2D) with
// |x_j - x|^2 < r2max, in row order, into idx (room for every candidate + 8); returns how many.
// r^2 is fma(dy, dy, dx*dx) (then + dz*dz) on the AVX paths, as the compiler contracts the
// scalar loop where FMA is on. The AVX kernels carry their target attribute, so that any
// translation unit may call them (after simd_path_supported), and are never inlined: a call per
// particle costs little, and inlined they made the pair passes' loops so large that GCC 12 no
// longer inlined the kernel's dW_over_r there (the passes ran 1.5x slower).
#include <cstddef>
#include <cstdint>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define SPH_FILTER_X86 1
#endif

namespace sph {

// Branch-free: every candidate is written, the count advances only for those kept.
template <int D, class Rows>
inline std::size_t filter_scalar(const Rows& rows, const double* __restrict X0, const double* __restrict X1,
                                 const double* __restrict X2, double x0, double x1, double x2, double r2max,
                                 std::uint32_t* __restrict idx) {
  std::size_t k = 0;
  for (const auto& rg : rows)
    for (std::uint32_t j = rg.begin; j < rg.end; ++j) {
      const double d0 = x0 - X0[j], d1 = x1 - X1[j], d2 = D == 3 ? x2 - X2[j] : 0.0;
      idx[k] = j;
      k += d0 * d0 + d1 * d1 + d2 * d2 < r2max ? 1 : 0;
    }
  return k;
}

#ifdef SPH_FILTER_X86

// For each 4-bit keep mask, the byte shuffle that packs the kept 32-bit lanes to the front.
struct CompressTable4 {
  alignas(16) std::uint8_t b[16][16];
  constexpr CompressTable4() : b{} {
    for (int m = 0; m < 16; ++m) {
      int o = 0;
      for (int l = 0; l < 4; ++l)
        if (m >> l & 1) {
          for (int q = 0; q < 4; ++q) b[m][4 * o + q] = static_cast<std::uint8_t>(4 * l + q);
          ++o;
        }
      for (; o < 4; ++o)
        for (int q = 0; q < 4; ++q) b[m][4 * o + q] = 0x80;  // zero
    }
  }
};
inline constexpr CompressTable4 kCompress4{};

// 4 doubles a time: compare, movemask, compress the 4 indices through the table.
template <int D, class Rows>
__attribute__((target("avx2,fma"), noinline)) std::size_t filter_avx2(
    const Rows& rows, const double* __restrict X0, const double* __restrict X1, const double* __restrict X2,
    double x0, double x1, double x2, double r2max, std::uint32_t* __restrict idx) {
  std::size_t k = 0;
  const __m256d px = _mm256_set1_pd(x0), py = _mm256_set1_pd(x1), pz = _mm256_set1_pd(x2),
                lim = _mm256_set1_pd(r2max);
  const __m128i iota = _mm_setr_epi32(0, 1, 2, 3);
  auto chunk = [=](std::uint32_t s, unsigned keep, std::uint32_t* out) __attribute__((always_inline)) {
    const __m256d dx = _mm256_sub_pd(px, _mm256_loadu_pd(X0 + s));
    const __m256d dy = _mm256_sub_pd(py, _mm256_loadu_pd(X1 + s));
    __m256d r2 = _mm256_fmadd_pd(dy, dy, _mm256_mul_pd(dx, dx));
    if constexpr (D == 3) {
      const __m256d dz = _mm256_sub_pd(pz, _mm256_loadu_pd(X2 + s));
      r2 = _mm256_fmadd_pd(dz, dz, r2);
    }
    const unsigned m = static_cast<unsigned>(_mm256_movemask_pd(_mm256_cmp_pd(r2, lim, _CMP_LT_OQ))) & keep;
    const __m128i ids = _mm_add_epi32(_mm_set1_epi32(static_cast<int>(s)), iota);
    const __m128i sh = _mm_load_si128(reinterpret_cast<const __m128i*>(kCompress4.b[m]));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm_shuffle_epi8(ids, sh));
    return static_cast<std::size_t>(__builtin_popcount(m));
  };
  for (const auto& rg : rows) {
    std::uint32_t j = rg.begin;
    for (; j + 4 <= rg.end; j += 4) k += chunk(j, 0xFu, idx + k);
    if (j < rg.end && rg.end >= 4) {  // the 4 indices ending at the row's end, the first ones masked off
      const std::uint32_t s = rg.end - 4;
      k += chunk(s, (0xFu << (j - s)) & 0xFu, idx + k);
      j = rg.end;
    }
    for (; j < rg.end; ++j) {
      const double d0 = x0 - X0[j], d1 = x1 - X1[j], d2 = D == 3 ? x2 - X2[j] : 0.0;
      idx[k] = j;
      k += d0 * d0 + d1 * d1 + d2 * d2 < r2max ? 1 : 0;
    }
  }
  return k;
}

// 8 doubles a time: masked compare, compress the 8 indices in a register, then store (the
// memory form of compress is slow on some processors).
template <int D, class Rows>
__attribute__((target("avx512f,avx512vl,avx2,fma"), noinline)) std::size_t filter_avx512(
    const Rows& rows, const double* __restrict X0, const double* __restrict X1, const double* __restrict X2,
    double x0, double x1, double x2, double r2max, std::uint32_t* __restrict idx) {
  std::size_t k = 0;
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
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), _mm256_maskz_compress_epi32(m, ids));
    return static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(m)));
  };
  for (const auto& rg : rows) {
    std::uint32_t j = rg.begin;
    for (; j + 8 <= rg.end; j += 8) k += chunk(j, 0xFF, idx + k);
    if (j < rg.end && rg.end >= 8) {  // the 8 indices ending at the row's end, the first ones masked off
      const std::uint32_t s = rg.end - 8;
      k += chunk(s, static_cast<__mmask8>(0xFFu << (j - s)), idx + k);
      j = rg.end;
    }
    for (; j < rg.end; ++j) {
      const double d0 = x0 - X0[j], d1 = x1 - X1[j], d2 = D == 3 ? x2 - X2[j] : 0.0;
      idx[k] = j;
      k += d0 * d0 + d1 * d1 + d2 * d2 < r2max ? 1 : 0;
    }
  }
  return k;
}

#endif  // SPH_FILTER_X86

}  // namespace sph
