// Stability at the extremes of the parameters (issue 8, item 4), on the falling-block case of
// Section 3 (pipelines/solitary/solitary.toml) at a coarse h = 0.02 m with a 1 s damping phase,
// and on a still-water tank for 10 s. Each run must have no non-finite value, no fluid behind a
// wall or inside the block, no fluid particle lost (no outflow is declared), the fluid mass
// unchanged, and a bounded energy: the fluid's mechanical energy (kinetic, potential, elastic,
// wall potential) never above its value at t = 0 plus the work put in by the block (its loss of
// mechanical energy) by more than 2 % of the energy scale E_s (the potential energy of fluid
// and block above the lowest fluid particle). Measured figures: tests/stability/README.md.
#include <gtest/gtest.h>

#include <fstream>

#include "solver/stability_limit.hpp"
#include "stability_run.hpp"

namespace {

const std::string kSolitary = std::string(SPH_SOURCE_DIR) + "/pipelines/solitary/solitary.toml";
constexpr double kMargin = 0.02;  // of E_s
constexpr double kEnd = 1.2;      // s: the block has stopped (about 0.55 s) and the wave has formed

std::vector<std::string> coarse(std::vector<std::string> more) {
  std::vector<std::string> o = {"resolution.h=0.02", "time.end=" + std::to_string(kEnd), "damping.max_time=1.0"};
  o.insert(o.end(), more.begin(), more.end());
  return o;
}

}  // namespace

// Table 1's heaviest block, and twice it.
TEST(Stability, Block70kg) {
  const auto r = sph::test::run_stability(kSolitary, coarse({"body.mass=70"}));
  sph::test::expect_stable(r, kEnd, kMargin);
  EXPECT_GT(r.work, 0);
}

TEST(Stability, Block150kg) {
  const auto r = sph::test::run_stability(kSolitary, coarse({"body.mass=150"}));
  sph::test::expect_stable(r, kEnd, kMargin);
  EXPECT_GT(r.work, 0);
}

// No artificial viscosity at all (the paper: 0.001), through the reflection off the far wall.
TEST(Stability, AlphaZero) {
  const auto r = sph::test::run_stability(kSolitary, coarse({"physics.alpha=0", "time.end=2.0"}));
  sph::test::expect_stable(r, 2.0, kMargin);
}

// The paper's sound speed, C = 20 m/s.
TEST(Stability, SoundSpeedPaper) {
  const auto r = sph::test::run_stability(kSolitary, coarse({"physics.c=20"}));
  sph::test::expect_stable(r, kEnd, kMargin);
}

// The smallest sensible C: 10 times the largest speed of the wave motion, about 1 m/s (the
// block's peak sinking speed by eq. 11 is 0.57 m/s, the crest particle speed c A / (d + A) 0.56
// m/s, the front on the plain of Section 6 about 1.0 m/s). C = 8 m/s blows up at the impact.
TEST(Stability, SoundSpeedSmallest) {
  const auto r = sph::test::run_stability(kSolitary, coarse({"physics.c=10"}));
  sph::test::expect_stable(r, kEnd, kMargin);
}

// A fixed step at 0.9 times the stability limit kCourantLimit h / c (stability_limit.hpp), damping
// phase included. (1.5 times: time_step_test.cpp.)
TEST(Stability, FixedStepBelowLimit) {
  const double dt = 0.9 * sph::kCourantLimit * 0.02 / 20.0;
  const auto r = sph::test::run_stability(kSolitary, coarse({"time.dt=" + std::to_string(dt)}));
  sph::test::expect_stable(r, kEnd, kMargin);
}

// The same with the Verlet scheme at 0.9 times its limit kCourantLimitVerlet h / c (the damping
// phase runs the leapfrog), and its heaviest block at the default step.
TEST(Stability, FixedStepBelowLimitVerlet) {
  const double dt = 0.9 * sph::kCourantLimitVerlet * 0.02 / 20.0;
  const auto r = sph::test::run_stability(kSolitary, coarse({"time.dt=" + std::to_string(dt), "time.scheme=\"verlet\""}));
  sph::test::expect_stable(r, kEnd, kMargin);
}
TEST(Stability, Block150kgVerlet) {
  const auto r = sph::test::run_stability(kSolitary, coarse({"body.mass=150", "time.scheme=\"verlet\""}));
  sph::test::expect_stable(r, kEnd, kMargin);
}

// A very coarse h: 0.05 m, four particle rows in the 0.21 m depth.
TEST(Stability, VeryCoarseH) {
  auto o = coarse({});
  o[0] = "resolution.h=0.05";
  const auto r = sph::test::run_stability(kSolitary, o);
  sph::test::expect_stable(r, kEnd, kMargin);
}

// Still water for 10 s (2D, h = 0.02 m, the 0.4 m x 0.21 m tank of still_water_test.cpp).
TEST(Stability, StillWater10s) {
  const std::string toml = "[case]\nname = \"still\"\ndim = 2\n[resolution]\nh = 0.02\n[time]\nend = 10.0\n"
                           "[output]\ninterval = 0.5\n[damping]\nmax_time = 1.0\n"
                           "[domain]\nmin = [-0.1, -0.1]\nmax = [0.5, 0.5]\n" +
                           sph::test::tank_walls_2d(0.4) + "[[fluid]]\nmin = [0, 0]\nmax = [0.4, 0.21]\n";
  const std::string file = ::testing::TempDir() + "still10.toml";
  { std::ofstream(file) << toml; }
  const auto r = sph::test::run_stability(file, {});
  sph::test::expect_stable(r, 10.0, kMargin);
}
