// The density-oscillation record (solver/density_oscillation.hpp): the streak of growing sign
// flips of one particle, and the record the solver keeps in its particle
// order against a plain one kept by particle id, through the reordering of every step, on 1 and
// 2 threads.
#include <gtest/gtest.h>

#include <omp.h>

#include <unordered_map>

#include "../validation/case_runner.hpp"
#include "solver/density_oscillation.hpp"

TEST(DensityOscillation, StreakCountsGrowingSignFlipsOnly) {
  sph::DensityOscillation o;
  o.reset(1);
  EXPECT_EQ(o.update(0, 1.0), 0);   // no history
  EXPECT_EQ(o.update(0, -2.0), 1);  // flips and grows
  EXPECT_EQ(o.update(0, 3.0), 2);
  EXPECT_EQ(o.update(0, -4.0), 3);
  EXPECT_EQ(o.update(0, 3.5), 0);   // flips, does not grow
  EXPECT_EQ(o.update(0, -5.0), 1);
  EXPECT_EQ(o.update(0, -6.0), 0);  // grows, same sign
  EXPECT_EQ(o.update(0, 0.0), 0);
  EXPECT_EQ(o.update(0, 1.0), 0);   // after no change
  double c = 1.0;
  for (int k = 0; k < 300; ++k) o.update(0, c *= -1.01);
  EXPECT_EQ(o.streak(0), 255);  // saturates
}

namespace {

// The solitary case (the block falling into the water) with a time step past the stability limit
// (time.cfl = 1.2, where growing oscillations appear within 120 steps), with a record by particle
// id kept next to the solver's: the longest streak and the loud particle of every step must agree
// while the particles change places in the cell sort.
void compare_with_record_by_id(int threads) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  sph::test::CaseRun<2> c(std::string(SPH_SOURCE_DIR) + "/pipelines/solitary/solitary.toml", {"resolution.h=0.01", "time.cfl=1.2"});
  auto& s = *c.sim;
  ASSERT_GT(s.fluid_count(), 4096u) << "too small for the parallel loops";
  s.release_bodies();
  std::unordered_map<std::int64_t, std::pair<float, int>> by_id;  // last change, streak
  std::unordered_map<std::int64_t, double> rho;
  for (std::size_t i = 0; i < s.fluid_count(); ++i) rho[s.P.id[i]] = s.P.rho[i];
  int nonzero = 0, louds = 0;
  for (int step = 0; step < 120; ++step) {
    s.step(s.stable_dt());
    int longest = 0, loud_streak = -1;
    std::int64_t loud_id = -1;
    for (std::size_t i = 0; i < s.fluid_count(); ++i) {
      const std::int64_t id = s.P.id[i];
      const float change = static_cast<float>(s.P.rho[i] - rho[id]);
      rho[id] = s.P.rho[i];
      auto& [prev, k] = by_id[id];
      k = (change * prev < 0 && std::abs(change) > std::abs(prev)) ? std::min(k + 1, 255) : 0;
      prev = change;
      longest = std::max(longest, k);
      if (std::abs(change) > static_cast<float>(1e-3 * s.prm.rho0) && k > loud_streak) {  // the first in particle order
        loud_streak = k;
        loud_id = id;
      }
    }
    ASSERT_EQ(s.oscillation().longest, longest) << "step " << step << ", " << threads << " threads";
    ASSERT_EQ(s.oscillation().loud_streak, loud_streak) << "step " << step;
    if (loud_streak > 0) {
      ASSERT_EQ(s.oscillation().loud_id, loud_id) << "step " << step;
    }
    nonzero += longest > 0;
    louds += loud_streak >= 0;
  }
  EXPECT_GT(nonzero, 10) << "the comparison saw no streaks";
  EXPECT_GT(louds, 10) << "the comparison saw no loud changes";
  std::printf("%d threads: %d of 120 steps with a streak, %d with a loud change\n", threads, nonzero, louds);
  omp_set_num_threads(saved);
}

}  // namespace

TEST(DensityOscillation, SolverRecordMatchesARecordByParticleIdOneThread) { compare_with_record_by_id(1); }
TEST(DensityOscillation, SolverRecordMatchesARecordByParticleIdTwoThreads) { compare_with_record_by_id(2); }

