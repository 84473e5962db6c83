// Section 6 at a coarse preset (h = 0.03 m, traditional design): the wave loads come out
// finite, rise only once the wave reaches the house, and the front wall is pushed downstream.
#include <gtest/gtest.h>

#include <cmath>

#include "../validation/case_runner.hpp"
#include "mesh_solid_provider.hpp"
#include "monitor/force_monitor.hpp"

TEST(HouseImpact, CoarseTraditionalForcesRiseWhenTheWaveArrives) {
  sph::mesh::register_mesh_loader();
  sph::test::CaseRun<3> c(std::string(SPH_SOURCE_DIR) + "/pipelines/houses/houses.toml",
                          {"resolution.h=0.03", "time.end=1.6", "damping.max_time=0.5"});
  auto& s = *c.sim;
  const auto front = sph::match_tags(s.tag_names, "house_front_*");
  const auto roof = sph::match_tags(s.tag_names, "house_roof");
  ASSERT_FALSE(front.empty());
  ASSERT_FALSE(roof.empty());
  double early = 0, fx_max = -1e9, fx_min = 1e9, t_peak = 0, fz_max = -1e9;
  bool finite = true;
  sph::RunHooks<3> hooks;
  hooks.on_step = [&](const auto& sim) {
    sph::Vec<3> ff = sph::Vec<3>::Zero(), fr = sph::Vec<3>::Zero();
    for (int t : front) ff += sim.tag_force[t];
    for (int t : roof) fr += sim.tag_force[t];
    finite = finite && ff.allFinite() && fr.allFinite();
    // the crest leaves the block at about x = 2.6 m and travels at about 1.6 m/s: it cannot
    // reach the front wall (x = 4.08 m) before t = 0.8 s
    if (sim.time < 0.8) early = std::max({early, ff.norm(), fr.norm()});
    if (ff[0] > fx_max) {
      fx_max = ff[0];
      t_peak = sim.time;
    }
    fx_min = std::min(fx_min, ff[0]);
    fz_max = std::max(fz_max, fr[2]);
  };
  const auto r = sph::run_case(s, c.opt, hooks);
  ASSERT_TRUE(r.ok) << r.error;
  std::printf("h = 0.03: front-wall Fx peak %.2f N at t = %.3f s (min %.2f N), roof Fz peak %.2f N, before "
              "t = 0.8 s at most %.3f N; %zu particles left through the outflow\n",
              fx_max, t_peak, fx_min, fz_max, early, r.removed);
  EXPECT_TRUE(finite);
  EXPECT_LT(early, 0.01);           // nothing touches the house before the wave
  EXPECT_GT(fx_max, 5.0);           // the wave pushes the front wall ...
  EXPECT_GT(fx_max, 5 * -fx_min);   // ... downstream (+x), far more than any pull
  EXPECT_GT(t_peak, 0.8);
}
