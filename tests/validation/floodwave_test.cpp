// The flood-wave case of Section 5 (pipelines/floodwave/floodwave.toml), coarse and brief: the
// net x-force on the column is near zero before the bore arrives and clearly positive after.
#include <gtest/gtest.h>

#include <cmath>

#include "case_runner.hpp"
#include "monitor/force_monitor.hpp"

namespace {

TEST(FloodWave, ColumnForceRisesWhenTheBoreArrives) {
  // h = 0.03: the wet bed (0.01 m) is thinner than the lattice spacing, so it is one layer
  sph::test::CaseRun<3> c(std::string(SPH_SOURCE_DIR) + "/pipelines/floodwave/floodwave.toml",
                          {"resolution.h=0.03", "fluid[1].max=[1.6, 0.61, 0.03]", "time.end=0.4",
                           "damping.min_time=0.1", "damping.max_time=0.1"});
  auto& s = *c.sim;
  c.opt.out_dir.clear();
  const auto ids = sph::match_tags(s.tag_names, "column");
  ASSERT_EQ(ids.size(), 1u);
  double before = 0, after = 0, t_arrive = -1;
  int nb = 0, na = 0;
  sph::RunHooks<3> hooks;
  hooks.on_step = [&](const auto& sim) {
    const double fx = sim.tag_force[ids[0]][0];
    if (sim.time < 0.1) {
      before += std::abs(fx);
      ++nb;
    }
    if (sim.time > 0.3) {
      after += fx;
      ++na;
    }
    if (t_arrive < 0 && fx > 2.0) t_arrive = sim.time;
  };
  const auto r = sph::run_case(s, c.opt, hooks);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_GT(nb, 0);
  ASSERT_GT(na, 0);
  before /= nb;
  after /= na;
  std::printf("flood wave (h = 0.03, %zu particles, %lld steps, %.1f s): |Fx| before 0.1 s %.3f N, mean Fx after "
              "0.3 s %.2f N, first Fx > 2 N at t = %.3f s\n", s.P.size(), r.steps, r.wall, before, after, t_arrive);
  EXPECT_LT(before, 0.5);
  EXPECT_GT(after, 5.0);
  EXPECT_GT(t_arrive, 0.1);
}

}  // namespace
