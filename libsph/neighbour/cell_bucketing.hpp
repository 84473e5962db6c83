#pragma once
// The counting sort shared by the neighbour grids (cell_list.hpp, sorted_cells.hpp): the
// bounding box of particles first..last), a uniform grid over it with the given inverse cell
// edge per axis, each particle's cell (x fastest), the start of each cell in the sorted order
// and the sorted order itself. Stable: within a cell the particles keep their index order.
//
// On T threads every step is parallel. Thread t counts the cells of its share of the
// particles (the same contiguous share as the solver's static loops) in its own counter
// array; the prefix sums run over blocks of cells (the counts of all threads, cell by cell,
// thread by thread), which turns each counter into the place of that thread's first particle
// of the cell; each thread then places its own particles. Thread 0 counts in `start` itself,
// and after the placement the last thread's counters hold start[c + 1]: T threads need T - 1
// counter arrays besides `start` (none on one thread, one on two: the memory of a serial sort
// with a separate fill array).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <omp.h>

namespace sph {

// From this many particles on the sort runs on all threads; below it one thread is faster (its
// five barriers cost more than the halved loops save: pipelines/bench/README.md).
constexpr std::size_t kSortParallelMin = 32768;

// The contiguous share [lo, hi) of n items of thread t out of T (the split of the solver's
// static loops and reorder).
inline std::array<std::size_t, 2> thread_share(std::size_t n, std::size_t T, std::size_t t) {
  const std::size_t per = (n + T - 1) / T, lo = std::min(n, t * per);
  return {lo, std::min(n, lo + per)};
}

// Buffers of the sort kept between calls (no allocation per step once they have grown).
struct CellSortScratch {
  std::vector<std::vector<std::uint32_t>> counters;  // one per thread beyond the first
  std::vector<std::uint32_t*> counter_of;            // thread -> its counter array
  std::vector<double> box;                           // per-thread bounding boxes
  std::vector<std::size_t> block;                    // per-thread sums of a block of cells
  std::size_t bytes() const {
    std::size_t b = 0;
    for (const auto& c : counters) b += c.capacity() * 4;
    return b + counter_of.capacity() * sizeof(void*) + box.capacity() * 8 + block.capacity() * 8;
  }
};

// The number of threads for sorting n particles.
inline int sort_threads(std::size_t n) { return n >= kSortParallelMin ? omp_get_max_threads() : 1; }

// Sort particles first..last) by cell on `threads` threads: afterwards cell_of[i - first] is the
// cell of particle i, the sorted positions start[c]..start[c + 1]) hold cell c, and order[q] is
// the (absolute) index of the particle at sorted position q. `fixed_origin`, if given, is the
// grid's origin instead of the box's lower corner (a distributed run: every rank's grid on the
// same cells; particles below it go to the first cell).
template <int D>
void sort_by_cell(const std::array<std::vector<double>, D>& x, std::size_t first, std::size_t last,
                  const std::array<double, D>& inv, std::array<double, D>& origin, std::array<std::int64_t, D>& dims,
                  std::vector<std::uint32_t>& cell_of, std::vector<std::uint32_t>& start,
                  std::vector<std::uint32_t>& order, CellSortScratch& s, int threads, const char* what,
                  const std::array<double, D>* fixed_origin = nullptr) {
  const std::size_t n = last - first;
  const std::size_t req = static_cast<std::size_t>(std::max(1, threads));
  if (s.counters.size() < req - 1) s.counters.resize(req - 1);
  s.counter_of.resize(req);
  s.box.resize(2 * D * req);
  s.block.resize(req);
  std::size_t total = 0;
  bool sparse = false;
  // the work of thread t of T (called directly on one thread: an OpenMP region costs
  // microseconds even with one thread, which matters for the few particles of a moving body)
  auto part = [&](const std::size_t T, const std::size_t t) {
    const auto share = thread_share(n, T, t);  // not a structured binding: clang 14 (the fuzz
    const std::size_t lo = share[0], hi = share[1];  // build) cannot capture one in a lambda
    {  // bounding box of the share (8 lanes each, which the compiler keeps in vector registers)
      constexpr std::size_t L = 8;
      double* b = s.box.data() + 2 * D * t;
      for (int d = 0; d < D; ++d) {
        std::array<double, L> mn, mx;
        mn.fill(std::numeric_limits<double>::max());
        mx.fill(std::numeric_limits<double>::lowest());
        const double* xd = x[d].data() + first;
        std::size_t i = lo;
        for (; i + L <= hi; i += L)
          for (std::size_t l = 0; l < L; ++l) {
            mn[l] = std::min(mn[l], xd[i + l]);
            mx[l] = std::max(mx[l], xd[i + l]);
          }
        for (; i < hi; ++i) {
          mn[0] = std::min(mn[0], xd[i]);
          mx[0] = std::max(mx[0], xd[i]);
        }
        b[d] = *std::min_element(mn.begin(), mn.end());
        b[D + d] = *std::max_element(mx.begin(), mx.end());
      }
    }
#pragma omp barrier
#pragma omp single
    {  // the grid, from the boxes in thread order; the arrays sized (the implicit barrier follows;
       // on one thread, outside a parallel region, the barriers and single do nothing)
      total = 1;
      for (int d = 0; d < D; ++d) {
        double mn = std::numeric_limits<double>::max(), mx = std::numeric_limits<double>::lowest();
        for (std::size_t k = 0; k < T; ++k) {
          mn = std::min(mn, s.box[2 * D * k + d]);
          mx = std::max(mx, s.box[2 * D * k + D + d]);
        }
        if (n == 0) mn = mx = 0.0;
        if (fixed_origin) {
          mn = (*fixed_origin)[d];
          mx = std::max(mx, mn);
        }
        origin[d] = mn;
        dims[d] = static_cast<std::int64_t>(std::floor((mx - mn) * inv[d])) + 1;
        total *= static_cast<std::size_t>(dims[d]);
      }
      sparse = total > std::max<std::size_t>(64 * n + 1024, 1u << 20);
      if (!sparse) {
        cell_of.resize(n);
        order.resize(n);
        start.resize(total + 1);
        s.counter_of[0] = start.data();
        for (std::size_t k = 1; k < T; ++k) {
          s.counters[k - 1].resize(total);
          s.counter_of[k] = s.counters[k - 1].data();
        }
      }
    }
    if (!sparse) {  // the same branch on every thread
      std::uint32_t* const* F = s.counter_of.data();
      std::uint32_t* mine = F[t];
      std::fill(mine, mine + total, 0u);
      std::uint32_t* co = cell_of.data();
      {  // the cell of each particle (plain pointers and constants: one vectorised loop)
        const double* const X0 = x[0].data() + first;
        const double* const X1 = x[1].data() + first;
        const double* const X2 = x[D - 1].data() + first;
        const double o0 = origin[0], o1 = origin[1], o2 = origin[D - 1];
        const double s0 = inv[0], s1 = inv[1], s2 = inv[D - 1];
        const std::int64_t n0 = dims[0], n1 = dims[1], n2 = dims[D - 1];
#pragma omp simd
        for (std::size_t i = lo; i < hi; ++i) {
          const std::int64_t k0 = std::clamp<std::int64_t>(static_cast<std::int64_t>((X0[i] - o0) * s0), 0, n0 - 1);
          const std::int64_t k1 = std::clamp<std::int64_t>(static_cast<std::int64_t>((X1[i] - o1) * s1), 0, n1 - 1);
          std::int64_t c = k1 * n0 + k0;
          if constexpr (D == 3) {
            const std::int64_t k2 = std::clamp<std::int64_t>(static_cast<std::int64_t>((X2[i] - o2) * s2), 0, n2 - 1);
            c += k2 * n1 * n0;
          }
          co[i] = static_cast<std::uint32_t>(c);
        }
      }
      for (std::size_t i = lo; i < hi; ++i) ++mine[co[i]];
#pragma omp barrier
      const auto [c0, c1] = thread_share(total, T, t);
      std::size_t sum = 0;
      for (std::size_t k = 0; k < T; ++k)
        for (std::size_t c = c0; c < c1; ++c) sum += F[k][c];
      s.block[t] = sum;
#pragma omp barrier
      std::uint32_t base = 0;
      for (std::size_t k = 0; k < t; ++k) base += static_cast<std::uint32_t>(s.block[k]);
      if (T == 1) {
        for (std::size_t c = c0; c < c1; ++c) {
          const std::uint32_t v = mine[c];
          mine[c] = base;
          base += v;
        }
      } else {
        for (std::size_t c = c0; c < c1; ++c)
          for (std::size_t k = 0; k < T; ++k) {
            const std::uint32_t v = F[k][c];
            F[k][c] = base;
            base += v;
          }
      }
#pragma omp barrier
      std::uint32_t* o = order.data();
      for (std::size_t i = lo; i < hi; ++i) o[mine[co[i]]++] = static_cast<std::uint32_t>(first + i);
#pragma omp barrier
      // the last thread's counters now hold start[c + 1]
      if (T == 1) {
        std::memmove(start.data() + 1, start.data(), total * sizeof(std::uint32_t));
      } else {
        const std::uint32_t* end = F[T - 1];
        for (std::size_t c = c0; c < c1; ++c) start[c + 1] = end[c];
      }
      if (t == 0) start[0] = 0;
    }
  };
  if (req > 1) {
#pragma omp parallel num_threads(req)
    part(static_cast<std::size_t>(omp_get_num_threads()), static_cast<std::size_t>(omp_get_thread_num()));
  } else {
    part(1, 0);
  }
  if (sparse)
    throw std::runtime_error(std::string(what) +
                             ": particle cloud too sparse for a uniform grid (particles far outside the domain?)");
}

}  // namespace sph
