// The solver gives the same state, bit for bit, on 1, 2 and 3 threads: every particle's sums are
// taken by one thread in the same order whatever the thread count, and the forces on the
// boundary groups (eq. 8) are summed per chunk of cells and then in chunk order (the pair
// passes' work sharing, solver/cell_schedule.hpp, and the reordering after the cell sort change
// who does the work, not what is summed). The suite's other tests run on one thread
// (OMP_NUM_THREADS=1).
#include <gtest/gtest.h>

#include <omp.h>

#include "../validation/case_runner.hpp"

namespace {

template <int D>
void same_on_any_thread_count(const std::string& file, const std::vector<std::string>& overrides, int steps) {
  const int saved = omp_get_max_threads();
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    auto c = std::make_unique<sph::test::CaseRun<D>>(std::string(SPH_SOURCE_DIR) + "/" + file, overrides);
    auto& s = *c->sim;
    s.release_bodies();
    for (int k = 0; k < steps; ++k) s.step(s.stable_dt());
    return c;
  };
  const auto one = run(1);
  ASSERT_GT(one->sim->fluid_count(), 4096u) << "too small for the parallel loops";
  for (int threads : {2, 3}) {
    const auto many = run(threads);
    const auto &a = one->sim->P, &b = many->sim->P;
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(one->sim->time, many->sim->time) << threads << " threads";
    for (int d = 0; d < D; ++d) {
      EXPECT_EQ(a.x[d], b.x[d]) << threads << " threads, x" << d;
      EXPECT_EQ(a.v[d], b.v[d]) << threads << " threads, v" << d;
    }
    EXPECT_EQ(a.rho, b.rho) << threads << " threads";
    EXPECT_EQ(a.id, b.id) << threads << " threads";
    EXPECT_EQ(one->sim->tag_force, many->sim->tag_force) << threads << " threads: forces on the boundary groups";
    for (std::size_t k = 0; k < many->sim->bodies.size(); ++k)
      EXPECT_EQ(many->sim->bodies[k].pos, one->sim->bodies[k].pos);
  }
  omp_set_num_threads(saved);
}

}  // namespace

// 2D: the solitary-wave case with its falling block (Section 3), 6.2 k fluid particles
TEST(ThreadCount, SolitaryCase2DSameStateOnOneTwoThreeThreads) {
  same_on_any_thread_count<2>("pipelines/solitary/solitary.toml", {"resolution.h=0.01"}, 60);
}
// 3D: the bench dam break at its coarsest, 23 k fluid particles
TEST(ThreadCount, DamBreak3DSameStateOnOneTwoThreeThreads) {
  same_on_any_thread_count<3>("pipelines/bench/dambreak3d.toml", {"resolution.h=0.01143"}, 15);
}
// the same with dummy wall particles (boundary/dummy_particles.hpp): their pressure and force
// passes share out the wall particles in chunks, whose group sums are added in chunk order
TEST(ThreadCount, SolitaryCase2DDummyWallsSameStateOnOneTwoThreeThreads) {
  same_on_any_thread_count<2>("pipelines/solitary/solitary.toml", {"resolution.h=0.01", "physics.boundary=\"dummy\""}, 60);
}
TEST(ThreadCount, DamBreak3DDummyWallsSameStateOnOneTwoThreeThreads) {
  same_on_any_thread_count<3>("pipelines/bench/dambreak3d.toml",
                              {"resolution.h=0.01143", "physics.boundary=\"dummy\""}, 15);
}
