// Wave makers from the case file ([[body]] motion = "piston_solitary", "sine", "piston_regular"):
// the body follows its prescribed trajectory exactly, its particles with it, the fluid force on it
// is kept, the work it does reaches the stability guard's budget as input, and the guard lets
// the paddle feed the flume.
#include <gtest/gtest.h>

#include <cmath>

#include "../validation/case_runner.hpp"
#include "body/piston_solitary_motion.hpp"
#include "params/input_error.hpp"
#include "solver/stability_guard.hpp"

namespace {

// A 2D flume 1.2 m long, d = 0.2 m, h = 0.02, a paddle standing on the bed at its left end.
std::string flume(const std::string& motion_keys) {
  return "[case]\nname = \"flume\"\ndim = 2\n[resolution]\nh = 0.02\n[time]\nend = 1.0\n"
         "[damping]\nenabled = false\n[domain]\nmin = [-0.2, -0.1]\nmax = [1.3, 0.8]\n"
         "[[wall]]\npoint = [0, 0]\nnormal = [0, 1]\n[[wall]]\npoint = [1.2, 0]\nnormal = [-1, 0]\n"
         "[[fluid]]\nmin = [0, 0]\nmax = [1.2, 0.2]\n"
         "[[body]]\ntag = \"paddle\"\nmin = [-0.04, 0]\nmax = [0, 0.5]\n" + motion_keys;
}

std::string refusal(const std::string& toml) { return sph::test::case_refusal<2>(toml); }

}  // namespace

TEST(WaveMakerCase, PistonSolitaryFollowsGoringAndDeclaresItsWork) {
  sph::test::CaseRun<2> c(flume("motion = \"piston_solitary\"\nwave_height = 0.06\ndepth = 0.2\n"));
  c.opt.out_dir.clear();
  auto& body = c.sim->bodies.at(0);
  ASSERT_TRUE(body.motion);
  ASSERT_STREQ(body.motion->name(), "piston_solitary");
  const auto& m = dynamic_cast<const sph::PistonSolitaryMotion<2>&>(*body.motion);
  const sph::Vec<2> p0 = body.pos;
  sph::StabilityGuard<2> guard;
  sph::RunHooks<2> hooks;
  double worst_pos = 0, worst_vel = 0, peak_push = 0;
  hooks.check = [&](const sph::SolverState<2>& s) { return guard.check(s); };
  hooks.on_step = [&](const sph::SolverState<2>& s) {
    const auto& b = s.bodies[0];
    worst_pos = std::max(worst_pos, std::abs(b.pos[0] - p0[0] - m.piston().offset(s.time)));
    worst_vel = std::max(worst_vel, std::abs(b.vel[0] - m.piston().velocity(s.time)));
    EXPECT_EQ(b.pos[1], p0[1]);
    peak_push = std::max(peak_push, -b.force[0]);  // the water pushes back on the paddle
  };
  const auto r = sph::run_case(*c.sim, c.opt, hooks);
  ASSERT_TRUE(r.ok) << r.error;  // not stopped as a blow-up
  EXPECT_LT(worst_pos, 1e-12);
  EXPECT_LT(worst_vel, 1e-12);
  // near mid-stroke by t = 1 s (the crest leaves the stroke's middle at t0 = 1.08 s)
  EXPECT_GT(body.pos[0] - p0[0], 0.3 * m.piston().stroke());
  // the hydrostatic thrust on the paddle, rho g d^2 / 2 = 196 N/m, at least
  EXPECT_GT(peak_push, 150.0);
  EXPECT_GT(body.work_in, 0.0);
  const sph::EnergyBudget e = sph::energy_budget(*c.sim);
  EXPECT_EQ(e.input, body.work_in);
  EXPECT_LT(guard.max_energy_rise(), 0.05 * guard.energy_scale());
}

TEST(WaveMakerCase, SineAndRegularFromTheCase) {
  sph::test::CaseRun<2> s(flume("motion = \"sine\"\namplitude = 0.01\nperiod = 0.5\n"));
  ASSERT_TRUE(s.data.bodies.at(0).motion);
  EXPECT_STREQ(s.data.bodies[0].motion->name(), "sine");
  sph::test::CaseRun<2> r(flume("motion = \"piston_regular\"\nwave_height = 0.02\nperiod = 1.0\ndepth = 0.2\n"));
  EXPECT_STREQ(r.data.bodies.at(0).motion->name(), "piston_regular");
  std::string free_body = flume("motion = \"vertical\"\n");
  free_body.replace(free_body.find("min = [-0.04, 0]"), 16, "min = [-0.04, 0.1]");  // above the stop gap
  sph::test::CaseRun<2> f(free_body);
  EXPECT_FALSE(f.data.bodies.at(0).motion);  // free, eq. (7)
}

TEST(WaveMakerCase, MissingValuesRefusedNamingTheKey) {
  const std::string m = refusal(flume("motion = \"sine\"\nperiod = 0.5\n"));
  EXPECT_EQ(m.rfind("test.toml:", 0), 0u) << m;
  EXPECT_NE(m.find(": [body] amplitude: motion = \"sine\" needs amplitude > 0 (m); allowed: a positive number"),
            std::string::npos) << m;
  const std::string e = refusal(flume("motion = \"piston_solitary\"\nwave_height = 0.15\ndepth = 0.2\n"));
  EXPECT_NE(e.find("[body] wave_height: H/d = 0.75 for a solitary wave; allowed: H/d <= 0.6"), std::string::npos) << e;
  const std::string a = refusal(flume("motion = \"sine\"\namplitude = 0.01\nperiod = 0.5\naxis = \"z\"\n"));
  EXPECT_NE(a.find("[body] axis = \"z\": the case is 2D; allowed: x, y"), std::string::npos) << a;
}
