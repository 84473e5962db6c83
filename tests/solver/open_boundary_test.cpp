// Open boundaries (libsph/open/): the inflow's next layer, the hold of a buffer, and a channel fed
// by an [[inflow]] and drained by a velocity outlet: the buffers move on their lattice at U,
// every particle that enters or leaves is in the mass ledger, the work of the buffers reaches the
// stability guard's budget, and the current keeps its depth and velocity.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "../validation/case_runner.hpp"
#include "solver/diagnostics.hpp"
#include "open/held_rates.hpp"
#include "open/inflow_layer.hpp"
#include "solver/stability_guard.hpp"

namespace {

sph::OpenRegion<2> inflow_box() {
  sph::OpenRegion<2> r;
  r.lo = {0.0, 0.0};
  r.hi = {0.04, 0.1};
  r.axis = 0;
  r.speed = 0.2;
  return r;
}

// A buffer of three columns of particles (dx = 0.01) whose nearest column is s from the upstream face.
sph::Particles<2> columns(double s) {
  sph::Particles<2> P;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 4; ++k)
      P.push({s + 0.01 * c, 0.005 + 0.01 * k}, {0.2, 0.0}, 0.1, 1000.0 + k, sph::Kind::Fluid, -1);
  P.push({0.2, 0.005}, {0.0, 0.0}, 0.1, 1000.0, sph::Kind::Fluid, -1);  // downstream, outside the buffer
  return P;
}

// A 2D channel 1 m long, d = 0.1 m at h = 0.02 (5 rows), U = 0.2 m/s from an inflow at x = 0 to a
// velocity outlet at x = 0.9-1.0; the fluid starts at U (no damping phase).
std::string channel(const std::string& time = "end = 2.0\n") {
  return "[case]\nname = \"channel\"\ndim = 2\n[resolution]\nh = 0.02\n[time]\n" + time +
         "[damping]\nenabled = false\n[domain]\nmin = [-0.1, -0.1]\nmax = [1.2, 0.4]\n"
         "[[wall]]\npoint = [0, 0]\nnormal = [0, 1]\n"
         "[[fluid]]\nmin = [0, 0]\nmax = [1.0, 0.1]\nvelocity = [0.2, 0]\n"
         "[[inflow]]\nmin = [0, 0]\nmax = [0.06, 0.15]\nvelocity = [0.2, 0]\n"
         "[[outflow]]\nmin = [0.9, 0]\nmax = [1.0, 0.15]\nvelocity = [0.2, 0]\n";
}

// The mean height of the fluid particles at 0.3 < x < 0.7.
double mean_height(const sph::SolverState<2>& s) {
  double z = 0;
  int k = 0;
  for (std::size_t i = 0; i < s.fluid_count(); ++i)
    if (s.P.x[0][i] > 0.3 && s.P.x[0][i] < 0.7) z += s.P.x[1][i], ++k;
  return z / k;
}

std::string refusal(const std::string& toml) { return sph::test::case_refusal<2>(toml); }

}  // namespace

TEST(InflowLayer, DueOnceTheNearestLayerIsASpacingFromTheFace) {
  const auto r = inflow_box();
  EXPECT_TRUE(sph::inflow_layer_due(r, columns(0.0099), 13, 0.01).empty());
  const sph::Particles<2> P = columns(0.0103);
  const auto layer = sph::inflow_layer_due(r, P, 13, 0.01);
  ASSERT_EQ(layer.size(), 4u);  // the nearest column only
  for (const auto i : layer) EXPECT_DOUBLE_EQ(P.x[0][i], 0.0103);
  const sph::Particles<2> q = sph::upstream_copies(r, P, layer, 0.01, 100);
  ASSERT_EQ(q.size(), 4u);
  for (std::size_t k = 0; k < q.size(); ++k) {
    EXPECT_NEAR(q.x[0][k], 0.0003, 1e-15);  // one spacing upstream, in the box
    EXPECT_EQ(q.x[1][k], P.x[1][layer[k]]);
    EXPECT_EQ(q.rho[k], P.rho[layer[k]]);
    EXPECT_EQ(q.v[0][k], 0.2);
    EXPECT_EQ(q.id[k], 100 + static_cast<std::int64_t>(k));
  }
  sph::OpenRegion<2> back = r;  // a flow along -x: its upstream face is max x
  back.speed = -0.2;
  sph::Particles<2> M = columns(0.0);
  for (auto& x : M.x[0]) x = 0.04 - x;
  EXPECT_TRUE(sph::inflow_layer_due(back, M, 13, 0.01).empty());
  for (auto& x : M.x[0]) x -= 0.0105;
  EXPECT_EQ(sph::inflow_layer_due(back, M, 13, 0.01).size(), 4u);
}

