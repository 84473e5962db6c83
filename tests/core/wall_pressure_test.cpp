// The dummy wall particle's pressure (boundary/wall_pressure.hpp, Adami et al. 2012): from a
// hydrostatic fluid it is the hydrostatic pressure at the wall particle, whatever the weights;
// a wall that accelerates with gravity (free fall) gets the fluid's mean; never below zero.
#include <gtest/gtest.h>

#include "boundary/wall_pressure.hpp"

namespace {

constexpr double rho = 1000.0, g = 9.8, H = 0.3;

// Sums of wall particle w at yw over fluid particles at ys with weights ws, pressures rho g (H - y).
struct Sums {
  double sw = 0, spw = 0;
  sph::Vec<2> srw = sph::Vec<2>::Zero();
};
Sums sums(double yw, const std::vector<double>& ys, const std::vector<double>& ws) {
  Sums s;
  for (std::size_t k = 0; k < ys.size(); ++k) {
    s.sw += ws[k];
    s.spw += rho * g * (H - ys[k]) * ws[k];
    s.srw += rho * sph::Vec<2>(0.01 * k, yw - ys[k]) * ws[k];
  }
  return s;
}

}  // namespace

TEST(WallPressure, HydrostaticAtTheWallParticle) {
  const double yw = -0.005;
  const auto s = sums(yw, {0.005, 0.015, 0.004, 0.02}, {0.7, 0.2, 0.9, 0.05});
  const sph::Vec<2> ga(0.0, -g);  // a fixed wall
  EXPECT_NEAR(sph::WallPressure::pressure<2>(s.sw, s.spw, s.srw, ga), rho * g * (H - yw), 1e-9);
  // a different set of weights: the same pressure (the hydrostatic term corrects each one)
  const auto t = sums(yw, {0.005, 0.015}, {0.1, 0.6});
  EXPECT_NEAR(sph::WallPressure::pressure<2>(t.sw, t.spw, t.srw, ga), rho * g * (H - yw), 1e-9);
}

TEST(WallPressure, FreeFallSeesNoHydrostaticTerm) {
  const auto s = sums(-0.005, {0.005, 0.015}, {0.5, 0.5});
  const double mean = rho * g * (H - 0.01);
  EXPECT_NEAR(sph::WallPressure::pressure<2>(s.sw, s.spw, s.srw, sph::Vec<2>::Zero()), mean, 1e-9);
}

TEST(WallPressure, NeverInTensionAndZeroWithoutFluid) {
  // a wall particle far above the surface: the extrapolation is negative, the wall does not pull
  const auto s = sums(H + 0.05, {H - 0.005}, {1.0});
  EXPECT_EQ(sph::WallPressure::pressure<2>(s.sw, s.spw, s.srw, sph::Vec<2>(0.0, -g)), 0.0);
  EXPECT_EQ(sph::WallPressure::pressure<2>(0.0, 0.0, sph::Vec<2>::Zero(), sph::Vec<2>(0.0, -g)), 0.0);
}
