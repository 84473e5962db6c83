#pragma once
// Work sharing of the pair passes over the cells of the fluid grid (neighbour/sorted_cells.hpp).
// Each thread owns one contiguous run of cells holding 1/T of the fluid particles: the same
// particles as its share of the static loops over the fluid arrays (kicks, drift), and a sweep
// of neighbouring rows like the one-thread sweep, so its data stay in its own cache. It takes its
// run chunk by chunk from the front; once done it takes chunks from the back of the other runs
// (work stealing), so an uneven run (a splash, a dense corner) does not leave a thread idle.
// (Contiguous runs scale better than interleaved dynamic chunks: pipelines/bench/README.md.)
// The chunks are fixed blocks of cells whatever the thread count (a run is a range of whole
// chunks), so that sums accumulated per chunk and added in chunk order are the same bits on any
// number of threads.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>

#include <omp.h>

namespace sph {

class CellSchedule {
 public:
  // Before the parallel region: cells [0, nc), cell c holding the particles [first(c),
  // first(c + 1)) of n, in chunks of `chunk` cells, shared among `threads` runs of chunks.
  template <class First>
  void plan(std::size_t nc, std::size_t n, First&& first, int threads, std::size_t chunk) {
    threads = std::max(threads, 1);
    if (threads > cap_) {
      runs_ = std::make_unique<Run[]>(static_cast<std::size_t>(threads));
      cap_ = threads;
    }
    nt_ = threads;
    chunk_ = std::max<std::size_t>(chunk, 1);
    nc_ = nc;
    chunks_ = (nc + chunk_ - 1) / chunk_;
    std::size_t k0 = 0;
    for (int t = 0; t < threads; ++t) {
      std::size_t k1 = chunks_;
      if (t + 1 < threads) {  // the first chunk whose particles start at or after (t + 1) n / T
        const std::size_t target = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(threads);
        std::size_t lo = k0, hi = chunks_;
        while (lo < hi) {
          const std::size_t mid = lo + (hi - lo) / 2;
          if (first(mid * chunk_) < target) lo = mid + 1; else hi = mid;
        }
        k1 = lo;
      }
      Run& r = runs_[static_cast<std::size_t>(t)];
      r.k0 = k0;
      r.span.store(k1 - k0, std::memory_order_relaxed);  // front 0, back k1 - k0
      k0 = k1;
    }
  }

  // Inside the parallel region, by every thread: f(b, e, k) for each chunk k of cells [b, e)
  // the calling thread takes; every chunk is taken by exactly one thread. No barrier at the end.
  template <class F>
  void run(F&& f) {
    const int me = omp_get_thread_num() % nt_;
    auto cells = [&](const Run& r, std::uint64_t j) {
      const std::size_t k = r.k0 + j, b = k * chunk_;
      f(b, std::min(nc_, b + chunk_), k);
    };
    Run& own = runs_[static_cast<std::size_t>(me)];
    for (std::uint64_t k; take(own, true, k);) cells(own, k);
    // then the others', from the back, starting with the run before one's own (whose back
    // borders one's own run)
    for (int s = 1; s < nt_; ++s) {
      Run& other = runs_[static_cast<std::size_t>((me - s + nt_) % nt_)];
      for (std::uint64_t k; take(other, false, k);) cells(other, k);
    }
  }

  int runs() const { return nt_; }
  std::size_t chunks() const { return chunks_; }
  // The cells of run t, [run_begin(t), run_end(t)) (before run() starts taking them).
  std::size_t run_begin(int t) const { return std::min(nc_, runs_[static_cast<std::size_t>(t)].k0 * chunk_); }
  std::size_t run_end(int t) const {
    const Run& r = runs_[static_cast<std::size_t>(t)];
    return std::min(nc_, (r.k0 + (r.span.load(std::memory_order_relaxed) & 0xffffffffu)) * chunk_);
  }

 private:
  struct alignas(64) Run {  // a cache line each: the owner and the thieves update `span`
    std::atomic<std::uint64_t> span{0};  // front << 32 | back: chunks [k0 + front, k0 + back) are left
    std::size_t k0 = 0;                  // first chunk of the run
  };

  // Takes the front (owner) or back (thief) chunk of r into k; false once r is exhausted.
  static bool take(Run& r, bool front, std::uint64_t& k) {
    std::uint64_t v = r.span.load(std::memory_order_relaxed);
    for (;;) {
      const std::uint64_t f = v >> 32, b = v & 0xffffffffu;
      if (f >= b) return false;
      const std::uint64_t next = front ? ((f + 1) << 32 | b) : (f << 32 | (b - 1));
      if (r.span.compare_exchange_weak(v, next, std::memory_order_acq_rel, std::memory_order_relaxed)) {
        k = front ? f : b - 1;
        return true;
      }
    }
  }

  std::unique_ptr<Run[]> runs_;
  int cap_ = 0, nt_ = 1;
  std::size_t chunk_ = 1, nc_ = 0, chunks_ = 0;
};

}  // namespace sph
