#pragma once
// Test helper: one 2D run at an extreme setting, watched after every step, with the figures the
// stability tests assert: non-finite values, fluid behind an analytic plane or inside a rigid
// body's box, fluid particles and mass, and the mechanical energy (energy_budget.hpp) against
// its value at t = 0 plus the work put in by the bodies. The stability guard of sphrun runs too
// (a run it stops fails the test with its message).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "../validation/case_runner.hpp"
#include "solver/energy_budget.hpp"
#include "solver/stability_guard.hpp"

namespace sph::test {

struct StabilityReport {
  bool ok = false;
  std::string error;
  double t_end = 0, wall_s = 0;
  long long steps = 0;
  std::size_t fluid0 = 0, fluid1 = 0, removed = 0;
  double mass0 = 0, mass1 = 0;
  long nonfinite = 0;            // fluid particle-steps with a non-finite value
  long crossings = 0;            // fluid particle-steps behind an active analytic plane
  long inside_body = 0;          // fluid particle-steps inside a rigid body's box
  std::string first_violation;   // the first of those, described
  double energy0 = 0, scale = 0; // total mechanical energy at t = 0 and the energy scale E_s [J/m]
  double max_excess = -1e300;    // max over t of E_fluid(t) - E_fluid(0) - W(t) [J/m]
  double work = 0;               // W at the end: the bodies' loss of mechanical energy [J/m]
  double vmax = 0, rho_dev = 0;  // largest fluid speed [m/s], largest |rho/rho0 - 1| in the main phase
  int longest_streak = 0;        // the guard's longest growing density oscillation [steps]
  double excess_fraction() const { return max_excess / scale; }
};

// Runs `file` with --set style overrides; energy every `energy_every` steps of the main phase.
inline StabilityReport run_stability(const std::string& file, const std::vector<std::string>& overrides,
                                     int energy_every = 10) {
  CaseRun<2> c(file, overrides);
  auto& s = *c.sim;
  c.opt.out_dir.clear();
  StabilityReport r;
  r.fluid0 = s.P.count(Kind::Fluid);
  r.mass0 = sph::fluid_mass(s);
  std::vector<Vec<2>> body_size;
  for (const ParamSet& b : c.in.list("body")) body_size.push_back(b.vec<2>("max") - b.vec<2>("min"));
  StabilityGuard<2> guard;
  bool started = false;
  double ef0 = 0, eb0 = 0;
  auto energy = [&](const SolverState<2>& sim) {
    const EnergyBudget e = energy_budget(sim);
    if (!started) {
      started = true;
      ef0 = e.fluid();
      eb0 = e.bodies;
      r.energy0 = e.total();
      double zmin = 1e300, m = 0;
      for (std::size_t i = 0; i < sim.P.size(); ++i)
        if (sim.is_fluid(i)) {
          zmin = std::min(zmin, sim.P.x[1][i]);
          m += sim.P.m[i];
        }
      double mb = 0;
      for (const auto& b : sim.bodies) mb += b.mass;
      r.scale = (e.potential - m * sim.prm.g * zmin) + (e.bodies - mb * sim.prm.g * zmin) + e.kinetic;
    }
    r.work = eb0 - e.bodies;
    r.max_excess = std::max(r.max_excess, e.fluid() - ef0 - r.work);
  };
  auto violation = [&](long& counter, const std::string& what) {
    if (counter++ == 0 && r.first_violation.empty()) r.first_violation = what;
  };
  RunHooks<2> hooks;
  hooks.check = [&](const SolverState<2>& sim) {
    const auto& P = sim.P;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (!sim.is_fluid(i)) continue;
      const Vec<2> x = P.pos(i);
      if (!std::isfinite(x[0] + x[1] + P.v[0][i] + P.v[1][i] + P.rho[i]))
        violation(r.nonfinite, "non-finite particle " + std::to_string(P.id[i]));
      for (const auto& w : sim.walls) {
        Vec<2> n;
        if (w.active && w.type == AnalyticWall<2>::Type::Plane && w.distance(x, n) < 0)
          violation(r.crossings, "particle " + std::to_string(P.id[i]) + " behind wall '" + sim.tag_label(w.tag) +
                                     "' at t = " + std::to_string(sim.time));
      }
      for (std::size_t b = 0; b < sim.bodies.size(); ++b) {
        const Vec<2> lo = sim.bodies[b].pos, hi = lo + body_size[b];
        if (x[0] > lo[0] && x[0] < hi[0] && x[1] > lo[1] && x[1] < hi[1])
          violation(r.inside_body, "particle " + std::to_string(P.id[i]) + " inside body '" + sim.bodies[b].name +
                                       "' at t = " + std::to_string(sim.time));
      }
      if (sim.time >= 0) {
        r.vmax = std::max(r.vmax, P.vel(i).norm());
        r.rho_dev = std::max(r.rho_dev, std::abs(P.rho[i] / sim.prm.rho0 - 1.0));
      }
    }
    if (sim.time >= 0 && (!started || sim.steps % energy_every == 0)) energy(sim);
    return guard.check(sim);
  };
  const auto t0 = std::chrono::steady_clock::now();
  const RunResult res = run_case(s, c.opt, hooks);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (res.ok) energy(s);
  r.ok = res.ok;
  r.error = res.error;
  r.t_end = s.time;
  r.steps = res.steps + res.damping_steps;
  r.fluid1 = s.P.count(Kind::Fluid);
  r.removed = res.removed;
  r.mass1 = sph::fluid_mass(s) + res.removed_mass;
  r.longest_streak = guard.longest_streak();
  std::printf("%s: ok %d, t = %.3f s, %lld steps, wall %.1f s; fluid %zu -> %zu, mass %.6g -> %.6g; violations "
              "%ld non-finite, %ld behind walls, %ld inside bodies; energy at t = 0 %.2f J/m, scale %.1f J/m, "
              "work by bodies %.2f J/m, largest E_f - E_f0 - W %+.3f J/m (%+.3f %% of the scale); max speed %.2f m/s, "
              "max |rho/rho0 - 1| %.3f; longest oscillation streak %d%s%s\n",
              ::testing::UnitTest::GetInstance()->current_test_info()->name(), r.ok, r.t_end, r.steps, r.wall_s,
              r.fluid0, r.fluid1, r.mass0, r.mass1, r.nonfinite, r.crossings, r.inside_body, r.energy0, r.scale, r.work,
              r.max_excess, 100 * r.excess_fraction(), r.vmax, r.rho_dev, r.longest_streak,
              r.error.empty() ? "" : "; error: ", r.error.c_str());
  return r;
}

// The assertions every stability test makes; `margin` is the stated energy margin as a
// fraction of the energy scale E_s.
inline void expect_stable(const StabilityReport& r, double t_end, double margin) {
  EXPECT_TRUE(r.ok) << r.error;
  EXPECT_NEAR(r.t_end, t_end, 1e-9);
  EXPECT_EQ(r.nonfinite, 0) << r.first_violation;
  EXPECT_EQ(r.crossings, 0) << r.first_violation;
  EXPECT_EQ(r.inside_body, 0) << r.first_violation;
  EXPECT_EQ(r.removed, 0u);  // no [[outflow]] in these cases
  EXPECT_EQ(r.fluid1, r.fluid0);
  EXPECT_DOUBLE_EQ(r.mass1, r.mass0);
  EXPECT_GT(r.scale, 0);
  EXPECT_LT(r.max_excess, margin * r.scale) << "energy rose above its value at t = 0 plus the bodies' work";
}

}  // namespace sph::test
