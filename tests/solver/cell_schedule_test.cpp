// Work sharing of the pair passes (solver/cell_schedule.hpp): every cell taken exactly once,
// runs of equal particle counts, and a slow thread's cells taken over by the others.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <numeric>
#include <random>
#include <thread>
#include <vector>

#include <omp.h>

#include "solver/cell_schedule.hpp"

namespace {

// cells with 0-9 particles each; first(c) = the prefix sum
struct Cells {
  std::vector<std::size_t> first;
  explicit Cells(std::size_t nc, unsigned seed) : first(nc + 1, 0) {
    std::mt19937 rng(seed);
    for (std::size_t c = 0; c < nc; ++c) first[c + 1] = first[c] + rng() % 10;
  }
  std::size_t n() const { return first.back(); }
  std::size_t cells() const { return first.size() - 1; }
};

// Runs the schedule on `threads` threads; returns how often each cell was taken and by whom.
std::vector<int> run(sph::CellSchedule& s, std::size_t nc, int threads, std::vector<int>* owner = nullptr,
                     int slow_thread = -1) {
  std::vector<std::atomic<int>> taken(nc);
  if (owner) owner->assign(nc, -1);
#pragma omp parallel num_threads(threads)
  s.run([&](std::size_t b, std::size_t e, std::size_t) {
    if (omp_get_thread_num() == slow_thread) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    for (std::size_t c = b; c < e; ++c) {
      taken[c].fetch_add(1);
      if (owner) (*owner)[c] = omp_get_thread_num();
    }
  });
  std::vector<int> out(nc);
  for (std::size_t c = 0; c < nc; ++c) out[c] = taken[c].load();
  return out;
}

}  // namespace

TEST(CellSchedule, EveryCellOnceForAnyThreadCount) {
  const Cells g(5000, 1);
  sph::CellSchedule s;
  for (int threads : {1, 2, 3, 4, 7}) {
    for (std::size_t chunk : {1u, 13u, 64u, 10000u}) {
      s.plan(g.cells(), g.n(), [&](std::size_t c) { return g.first[c]; }, threads, chunk);
      const auto taken = run(s, g.cells(), threads);
      for (std::size_t c = 0; c < g.cells(); ++c) ASSERT_EQ(taken[c], 1) << threads << " threads, chunk " << chunk;
    }
  }
  // a region with fewer threads than planned runs (the others' runs are stolen)
  s.plan(g.cells(), g.n(), [&](std::size_t c) { return g.first[c]; }, 4, 16);
  const auto taken = run(s, g.cells(), 1);
  for (std::size_t c = 0; c < g.cells(); ++c) ASSERT_EQ(taken[c], 1);
}

TEST(CellSchedule, RunsHoldEqualParticleCounts) {
  const Cells g(20000, 2);
  sph::CellSchedule s;
  const int threads = 4;
  s.plan(g.cells(), g.n(), [&](std::size_t c) { return g.first[c]; }, threads, 64);
  ASSERT_EQ(s.runs(), threads);
  EXPECT_EQ(s.run_begin(0), 0u);
  EXPECT_EQ(s.run_end(threads - 1), g.cells());
  for (int t = 0; t < threads; ++t) {
    if (t > 0) {
      EXPECT_EQ(s.run_begin(t), s.run_end(t - 1));
    }
    const double share = double(g.first[s.run_end(t)] - g.first[s.run_begin(t)]) / g.n();
    EXPECT_NEAR(share, 1.0 / threads, 64 * 10.0 / g.n()) << "run " << t;  // within one chunk's particles
  }
}

TEST(CellSchedule, ChunksDoNotDependOnTheThreadCount) {
  const Cells g(3000, 4);
  sph::CellSchedule s;
  std::vector<std::size_t> ref;
  for (int threads : {1, 2, 3}) {
    s.plan(g.cells(), g.n(), [&](std::size_t c) { return g.first[c]; }, threads, 50);
    std::vector<std::size_t> chunk_of(g.cells());
#pragma omp parallel num_threads(threads)
    s.run([&](std::size_t b, std::size_t e, std::size_t k) {
      for (std::size_t c = b; c < e; ++c) chunk_of[c] = k;
    });
    EXPECT_EQ(s.chunks(), (g.cells() + 49) / 50);
    if (ref.empty()) ref = chunk_of;
    EXPECT_EQ(chunk_of, ref) << threads << " threads";
  }
}

TEST(CellSchedule, OwnRunFirstAndSlowThreadHelped) {
  const Cells g(4000, 3);
  sph::CellSchedule s;
  s.plan(g.cells(), g.n(), [&](std::size_t c) { return g.first[c]; }, 2, 20);
  std::vector<int> owner;
  // thread 1 sleeps in every chunk: thread 0 takes most of thread 1's run from its back
  const auto taken = run(s, g.cells(), 2, &owner, 1);
  for (std::size_t c = 0; c < g.cells(); ++c) ASSERT_EQ(taken[c], 1);
  const std::size_t mid = s.run_end(0);
  std::size_t stolen = 0;
  for (std::size_t c = mid; c < g.cells(); ++c) stolen += owner[c] == 0;
  EXPECT_GT(stolen, (g.cells() - mid) / 2) << "of " << g.cells() - mid;
  // the front of thread 0's run is its own (thread 1 reaches it only after its whole run, at 2 ms
  // per chunk); thread 1's front is not checked: a thread that starts late may find its run taken
  EXPECT_EQ(owner[0], 0);
}
