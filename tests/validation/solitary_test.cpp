// Section 3 at a coarse resolution (h = 0.02 m, half the paper's): the falling block stops
// within 2h of the bottom, heavier blocks make larger waves, the amplitude is close to the
// h = 0.01 m figure, and the fluid mass is conserved.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/solitary_wave.hpp"
#include "analysis/wave_tracking.hpp"
#include "case_runner.hpp"

namespace {

struct SolitaryResult {
  sph::WaveSummary wave;
  double block_bottom = 0, mass0 = 0, mass1 = 0;
  bool stopped = false;
};

SolitaryResult run_solitary(double mass) {
  const double h = 0.02, d = 0.21;
  sph::test::CaseRun<2> c(std::string(SPH_SOURCE_DIR) + "/pipelines/solitary/solitary.toml",
                          {"resolution.h=0.02", "time.end=1.3", "body.mass=" + std::to_string(mass)});
  auto& s = *c.sim;
  SolitaryResult r;
  r.mass0 = sph::fluid_mass(s);
  std::vector<sph::CrestSample> crests;
  double next = 0.0;
  sph::RunHooks<2> hooks;
  hooks.on_step = [&](const auto& sim) {
    if (sim.time + 1e-12 < next) return;
    next += 0.02;
    crests.push_back(sph::find_crest(sph::to_frame(sim), d, 0.5, 3.0, 0.25 * h));
  };
  const auto res = sph::run_case(s, c.opt, hooks);
  EXPECT_TRUE(res.ok) << res.error;
  r.wave = sph::summarize_wave(crests, 1.0, 2.4, 0.05 * d);
  r.block_bottom = s.bodies.at(0).pos[1];
  r.stopped = s.bodies.at(0).stopped;
  r.mass1 = sph::fluid_mass(s);
  std::printf("M = %.1f kg, h = %.2f: A/d = %.3f over %d frames, celerity %.3f m/s (eq. 10: %.3f), block bottom "
              "%.4f m (stopped %d)\n", mass, h, r.wave.A / d, r.wave.frames_in_window, r.wave.celerity,
              sph::solitary::celerity(r.wave.A, d, 9.8), r.block_bottom, r.stopped);
  return r;
}

}  // namespace

TEST(Solitary, BlockStopsWavesGrowWithMassMassConserved) {
  const double h = 0.02, d = 0.21;
  const auto light = run_solitary(30.0);
  const auto paper = run_solitary(38.2);
  const auto heavy = run_solitary(70.0);
  for (const auto* r : {&light, &paper, &heavy}) {
    EXPECT_TRUE(r->stopped);
    // Section 2.3: stopped once within 2h of the bottom; one step moves it far less than 0.1 h
    EXPECT_LT(r->block_bottom, 2 * h);
    EXPECT_GT(r->block_bottom, 1.9 * h);
    EXPECT_DOUBLE_EQ(r->mass1, r->mass0);
    EXPECT_GE(r->wave.frames_in_window, 10);
  }
  EXPECT_GT(paper.wave.A, light.wave.A);
  EXPECT_GT(heavy.wave.A, paper.wave.A + 0.05 * d);
  // At the paper's h = 0.01 m this case gives A/d = 0.459 (paper: 0.48); at h = 0.02 m the
  // wave comes out lower (0.377 measured): the coarse figure must stay within 0.1 of it.
  EXPECT_NEAR(paper.wave.A / d, 0.459, 0.10);
}
