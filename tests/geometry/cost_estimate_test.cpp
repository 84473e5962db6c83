// sphgeom's estimate of a run (geometry/cost_estimate.hpp) against the run: the particle count
// exactly, the steps (damping phase and main phase) within a factor of 1.5.
#include <gtest/gtest.h>

#include "../validation/case_runner.hpp"
#include "cost_estimate.hpp"

TEST(CostEstimate, StepsWithinAFactorOfOneAndAHalf) {
  sph::test::CaseRun<2> c(std::string(SPH_SOURCE_DIR) + "/pipelines/solitary/solitary.toml",
                          {"resolution.h=0.04", "time.end=1.0"});
  const sph::CostEstimate e = sph::estimate_cost<2>(c.in, c.data.particles, 1);
  EXPECT_EQ(e.particles, c.sim->P.size());
  EXPECT_EQ(e.fluid, c.sim->P.count(sph::Kind::Fluid));
  EXPECT_EQ(e.threads, 1);
  EXPECT_GT(e.memory_mb, 0);
  EXPECT_GT(e.wall_s, 0);
  c.opt.out_dir.clear();
  const auto r = sph::run_case(*c.sim, c.opt);
  ASSERT_TRUE(r.ok) << r.error;
  const double total = static_cast<double>(r.steps + r.damping_steps), est = e.steps + e.damping_steps;
  std::printf("estimate %.0f + %.0f steps, run %lld + %lld steps\n%s", e.damping_steps, e.steps, r.damping_steps,
              r.steps, e.line().c_str());
  EXPECT_LT(est / total, 1.5);
  EXPECT_GT(est / total, 1 / 1.5);
  EXPECT_LT(e.steps / r.steps, 1.5);
  EXPECT_GT(e.steps / r.steps, 1 / 1.5);
  EXPECT_NE(e.line().find("estimate: particles "), std::string::npos);
}
