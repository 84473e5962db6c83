// Dummy wall particles (boundary/dummy_particles.hpp, Adami et al. 2012) in a still 2D tank: the
// wall carries the water's pressure (the bed's particles the hydrostatic pressure at their
// depth, the surface gauge rho g d), the force on the bed is the water's weight, and the water
// stays at rest (brought to rest as pipelines/stillwater/still2d_settled.toml: the square lattice
// at h = dx is unstable under pressure unless jittered and settled).
#include <gtest/gtest.h>

#include <cmath>

#include "../validation/case_runner.hpp"
#include "kernel/cubic_spline.hpp"
#include "monitor/surface_pressure.hpp"

namespace {

constexpr double L = 0.4, d = 0.2, h = 0.02, rho0 = 1000.0, g = 9.8;

std::unique_ptr<sph::test::CaseRun<2>> still_tank(const std::string& boundary) {
  const std::string toml = R"([case]
name = "still"
dim = 2
[resolution]
h = 0.02
jitter = 0.1
[physics]
boundary = ")" + boundary + R"("
delta = 0.1
[time]
end = 0.3
[damping]
alpha = 0.001
relaxation = 2
v_tol = 2e-4
a_tol = 0.01
max_time = 40
[domain]
min = [-0.05, -0.05]
max = [0.45, 0.3]
[[fluid]]
min = [0, 0]
max = [0.4, 0.2]
)";
  return std::make_unique<sph::test::CaseRun<2>>(toml + sph::test::tank_walls_2d(L));
}

}  // namespace

TEST(DummyWalls, StillTankCarriesTheHydrostaticPressure) {
  auto c = still_tank("dummy");
  auto& s = *c->sim;
  ASSERT_TRUE(s.walls.empty());
  const auto r = sph::run_case(s, c->opt);
  ASSERT_TRUE(r.ok) << r.error;
  // the water rests: every speed below 1 % of sqrt(g d)
  EXPECT_LT(sph::max_speed(s), 0.01 * std::sqrt(g * d));
  // the bed's force is the weight of the water (the side walls take none of it)
  const double weight = sph::fluid_mass(s) * g;
  const int bed = 0;  // the tags in declaration order: bottom, left, right
  ASSERT_EQ(s.tag_names[bed], "bottom");
  EXPECT_NEAR(-s.tag_force[bed][1], weight, 0.01 * weight);
  EXPECT_NEAR(s.tag_force[1][0], -s.tag_force[2][0], 0.02 * std::abs(s.tag_force[1][0]));  // the side walls balance
  // the bed's first row of particles (at dx/2 under the bed; the second, at 3dx/2, is 2h from
  // the fluid and holds no pressure at rest), away from the corners: the hydrostatic pressure at
  // their depth, rho0 g (d + dx/2), within 3 %
  double worst = 0;
  int n = 0;
  for (std::size_t i = s.fluid_count(); i < s.P.size(); ++i) {
    if (s.P.tag[i] != bed || s.P.x[0][i] < 0.1 || s.P.x[0][i] > 0.3 || s.P.x[1][i] < -h) continue;
    const double expect = rho0 * g * (d - s.P.x[1][i]);
    worst = std::max(worst, std::abs(s.P.p[i] - expect) / expect);
    ++n;
  }
  EXPECT_GT(n, 5);
  EXPECT_LT(worst, 0.03);
  // a surface pressure gauge on the bed reads rho0 g d within 3 %
  const sph::CubicSpline<2> W(h);
  const double pd = sph::surface_pressure<2>(s.P, W, h, g, sph::Vec<2>(0.2, 0.0), true);
  EXPECT_NEAR(pd, rho0 * g * d, 0.03 * rho0 * g * d);
}

TEST(DummyWalls, TheRepulsiveModelKeepsItsWallsAndGap) {
  auto rep = still_tank("repulsive");
  auto dum = still_tank("dummy");
  EXPECT_EQ(rep->sim->walls.size(), 3u);  // the paper's analytic planes
  // the first fluid row: at r0 = dx over the bed with eq. (6), at dx/2 with dummy particles
  auto lowest = [](const sph::Simulation<2>& s) {
    double y = 1e9;
    for (std::size_t i = 0; i < s.fluid_count(); ++i) y = std::min(y, s.P.x[1][i]);
    return y;
  };
  EXPECT_NEAR(lowest(*rep->sim), h, 0.1 * h + 1e-9);  // jitter 0.1 dx
  EXPECT_NEAR(lowest(*dum->sim), 0.5 * h, 0.1 * h + 1e-9);
}

// A gate of dummy particles holds the water through the damping phase, and its particles are
// gone once it opens at t = 0; the water then runs past where it stood.
TEST(DummyWalls, GateHoldsTheWaterThenGoes) {
  const std::string toml = R"([case]
name = "gate"
dim = 2
[resolution]
h = 0.01
[physics]
boundary = "dummy"
initial_density = "hydrostatic"
[time]
end = 0.15
[damping]
min_time = 0.1
max_time = 0.1
[domain]
min = [-0.05, -0.05]
max = [0.65, 0.3]
[[wall]]
type = "patch"
point = [0.1, 0]
edges = [[0, 0.25]]
normal = [-1, 0]
tag = "gate"
gate = true
[[fluid]]
min = [0, 0]
max = [0.1, 0.2]
)";
  sph::test::CaseRun<2> c(toml + sph::test::tank_walls_2d(0.6));
  auto& s = *c.sim;
  const int gate = 0;
  ASSERT_EQ(s.tag_names[gate], "gate");
  auto count = [&] {
    std::size_t n = 0;
    for (std::size_t i = s.fluid_count(); i < s.P.size(); ++i) n += s.P.tag[i] == gate;
    return n;
  };
  auto front = [&] {
    double x = 0;
    for (std::size_t i = 0; i < s.fluid_count(); ++i) x = std::max(x, s.P.x[0][i]);
    return x;
  };
  ASSERT_GT(count(), 20u);
  double held = 0;
  sph::RunHooks<2> hooks;
  hooks.on_step = [&](const auto& st) {
    if (st.time < 0) held = std::max(held, front());
  };
  const auto r = sph::run_case(s, c.opt, hooks);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_LT(held, 0.1);           // behind the gate in the damping phase
  EXPECT_EQ(count(), 0u);          // its particles removed at t = 0
  EXPECT_GT(front(), 0.15);        // and the surge past it 0.15 s later
}
