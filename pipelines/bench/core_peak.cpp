// The peak of one core, measured (issue 22's "physical limit"): the clock (a chain of dependent
// integer adds, one cycle each), double-precision FMA throughput on each SIMD width the CPU has
// (independent accumulators, so that only the FMA units limit it) and the memory bandwidth of one
// thread (a triad over arrays far larger than the caches). Prints one "name value unit" per line.
//   g++ -O2 -o core_peak core_peak.cpp && ./core_peak
#include <immintrin.h>

#include <chrono>
#include <cstdio>
#include <vector>

namespace {

double seconds(auto&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// 16 dependent adds per iteration (the loop's own add and branch issue beside them).
double clock_ghz() {
  const long iters = 200'000'000;
  long x = 0;
  const double t = seconds([&] {
    for (long i = 0; i < iters; ++i)
      __asm__ volatile(
          "add $1, %0\n add $1, %0\n add $1, %0\n add $1, %0\n add $1, %0\n add $1, %0\n add $1, %0\n add $1, %0\n"
          "add $1, %0\n add $1, %0\n add $1, %0\n add $1, %0\n add $1, %0\n add $1, %0\n add $1, %0\n add $1, %0\n"
          : "+r"(x));
  });
  return 16.0 * iters / t / 1e9;
}

// Flops per second of 12 independent chains of FMAs (2 flops per lane each), in registers, in
// the width's own function (a lambda would not inherit the target attribute).
constexpr long kFmaIters = 100'000'000;
#define SPH_FMA_CHAINS(V, SET, FMA, REG, LANES)                                                          \
  V a0 = SET(1.0), a1 = SET(1.0), a2 = SET(1.0), a3 = SET(1.0), a4 = SET(1.0), a5 = SET(1.0);             \
  V a6 = SET(1.0), a7 = SET(1.0), a8 = SET(1.0), a9 = SET(1.0), a10 = SET(1.0), a11 = SET(1.0);           \
  const V b = SET(1.0000001), c = SET(1e-9);                                                              \
  const auto t0 = std::chrono::steady_clock::now();                                                      \
  for (long i = 0; i < kFmaIters; ++i) {                                                                  \
    a0 = FMA(a0, b, c); a1 = FMA(a1, b, c); a2 = FMA(a2, b, c); a3 = FMA(a3, b, c);                       \
    a4 = FMA(a4, b, c); a5 = FMA(a5, b, c); a6 = FMA(a6, b, c); a7 = FMA(a7, b, c);                       \
    a8 = FMA(a8, b, c); a9 = FMA(a9, b, c); a10 = FMA(a10, b, c); a11 = FMA(a11, b, c);                   \
    __asm__ volatile("" : REG(a0), REG(a1), REG(a2), REG(a3), REG(a4), REG(a5), REG(a6), REG(a7), REG(a8), \
                     REG(a9), REG(a10), REG(a11));                                                        \
  }                                                                                                       \
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();          \
  return 2.0 * LANES * 12 * kFmaIters / t / 1e9;

#define SPH_X(v) "+x"(v)
#define SPH_V(v) "+v"(v)
__attribute__((target("avx2,fma"))) double fma_avx2() {
  SPH_FMA_CHAINS(__m256d, _mm256_set1_pd, _mm256_fmadd_pd, SPH_X, 4)
}
__attribute__((target("avx512f"))) double fma_avx512() {
  SPH_FMA_CHAINS(__m512d, _mm512_set1_pd, _mm512_fmadd_pd, SPH_V, 8)
}

// a = b + s c over 3 arrays of 32 M doubles (768 MB moved per pass: 2 reads, 1 write).
double triad_gbs() {
  const std::size_t n = 32u << 20;
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  double best = 1e30;
  for (int k = 0; k < 5; ++k)
    best = std::min(best, seconds([&] {
      for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + 0.5 * c[i];
      __asm__ volatile("" : : "r"(a.data()) : "memory");
    }));
  return 3.0 * n * sizeof(double) / best / 1e9;
}

}  // namespace

int main() {
  __builtin_cpu_init();
  const double ghz = clock_ghz();
  std::printf("clock %.2f GHz\n", ghz);
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) {
    const double g = fma_avx2();
    std::printf("fma_avx2 %.1f GFLOP/s (%.1f flops/cycle)\n", g, g / ghz);
  }
  if (__builtin_cpu_supports("avx512f")) {
    const double g = fma_avx512();
    std::printf("fma_avx512 %.1f GFLOP/s (%.1f flops/cycle)\n", g, g / ghz);
  }
  std::printf("triad %.1f GB/s (1 thread)\n", triad_gbs());
}
