// The body-motion family (body/): a prescribed motion moves its body and the body's particles
// exactly along s(t) through the leapfrog, gives the fluid the velocity s'(t), and declares the
// work it does, so that the stability guard does not stop a paddle that feeds the fluid; the
// table motion interpolates its points.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "../validation/case_runner.hpp"
#include "body/free_motion.hpp"
#include "body/prescribed_motion.hpp"
#include "solver/stability_guard.hpp"

namespace {

// A 2D tank with a paddle: a box of boundary particles standing in the water at the left end.
std::string paddle_tank() {
  return "[case]\nname = \"paddle\"\ndim = 2\n[resolution]\nh = 0.02\n[time]\nend = 0.4\n"
         "[damping]\nenabled = false\n[domain]\nmin = [-0.1, -0.1]\nmax = [1.3, 0.8]\n" +
         sph::test::tank_walls_2d(1.2) + "[[fluid]]\nmin = [0.12, 0]\nmax = [1.2, 0.2]\n"
         "[[body]]\ntag = \"paddle\"\nmin = [0.04, 0.05]\nmax = [0.08, 0.4]\nmass = 20.0\nwidth = 0.4\n"
         "motion = \"translation\"\n";
}

}  // namespace

TEST(BodyMotion, PrescribedSineIsFollowedAndItsWorkDeclared) {
  sph::test::CaseRun<2> c(paddle_tank());
  c.opt.out_dir.clear();
  auto& body = c.sim->bodies.at(0);
  const double A = 0.02, T = 0.4;
  auto motion = std::make_shared<sph::SineMotion<2>>(0, A, T);
  body.motion = motion;
  const sph::Vec<2> p0 = body.pos;
  auto mean_x = [&](const sph::SolverState<2>& s) {  // of the paddle's particles
    double x = 0;
    int n = 0;
    for (std::size_t i = s.static_end(); i < s.P.size(); ++i) x += s.P.x[0][i], ++n;
    return x / n;
  };
  const double x0 = mean_x(*c.sim);
  sph::StabilityGuard<2> guard;
  sph::RunHooks<2> hooks;
  double worst_pos = 0, worst_particles = 0, worst_vel = 0;
  hooks.check = [&](const sph::SolverState<2>& s) { return guard.check(s); };
  hooks.on_step = [&](const sph::SolverState<2>& s) {
    const auto& b = s.bodies[0];
    worst_pos = std::max(worst_pos, (b.pos - p0 - motion->offset(s.time)).norm());
    worst_particles = std::max(worst_particles, std::abs(mean_x(s) - x0 - motion->offset(s.time)[0]));
    worst_vel = std::max(worst_vel, (b.vel - motion->velocity(s.time)).norm());
    for (std::size_t i = s.static_end(); i < s.P.size(); ++i) ASSERT_EQ(s.P.v[0][i], b.vel[0]);
  };
  const auto r = sph::run_case(*c.sim, c.opt, hooks);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_LT(worst_pos, 1e-12);
  EXPECT_LT(worst_particles, 1e-12);
  EXPECT_LT(worst_vel, 1e-12);
  // it pushed the water: work done on the fluid, counted as input, not as energy created
  EXPECT_GT(body.work_in, 0.0);
  const sph::EnergyBudget e = sph::energy_budget(*c.sim);
  EXPECT_EQ(e.input, body.work_in);
  EXPECT_EQ(e.bodies, 0.0);  // a prescribed body's own energy is not the case's
  EXPECT_LT(guard.max_energy_rise(), 0.05 * guard.energy_scale());
}

TEST(BodyMotion, FreeBodyUnchangedByTheFamily) {
  // the default motion of a body is free (eq. 7): V += h (F / M - g) along its free axes
  sph::RigidBody<2> b;
  b.mass = 2.0;
  b.free = {false, true};
  b.force = sph::Vec<2>(4.0, 6.0);
  const sph::BodyMotion<2>& m = sph::motion_of(b);
  EXPECT_STREQ(m.name(), "free");
  EXPECT_FALSE(m.prescribed());
  m.kick(b, 0.0, 0.5, 9.8);
  EXPECT_DOUBLE_EQ(b.vel[0], 0.0);
  EXPECT_DOUBLE_EQ(b.vel[1], 0.5 * (3.0 - 9.8));
  EXPECT_EQ(m.displacement(b, 0.0, 0.1), (0.1 * b.vel).eval());
}

TEST(BodyMotion, TableInterpolatesAndHolds) {
  const sph::TableMotion<2> t({0.0, 1.0, 3.0}, {sph::Vec<2>(0, 0), sph::Vec<2>(1, 0), sph::Vec<2>(1, 2)});
  EXPECT_EQ(t.offset(0.5), sph::Vec<2>(0.5, 0));
  EXPECT_EQ(t.offset(2.0), sph::Vec<2>(1, 1));
  EXPECT_EQ(t.offset(5.0), sph::Vec<2>(1, 2));
  EXPECT_EQ(t.velocity(2.0), sph::Vec<2>(0, 1));
  EXPECT_EQ(t.velocity(5.0), sph::Vec<2>(0, 0));
  EXPECT_THROW(sph::TableMotion<2>({0.0, 0.0}, {sph::Vec<2>::Zero(), sph::Vec<2>::Zero()}), std::invalid_argument);
}
