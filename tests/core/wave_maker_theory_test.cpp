// Wave-maker theory (libsph/waves/, libsph/body/): Goring's piston trajectory moves with the
// depth-averaged velocity of the wave at the paddle and ends one stroke S = sqrt(16 H d / 3) on;
// Biesel's height/stroke ratios at their shallow and deep limits; the linear dispersion relation;
// the regular-wave piston's stroke and velocity; the motion table's CSV and its refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/solitary_wave.hpp"
#include "body/motion_table.hpp"
#include "body/piston_solitary_motion.hpp"
#include "body/regular_wave_motion.hpp"
#include "params/input_error.hpp"
#include "waves/biesel_transfer.hpp"
#include "waves/goring_piston.hpp"
#include "waves/linear_dispersion.hpp"

namespace {

constexpr double g = 9.8;

std::string refusal(const std::string& csv) {
  try {
    sph::parse_motion_table(csv, "paddle.csv");
  } catch (const sph::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(GoringPiston, PaddleMovesWithTheDepthAveragedVelocityOfTheWave) {
  for (double Hd : {0.1, 0.3, 0.6}) {
    const double d = 0.2, H = Hd * d;
    const sph::goring::Piston p{H, d, g};
    const double c = sph::solitary::celerity(H, d, g), k = std::sqrt(3 * H / (4 * d * d * d));
    EXPECT_DOUBLE_EQ(p.c(), c);
    const double umax = c * H / (d + H);
    double worst = 0;
    for (double t = 0.01; t < 2 * p.t0(); t += 0.01) {
      // eq. (9) with its crest at c (t - t0) from the stroke's middle, at the paddle's place
      const double X = p.centred(t);
      const double eta = sph::solitary::profile(X, c * (t - p.t0()), H, d) - d;
      const double e = 1e-6, fd = (p.offset(t + e) - p.offset(t - e)) / (2 * e);  // dX/dt of the Newton solution
      worst = std::max(worst, std::abs(fd - c * eta / (d + eta)));
      // the implicit equation itself
      EXPECT_NEAR(X, H / (k * d) * std::tanh(k * (c * (t - p.t0()) - X)), 1e-13);
    }
    EXPECT_LT(worst, 1e-6 * umax) << "H/d = " << Hd;
    EXPECT_NEAR(p.velocity(p.t0()), umax, 1e-12 * umax);  // the crest at the paddle
  }
}

TEST(GoringPiston, StrokeIsMonotoneAndApproachesS) {
  for (double Hd : {0.1, 0.3}) {
    const double d = 0.2, H = Hd * d;
    const sph::goring::Piston p{H, d, g};
    const double S = std::sqrt(16 * H * d / 3);
    EXPECT_NEAR(p.stroke(), S, 1e-14);
    EXPECT_EQ(p.offset(0.0), 0.0);
    EXPECT_EQ(p.offset(-1.0), 0.0);
    double prev = 0;
    for (double t = 0.001; t < 4 * p.t0(); t += 0.001) {
      const double x = p.offset(t);
      ASSERT_GE(x, prev) << "t = " << t;
      ASSERT_LT(x, S);
      prev = x;
    }
    EXPECT_NEAR(p.offset(2 * p.t0()), S, 2e-3 * S);   // tanh(3.8 + H/d) of the start and the end
    EXPECT_NEAR(p.offset(4 * p.t0()), S, 1.1e-3 * S);
    EXPECT_NEAR(p.offset(p.t0()), 0.5 * S, 1e-3 * S);  // mid-stroke when the crest leaves
  }
}

TEST(GoringPiston, MotionAlongItsAxis) {
  const sph::PistonSolitaryMotion<2> m(0, 0.06, 0.2, g);
  EXPECT_TRUE(m.prescribed());
  EXPECT_STREQ(m.name(), "piston_solitary");
  const double t = 0.7;
  EXPECT_EQ(m.offset(t)[1], 0.0);
  EXPECT_EQ(m.offset(t)[0], m.piston().offset(t));
  EXPECT_EQ(m.velocity(t)[0], m.piston().velocity(t));
}

TEST(Biesel, HeightOverStrokeAtTheShallowAndDeepLimits) {
  for (double kd : {1e-3, 1e-2}) {
    EXPECT_NEAR(sph::waves::piston_height_over_stroke(kd) / kd, 1.0, kd * kd);  // H/S -> kd
    EXPECT_NEAR(sph::waves::flap_height_over_stroke(kd) / kd, 0.5, kd * kd);    // H/S -> kd/2
  }
  for (double kd : {10.0, 20.0}) {
    EXPECT_NEAR(sph::waves::piston_height_over_stroke(kd), 2.0, 1e-6);
    EXPECT_NEAR(sph::waves::flap_height_over_stroke(kd), 2.0, 0.21);  // 2 - 2/kd + O(e^-kd)
    EXPECT_NEAR(sph::waves::flap_height_over_stroke(kd), 2.0 - 2.0 / kd, 1e-3);
  }
  // kd = 1: Dean & Dalrymple's piston form 4 sinh^2 kd / (sinh 2kd + 2kd)
  EXPECT_NEAR(sph::waves::piston_height_over_stroke(1.0), 4 * std::pow(std::sinh(1.0), 2) / (std::sinh(2.0) + 2), 1e-14);
  // both rise with kd; the flap makes less wave than the piston for the same stroke
  for (double kd = 0.05; kd < 5; kd += 0.05) {
    EXPECT_GT(sph::waves::piston_height_over_stroke(kd + 0.01), sph::waves::piston_height_over_stroke(kd));
    EXPECT_LT(sph::waves::flap_height_over_stroke(kd), sph::waves::piston_height_over_stroke(kd));
  }
}

TEST(LinearDispersion, SolvesTheRelationAndItsLimits) {
  const double d = 0.2;
  for (double T : {0.3, 0.8, 1.2, 2.0, 10.0}) {
    const double k = sph::waves::wave_number(T, d, g), w = 2 * std::numbers::pi / T;
    EXPECT_NEAR(g * k * std::tanh(k * d), w * w, 1e-10 * w * w) << "T = " << T;
  }
  const double T = 60, w = 2 * std::numbers::pi / T;  // shallow: k = w / sqrt(g d)
  EXPECT_NEAR(sph::waves::wave_number(T, d, g), w / std::sqrt(g * d), 1e-3 * w / std::sqrt(g * d));
  const double Td = 0.2, wd = 2 * std::numbers::pi / Td;  // deep: k = w^2 / g
  EXPECT_NEAR(sph::waves::wave_number(Td, d, g), wd * wd / g, 1e-6 * wd * wd / g);
}

TEST(PistonRegular, StrokeFromBieselAndVelocityIsTheRate) {
  const double H = 0.02, T = 1.2, d = 0.2;
  const sph::PistonRegularMotion<2> m(0, H, T, d, g, 2 * T);
  const double kd = sph::waves::wave_number(T, d, g) * d;
  EXPECT_NEAR(m.kd(), kd, 1e-14);
  EXPECT_NEAR(m.stroke() * sph::waves::piston_height_over_stroke(kd), H, 1e-15);
  EXPECT_EQ(m.offset(0.0)[0], 0.0);
  EXPECT_EQ(m.velocity(0.0)[0], 0.0);
  EXPECT_NEAR(m.velocity(1e-4)[0], 0.0, 1e-4);  // starts from rest: the ramp
  EXPECT_NEAR(m.offset(2 * T + 0.25 * T)[0], 0.5 * m.stroke(), 1e-12);  // full amplitude after the ramp
  for (double t = 0.05; t < 4 * T; t += 0.05) {
    const double e = 1e-6;
    EXPECT_NEAR(m.velocity(t)[0], (m.offset(t + e)[0] - m.offset(t - e)[0]) / (2 * e), 1e-7) << t;
  }
}

TEST(MotionTable, ReadsRowsWithHeaderAndComments) {
  const auto t = sph::parse_motion_table("# paddle\nt_s, s_m\n0, 0\n0.5, 0.01 # half\n\n1.0,0.03\n", "p.csv");
  ASSERT_EQ(t.t.size(), 3u);
  EXPECT_EQ(t.t[1], 0.5);
  EXPECT_EQ(t.s[2], 0.03);
}

TEST(MotionTable, RefusesBadRowsNamingFileLineAndColumn) {
  EXPECT_EQ(refusal("0, 0\n0.1, abc\n"), "paddle.csv:2: column 2 (s [m]): 'abc' is not a number; allowed: a finite number");
  EXPECT_EQ(refusal("0, 0\n0.2, 1\n0.1, 2\n"),
            "paddle.csv:3: column 1 (t [s]): t = 0.1 after t = 0.2; allowed: times strictly increasing");
  EXPECT_EQ(refusal("0, 0, 1\n"), "paddle.csv:1: expected 2 columns (t [s], s [m]) separated by a comma, got 3");
  EXPECT_EQ(refusal("t, s\n0, 0\n"), "paddle.csv: 1 row of (t, s); allowed: 2 rows or more");
  EXPECT_EQ(refusal("0, 0\n1, nan\n"), "paddle.csv:2: column 2 (s [m]): nan is not finite; allowed: a finite number");
  EXPECT_EQ(refusal("0, 0\n1,\n"), "paddle.csv:2: column 2 (s [m]): '' is not a number; allowed: a finite number");
}
