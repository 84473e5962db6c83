// The flap wave maker ([[body]] motion = "flap_regular"): the body turns about its hinge through
// the leapfrog exactly as the analytic rotation of its particles at release, its particles move
// with omega x r, its face crosses the still-water level at the first-order Biesel flap stroke,
// the moment of the fluid force about the hinge is that of the wall's thrust, and the work it
// does reaches the stability guard's budget; bad keys are refused naming them.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "../validation/case_runner.hpp"
#include "body/flap_regular_motion.hpp"
#include "params/input_error.hpp"
#include "solver/energy_budget.hpp"
#include "solver/stability_guard.hpp"

namespace {

// A 2D flume 1.2 m long, d = 0.2 m, h = 0.02, a flap 0.04 m thick standing on the bed at its left
// end, hinged at the foot of its face (x = 0, the bed).
std::string flap_flume(const std::string& keys, double end = 1.0) {
  return "[case]\nname = \"flume\"\ndim = 2\n[resolution]\nh = 0.02\n[time]\nend = " + std::to_string(end) +
         "\n[damping]\nenabled = false\n[domain]\nmin = [-0.3, -0.1]\nmax = [1.3, 0.8]\n"
         "[physics]\ninitial_density = \"hydrostatic\"\n"
         "[[wall]]\npoint = [0, 0]\nnormal = [0, 1]\n[[wall]]\npoint = [1.2, 0]\nnormal = [-1, 0]\n"
         "[[fluid]]\nmin = [0, 0]\nmax = [1.2, 0.2]\n"
         "[[body]]\ntag = \"paddle\"\nmin = [-0.04, 0]\nmax = [0, 0.4]\n" + keys;
}
const char* kFlap = "motion = \"flap_regular\"\nhinge = [0, 0]\nwave_height = 0.02\nperiod = 1.0\ndepth = 0.2\n"
                    "ramp_periods = 1\n";

std::string refusal(const std::string& toml) { return sph::test::case_refusal<2>(toml); }

// kd of the linear dispersion relation w^2 = g k tanh(kd), by bisection (independent of the library's Newton)
double dispersion_kd(double T, double d, double g) {
  const double w2 = std::pow(2 * M_PI / T, 2);
  double lo = 1e-6, hi = 50.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (g * (mid / d) * std::tanh(mid) < w2 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TEST(FlapMotion, TurnsItsParticlesAboutTheHingeAtTheBieselStroke) {
  sph::test::CaseRun<2> c(flap_flume(kFlap, 2.0));
  c.opt.out_dir.clear();
  const auto& body = c.sim->bodies.at(0);
  ASSERT_TRUE(body.motion);
  ASSERT_STREQ(body.motion->name(), "flap_regular");
  const auto& m = dynamic_cast<const sph::FlapRegularMotion<2>&>(*body.motion);
  ASSERT_TRUE(m.hinge());
  const sph::Vec<2> c0(0.0, 0.0);
  std::map<std::int64_t, sph::Vec<2>> x0;  // each body particle at release, by id
  {
    const auto& P = c.sim->P;
    for (std::size_t i = c.sim->static_end(); i < P.size(); ++i) x0[P.id[i]] = P.pos(i);
  }
  ASSERT_GT(x0.size(), 50u);
  double worst_x = 0, worst_v = 0, worst_surface = 0, worst_angle = 0, peak = 0;
  sph::RunHooks<2> hooks;
  hooks.on_step = [&](const sph::SolverState<2>& s) {
    const double th = m.angle(s.time), w = m.angle_rate(s.time);
    worst_angle = std::max(worst_angle, std::abs(s.bodies[0].angle - th));
    const auto& P = s.P;
    double xa = 0, za = 0, xb = 0, zb = 0;  // two particles of the face x0 = 0
    for (std::size_t i = s.static_end(); i < P.size(); ++i) {
      const sph::Vec<2> r = x0.at(P.id[i]) - c0;  // the analytic rotation of the release position
      const sph::Vec<2> want(r[0] * std::cos(th) + r[1] * std::sin(th), -r[0] * std::sin(th) + r[1] * std::cos(th));
      worst_x = std::max(worst_x, (P.pos(i) - c0 - want).norm());
      const sph::Vec<2> v(w * want[1], -w * want[0]);  // omega x r
      worst_v = std::max(worst_v, (sph::Vec<2>(P.v[0][i], P.v[1][i]) - v).norm());
      if (r[0] == 0.0 && std::abs(r[1] - 0.1) < 1e-9) xa = P.x[0][i], za = P.x[1][i];
      if (r[0] == 0.0 && std::abs(r[1] - 0.3) < 1e-9) xb = P.x[0][i], zb = P.x[1][i];
    }
    ASSERT_GT(zb, za);
    const double at_surface = xa + (xb - xa) * (0.2 - za) / (zb - za);  // the face at the still-water level
    worst_surface = std::max(worst_surface, std::abs(at_surface - m.surface_offset(s.time)));
    if (s.time > 1.0) peak = std::max(peak, std::abs(at_surface));  // after the ramp
  };
  const auto r = sph::run_case(*c.sim, c.opt, hooks);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_LT(worst_angle, 1e-12);
  EXPECT_LT(worst_x, 1e-12);  // m
  EXPECT_LT(worst_v, 1e-12);  // m/s
  EXPECT_LT(worst_surface, 1e-12);
  // Biesel's flap (Dean & Dalrymple 1991, eq. 6.3.16): H/S = 4 sinh kd (1 - cosh kd + kd sinh kd) / (kd (sinh 2kd + 2kd))
  const double kd = dispersion_kd(1.0, 0.2, 9.8);
  const double HS = 4 * std::sinh(kd) * (1 - std::cosh(kd) + kd * std::sinh(kd)) / (kd * (std::sinh(2 * kd) + 2 * kd));
  EXPECT_NEAR(kd, m.kd(), 1e-6);
  EXPECT_NEAR(m.stroke(), 0.02 / HS, 1e-6 * m.stroke());
  EXPECT_NEAR(2 * peak, 0.02 / HS, 1e-4 * m.stroke());  // the stroke measured on the turned particles
}

TEST(FlapMotion, MomentIsTheWallThrustsAndItsWorkIsDeclared) {
  sph::test::CaseRun<2> c(flap_flume(kFlap, 1.0));
  c.opt.out_dir.clear();
  auto& body = c.sim->bodies.at(0);
  // The thrust on the flap's face and its moment about the hinge at the bed, averaged over the run
  // after the water has met the face (t > 0.3 s; no damping phase here): for hydrostatic pressure the
  // thrust acts a third of the depth above the bed; the SPH wall's acts higher by up to h (the fluid
  // nearest the bed is held off by the bed too): 0.55 h here, 0.6 h at h = d/20 (the pipeline's flap).
  double force = 0, moment = 0;
  sph::StabilityGuard<2> guard;
  sph::RunHooks<2> hooks;
  hooks.check = [&](const sph::SolverState<2>& s) { return guard.check(s); };
  hooks.on_step = [&](const sph::SolverState<2>& s) {
    if (s.time < 0.3) return;
    force += s.bodies[0].force[0];
    moment += s.bodies[0].moment;
  };
  const auto r = sph::run_case(*c.sim, c.opt, hooks);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_LT(force, 0.0);  // the water pushes the flap back
  const double lever = moment / force;
  EXPECT_GT(lever, 0.2 / 3) << "moment " << moment << " N m/m, force " << force;
  EXPECT_LT(lever, 0.2 / 3 + 0.02) << "moment " << moment << " N m/m, force " << force;
  EXPECT_GT(body.work_in, 0.0);
  const sph::EnergyBudget e = sph::energy_budget(*c.sim);
  EXPECT_EQ(e.input, body.work_in);
  EXPECT_LT(guard.max_energy_rise(), 0.05 * guard.energy_scale());
}

TEST(FlapMotion, BadKeysRefusedNamingThem) {
  const std::string no_hinge =
      refusal(flap_flume("motion = \"flap_regular\"\nwave_height = 0.02\nperiod = 1.0\ndepth = 0.2\n"));
  EXPECT_EQ(no_hinge.rfind("test.toml:", 0), 0u) << no_hinge;
  EXPECT_NE(no_hinge.find("[body] hinge: motion = \"flap_regular\" needs hinge = [x, y] (m)"), std::string::npos)
      << no_hinge;
  const std::string up = refusal(flap_flume(std::string(kFlap) + "axis = \"y\"\n"));
  EXPECT_NE(up.find("[body] axis = \"y\": a flap turns about a horizontal line normal to 'axis', which must be "
                    "horizontal; allowed: x"), std::string::npos) << up;
  std::string off = flap_flume(kFlap);
  off.replace(off.find("hinge = [0, 0]"), 14, "hinge = [0.5, 0]");
  const std::string o = refusal(off);
  EXPECT_NE(o.find("[body] hinge: the hinge's x = 0.5 m is off the paddle; allowed: x from -0.04 to 0 m"),
            std::string::npos) << o;
  const std::string a = refusal(flap_flume(std::string(kFlap) + "representation = \"analytic\"\n"));
  EXPECT_NE(a.find("[body] motion: motion = \"flap_regular\" turns the body about its hinge, which is not done with "
                   "representation = \"analytic\""), std::string::npos) << a;
  const std::string h = refusal(flap_flume("motion = \"flap_regular\"\nhinge = [0, 0]\nperiod = 1.0\ndepth = 0.2\n"));
  EXPECT_NE(h.find("[body] wave_height: motion = \"flap_regular\" needs wave_height > 0 (m)"), std::string::npos) << h;
}

// In 3D the flap turns in the x-z plane about the line y through the hinge: y stays, x and z turn.
TEST(FlapMotion, TurnsAboutTheHorizontalLineNormalToItsAxisIn3D) {
  sph::test::CaseRun<3> c(
      "[case]\nname = \"flume3d\"\ndim = 3\n[resolution]\nh = 0.04\n[time]\nend = 0.4\n[damping]\nenabled = false\n"
      "[domain]\nmin = [-0.3, -0.1, -0.1]\nmax = [1.3, 0.3, 0.8]\n"
      "[[wall]]\npoint = [0, 0, 0]\nnormal = [0, 0, 1]\n[[wall]]\npoint = [1.2, 0, 0]\nnormal = [-1, 0, 0]\n"
      "[[wall]]\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\n[[wall]]\npoint = [0, 0.2, 0]\nnormal = [0, -1, 0]\n"
      "[[fluid]]\nmin = [0, 0, 0]\nmax = [1.2, 0.2, 0.2]\n"
      "[[body]]\ntag = \"paddle\"\nmin = [-0.04, 0, 0]\nmax = [0, 0.2, 0.4]\nmotion = \"flap_regular\"\n"
      "hinge = [0, 0, 0]\nwave_height = 0.02\nperiod = 0.5\ndepth = 0.2\nramp_periods = 0.5\n");
  c.opt.out_dir.clear();
  const auto& m = dynamic_cast<const sph::FlapRegularMotion<3>&>(*c.sim->bodies.at(0).motion);
  std::map<std::int64_t, sph::Vec<3>> x0;
  for (std::size_t i = c.sim->static_end(); i < c.sim->P.size(); ++i) x0[c.sim->P.id[i]] = c.sim->P.pos(i);
  double worst = 0, largest_turn = 0;
  sph::RunHooks<3> hooks;
  hooks.on_step = [&](const sph::SolverState<3>& s) {
    const double th = m.angle(s.time);
    largest_turn = std::max(largest_turn, std::abs(th));
    for (std::size_t i = s.static_end(); i < s.P.size(); ++i) {
      const sph::Vec<3> r = x0.at(s.P.id[i]);  // the hinge at the origin
      const sph::Vec<3> want(r[0] * std::cos(th) + r[2] * std::sin(th), r[1], -r[0] * std::sin(th) + r[2] * std::cos(th));
      worst = std::max(worst, (s.P.pos(i) - want).norm());
    }
  };
  const auto r = sph::run_case(*c.sim, c.opt, hooks);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_GT(largest_turn, 0.01);  // it did turn (rad)
  EXPECT_LT(worst, 1e-12);
}