TEST(HeldRates, ZeroRatesTheVelocityAndTheWorkOfTheHold) {
  const auto r = inflow_box();
  sph::Particles<2> P = columns(0.005);
  const std::size_t n = P.size();
  std::array<std::vector<float>, 2> acc{std::vector<float>(n, 1.5f), std::vector<float>(n, -9.81f)};
  std::array<std::vector<float>, 2> xsph{std::vector<float>(n, 0.01f), std::vector<float>(n, 0.02f)};
  std::array<std::vector<float>, 2> none;
  std::vector<float> drho(n, 3.0f), no_rho;
  P.v[0][0] = 0.1;  // entering at half the speed
  sph::hold_xsph_and_density<2>({r}, P, n, xsph, drho, 1.0);
  const double dt = 1e-3;
  const double work = sph::hold_motion<2>({r}, P, n, acc, none, no_rho, dt, 1.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    EXPECT_EQ(acc[0][i], 0.0f);
    EXPECT_EQ(acc[1][i], 0.0f);
    EXPECT_EQ(xsph[0][i], 0.0f);
    EXPECT_EQ(drho[i], 0.0f);
    EXPECT_EQ(P.v[0][i], 0.2);
  }
  EXPECT_EQ(acc[0][n - 1], 1.5f);  // outside: untouched
  EXPECT_EQ(drho[n - 1], 3.0f);
  // 12 particles held against a = 1.5 m/s^2 along U, and one brought from 0.1 to 0.2 m/s
  const double expect = 12 * 0.1 * (-1.5 * 0.2) * dt + 0.5 * 0.1 * (0.04 - 0.01);
  EXPECT_NEAR(work, expect, 1e-9);
  // before t = 0 only the flow's axis is held, at rest: the water in the buffer settles
  P.v[0][0] = 0.1;
  P.v[1][0] = -0.05;
  acc[0][0] = 2.0f;
  acc[1][0] = -9.0f;
  drho[0] = 1.0f;
  xsph[0][0] = xsph[1][0] = 0.01f;
  sph::hold_xsph_and_density<2>({r}, P, n, xsph, drho, -0.5);
  sph::hold_motion<2>({r}, P, n, acc, none, no_rho, dt, -0.5);
  EXPECT_EQ(P.v[0][0], 0.0);
  EXPECT_EQ(acc[0][0], 0.0f);
  EXPECT_EQ(xsph[0][0], 0.0f);
  EXPECT_EQ(P.v[1][0], -0.05);
  EXPECT_EQ(acc[1][0], -9.0f);
  EXPECT_EQ(xsph[1][0], 0.01f);
  EXPECT_EQ(drho[0], 1.0f);
  // with a ramp the velocity rises from rest at t = 0
  sph::OpenRegion<2> ramped = r;
  ramped.ramp.T = 2.0;
  EXPECT_EQ(ramped.velocity_at(-0.1)[0], 0.0);
  EXPECT_NEAR(ramped.velocity_at(1.0)[0], 0.1, 1e-15);
  EXPECT_EQ(ramped.velocity_at(2.5)[0], 0.2);
}

TEST(OpenBoundaries, ChannelKeepsItsDepthVelocityAndMassLedger) {
  sph::test::CaseRun<2> c(channel());
  c.opt.out_dir.clear();
  const double m0 = sph::fluid_mass(*c.sim);
  sph::StabilityGuard<2> guard;
  sph::RunHooks<2> hooks;
  hooks.check = [&](const sph::SolverState<2>& s) { return guard.check(s); };
  double worst_buffer = 0, z_early = 0;
  std::size_t held = 0;
  hooks.on_step = [&](const sph::SolverState<2>& s) {
    for (std::size_t i = 0; i < s.fluid_count(); ++i)
      for (const auto& r : s.prm.open)
        if (r.contains(s.P.x, i)) {
          worst_buffer = std::max({worst_buffer, std::abs(s.P.v[0][i] - 0.2), std::abs(s.P.v[1][i])});
          held += s.acc[0][i] == 0.0f && s.acc[1][i] == 0.0f;
        }
    if (z_early == 0 && s.time >= 0.25) z_early = mean_height(s);
  };
  const auto res = sph::run_case(*c.sim, c.opt, hooks);
  ASSERT_TRUE(res.ok) << res.error;
  EXPECT_EQ(worst_buffer, 0.0);
  EXPECT_GT(held, 1000u);
  // 2 s at 0.2 m/s: 20 layers of 5 particles enter, about as many leave
  EXPECT_NEAR(static_cast<double>(res.added), 100.0, 5.0);
  EXPECT_NEAR(static_cast<double>(res.removed), static_cast<double>(res.added), 10.0);
  EXPECT_NEAR(m0 + res.added_mass - res.removed_mass, sph::fluid_mass(*c.sim), 1e-9 * m0);
  // the guard's budget holds the buffers' work: no rise of the energy less the input
  EXPECT_GT(c.sim->open_work, 0.0);
  EXPECT_LT(guard.max_energy_rise(), 0.01 * guard.energy_scale());
  // the water between the buffers: its mean velocity, its mass (the depth it holds: 100
  // particles at the start) and the mean height of its particles, against that at t = 0.25 s
  // (the repulsive bed lifts the starting lattice by 0.4 dx in the first 0.1 s)
  double u = 0;
  std::size_t k = 0;
  for (std::size_t i = 0; i < c.sim->fluid_count(); ++i)
    if (c.sim->P.x[0][i] > 0.3 && c.sim->P.x[0][i] < 0.7) u += c.sim->P.v[0][i], ++k;
  EXPECT_NEAR(static_cast<double>(k), 100.0, 4.0);
  EXPECT_NEAR(u / k, 0.2, 0.01);
  EXPECT_NEAR(mean_height(*c.sim), z_early, 0.02 * z_early);
}

