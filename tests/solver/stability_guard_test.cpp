// The stability guard (solver/stability_guard.hpp) and the energy it watches
// (solver/energy_budget.hpp): the wall potential is the integral of the repulsive force of eq. (6),
// energy put into a run stops it with a message that says so, and a stable run passes.
#include <gtest/gtest.h>

#include <fstream>

#include "../validation/case_runner.hpp"
#include "boundary/repulsive_force.hpp"
#include "solver/default_params.hpp"
#include "solver/stability_guard.hpp"

namespace {

std::string still_tank(double end) {
  return "[case]\nname = \"tank\"\ndim = 2\n[resolution]\nh = 0.04\n[time]\nend = " + std::to_string(end) +
         "\n[damping]\nmax_time = 0.5\n[domain]\nmin = [-0.1, -0.1]\nmax = [0.5, 0.5]\n" +
         sph::test::tank_walls_2d(0.4) + "[[fluid]]\nmin = [0, 0]\nmax = [0.4, 0.2]\n";
}

}  // namespace

// f = -dphi/dr for the repulsive force of eq. (6), and phi(r0) = 0.
TEST(EnergyBudget, WallPotentialIsTheIntegralOfTheRepulsiveForce) {
  const double D = 10.0, r0 = 0.02;
  const sph::RepulsiveForce f{D, r0};
  EXPECT_DOUBLE_EQ(f.potential(r0), 0.0);
  EXPECT_DOUBLE_EQ(f.potential(2 * r0), 0.0);
  for (double r : {0.3 * r0, 0.5 * r0, 0.8 * r0, 0.95 * r0}) {
    const double e = 1e-7;
    const double dphi = (f.potential(r + e) - f.potential(r - e)) / (2 * e);
    EXPECT_NEAR(-dphi, f.magnitude(r), 1e-5 * f.magnitude(r)) << r;
    EXPECT_GT(f.potential(r), 0.0);
  }
}

// The budget with a grid kept between calls (as the guard keeps it) is the budget computed
// afresh, to the bit, while a body and its boundary particles move.
TEST(EnergyBudget, KeptGridGivesTheSameBudget) {
  const std::string toml = "[case]\nname = \"block\"\ndim = 2\n[resolution]\nh = 0.02\n[time]\nend = 0.15\n"
                           "[damping]\nenabled = false\n[domain]\nmin = [-0.1, -0.1]\nmax = [1.2, 0.8]\n" +
                           sph::test::tank_walls_2d(1.0) + "[[fluid]]\nmin = [0, 0]\nmax = [1.0, 0.2]\n"
                           "[[body]]\ntag = \"block\"\nmin = [0.0, 0.2]\nmax = [0.2, 0.4]\nmass = 20.0\n"
                           "width = 0.4\nmotion = \"vertical\"\n";
  sph::test::CaseRun<2> c(toml);
  c.opt.out_dir.clear();
  ASSERT_GT(c.sim->P.size(), c.sim->fluid_count());  // boundary particles: the block's
  const double z0 = c.sim->bodies.at(0).pos[1];
  sph::RepulsiveParticles<2> kept;
  int checks = 0;
  double wall_max = 0;
  sph::RunHooks<2> hooks;
  hooks.on_step = [&](const auto& s) {
    if (s.steps % 25) return;
    const sph::EnergyBudget a = sph::energy_budget(s, kept), b = sph::energy_budget(s);
    EXPECT_EQ(a.kinetic, b.kinetic);
    EXPECT_EQ(a.potential, b.potential);
    EXPECT_EQ(a.elastic, b.elastic);
    EXPECT_EQ(a.wall, b.wall);
    EXPECT_EQ(a.bodies, b.bodies);
    wall_max = std::max(wall_max, a.wall);
    ++checks;
  };
  const auto r = sph::run_case(*c.sim, c.opt, hooks);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_GT(checks, 5);
  EXPECT_GT(wall_max, 0.0);  // the walls and the block's particles did push
  EXPECT_LT(c.sim->bodies[0].pos[1], z0 - 0.01);  // the block fell: its particles were regridded
}

// Still water: the guard lets it run, and its energy does not rise.
TEST(StabilityGuard, StillWaterPasses) {
  sph::test::CaseRun<2> c(still_tank(1.0));
  c.opt.out_dir.clear();
  sph::StabilityGuard<2> guard;
  sph::RunHooks<2> hooks;
  hooks.check = [&](const auto& s) { return guard.check(s); };
  const auto r = sph::run_case(*c.sim, c.opt, hooks);
  EXPECT_TRUE(r.ok) << r.error;
  EXPECT_LT(guard.longest_streak(), 8);
  EXPECT_GT(guard.energy_scale(), 0);
  EXPECT_LT(guard.max_energy_rise(), 0.01 * guard.energy_scale()) << guard.summary();
  std::printf("%s\n", guard.summary().c_str());
}

// Energy put in from outside (every fluid velocity raised 2 % per step from t = 0.1 s) stops the run
// on the energy check, with a message that names it.
TEST(StabilityGuard, EnergyCreationStopsTheRun) {
  sph::test::CaseRun<2> c(still_tank(1.0));
  c.opt.out_dir.clear();
  auto& sim = *c.sim;
  sph::StabilityGuard<2> guard;
  sph::RunHooks<2> hooks;
  hooks.check = [&](const auto& s) {
    if (s.time > 0.1) {
      sim.scale_fluid_velocity(1.02);
    }
    return guard.check(s);
  };
  const auto r = sph::run_case(sim, c.opt, hooks);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.error.find("the mechanical energy rose by"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("energy is being created"), std::string::npos) << r.error;
  EXPECT_LT(sim.time, 1.0);
  std::printf("stopped at t = %.3f s: %s\n", sim.time, r.error.c_str());
}

// The cause of a blow-up, by the parameters (solver/stability_limit.hpp).
TEST(StabilityLimit, CauseNamesTheTimeStepOrTheSoundSpeed) {
  sph::SolverParams<2> p = sph::default_solver_params<2>(0.02);
  ASSERT_EQ(p.c, 20);  // the schema's default
  EXPECT_FALSE(sph::time_step_warning(p));
  p.dt_fixed = 1.5 * sph::kCourantLimit * p.h / p.c;
  ASSERT_TRUE(sph::time_step_warning(p));
  EXPECT_NE(sph::time_step_warning(p)->find("1.50 times the stability limit"), std::string::npos);
  EXPECT_NE(sph::blowup_cause(p, 1.0).find("the fixed time step time.dt"), std::string::npos);
  p.dt_fixed = 0;
  p.c = 8;
  EXPECT_NE(sph::blowup_cause(p, 2.8).find("raise physics.c"), std::string::npos);
  p.c = 20;
  p.cfl = 1.5;
  EXPECT_NE(sph::blowup_cause(p, 1.0).find("time.cfl = 1.5"), std::string::npos);
}