TEST(OpenBoundaries, VerletSchemeHoldsTheBuffersToo) {
  sph::test::CaseRun<2> c(channel("end = 0.5\nscheme = \"verlet\"\n"));
  c.opt.out_dir.clear();
  double worst = 0;
  sph::RunHooks<2> hooks;
  hooks.on_step = [&](const sph::SolverState<2>& s) {
    for (std::size_t i = 0; i < s.fluid_count(); ++i)
      for (const auto& r : s.prm.open)
        if (r.contains(s.P.x, i)) worst = std::max(worst, std::abs(s.P.v[0][i] - 0.2));
  };
  const auto res = sph::run_case(*c.sim, c.opt, hooks);
  ASSERT_TRUE(res.ok) << res.error;
  EXPECT_EQ(worst, 0.0);
  EXPECT_NEAR(static_cast<double>(res.added), 25.0, 5.0);
}

// The fluid an inflow inserts between two steps is put in cell order with the rest: the rates the
// next step starts from (acc, drho: the Verlet scheme's update reads both) follow their particles,
// the new ones' are zero. (Left behind by the sort, they had the Verlet scheme blow up beside the
// buffer of pipelines/current.)
TEST(OpenBoundaries, InsertedFluidKeepsEveryParticlesRates) {
  for (const char* scheme : {"leapfrog", "verlet"}) {
    sph::test::CaseRun<2> c(channel(std::string("end = 0.5\nscheme = \"") + scheme + "\"\n"));
    auto& sim = *c.sim;
    sim.use_scheme(sim.prm.scheme);
    sim.start_open_boundaries();
    std::size_t fed = 0;
    for (int n = 0; n < 2000 && fed == 0; ++n) {
      sim.step(sim.stable_dt());
      std::map<std::int64_t, std::pair<float, float>> before;
      for (std::size_t i = 0; i < sim.fluid_count(); ++i) before[sim.P.id[i]] = {sim.acc[1][i], sim.drho[i]};
      fed = sim.feed_inflow().count;
      if (fed == 0) continue;
      std::size_t moved = 0, fresh = 0;
      for (std::size_t i = 0; i < sim.fluid_count(); ++i) {
        const auto it = before.find(sim.P.id[i]);
        if (it == before.end()) {
          ++fresh;
          EXPECT_EQ(sim.acc[1][i], 0.0f);
          EXPECT_EQ(sim.drho[i], 0.0f);
          continue;
        }
        EXPECT_EQ(sim.acc[1][i], it->second.first) << scheme << " id " << sim.P.id[i];
        EXPECT_EQ(sim.drho[i], it->second.second) << scheme << " id " << sim.P.id[i];
        moved += sim.acc[1][i] != 0.0f;
      }
      EXPECT_EQ(fresh, fed);
      EXPECT_GT(moved, 100u);  // the rates were there to move
    }
    EXPECT_EQ(fed, 5u) << scheme;  // one layer of the 5 rows
  }
}

TEST(OpenBoundaries, BadBuffersRefusedNamingTheKey) {
  auto with = [](const std::string& from, const std::string& to) {
    std::string t = channel();
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  const std::string two = refusal(with("max = [0.06, 0.15]\nvelocity = [0.2, 0]", "max = [0.06, 0.15]\nvelocity = [0.2, 0.1]"));
  EXPECT_NE(two.find("[inflow] velocity = [0.2, 0.1]: 2 non-zero components; allowed: a velocity along one axis"),
            std::string::npos) << two;
  const std::string thin = refusal(with("max = [0.06, 0.15]", "max = [0.03, 0.15]"));
  EXPECT_NE(thin.find("[inflow] max: the inflow box is 0.03 m long along x, the axis of its velocity; allowed: at least "
                      "the kernel support 2h = 0.04 m"), std::string::npos) << thin;
  const std::string dry = refusal(with("min = [0, 0]\nmax = [0.06, 0.15]", "min = [0, 0.2]\nmax = [0.06, 0.3]"));
  EXPECT_NE(dry.find("holds no fluid"), std::string::npos) << dry;
  const std::string both = refusal(with("[[outflow]]\nmin = [0.9, 0]", "[[outflow]]\nmin = [0.05, 0]"));
  EXPECT_NE(both.find("[outflow] min: the outflow box [0.05, 0] - [1, 0.15] overlaps the [inflow] box of line"),
            std::string::npos) << both;
  const std::string slow = refusal(with("max = [1.0, 0.15]\nvelocity = [0.2, 0]", "max = [1.0, 0.15]\nvelocity = [0, 0]"));
  EXPECT_NE(slow.find("[outflow] velocity = [0, 0]: 0 non-zero components"), std::string::npos) << slow;
}
