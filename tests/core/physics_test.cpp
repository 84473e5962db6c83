// The pieces of the model: EOS (eq. 4), viscosity (eq. 5), repulsive force (eq. 6), analytic walls.
#include <gtest/gtest.h>

#include "boundary/analytic_wall.hpp"
#include "boundary/repulsive_force.hpp"
#include "fluid/artificial_viscosity.hpp"
#include "fluid/linear_eos.hpp"

TEST(LinearEOS, PressureFromDensity) {
  sph::LinearEOS eos(20.0, 1000.0);
  EXPECT_DOUBLE_EQ(eos.pressure(1000.0), 0.0);
  EXPECT_DOUBLE_EQ(eos.pressure(1001.0), 400.0);
  EXPECT_DOUBLE_EQ(eos.pressure(999.0), -400.0);
  EXPECT_DOUBLE_EQ(eos.density(eos.pressure(1003.7)), 1003.7);
}

TEST(ArtificialViscosity, OnlyForApproachingPairs) {
  sph::ArtificialViscosity v{0.1, 20.0, 0.01};
  EXPECT_EQ(v.pi(+1e-3, 1e-4, 1000, 1000), 0.0);  // receding
  const double pi = v.pi(-1e-3, 1e-4, 1000, 1000);
  EXPECT_GT(pi, 0.0);
  EXPECT_NEAR(pi, 0.1 * 20 * 0.01 * 1e-3 / (1000 * (1e-4 + 1e-6)), 1e-15);
}

TEST(RepulsiveForce, RepulsiveWithinR0AndZeroBeyond) {
  sph::RepulsiveForce f{10.0, 0.01};
  EXPECT_EQ(f.magnitude(0.01), 0.0);
  EXPECT_EQ(f.magnitude(0.02), 0.0);
  double prev = 0;
  for (double r = 0.0099; r > 0.002; r -= 0.0005) {
    const double m = f.magnitude(r);
    EXPECT_GT(m, 0.0) << r;
    EXPECT_GT(m, prev) << "grows towards the wall, r = " << r;
    prev = m;
  }
  const double r = 0.005, q = 0.01 / r;
  EXPECT_NEAR(f.magnitude(r), 10.0 * (q * q * q * q - q * q) / r, 1e-9);
  EXPECT_TRUE(std::isfinite(f.magnitude(0.0)));
}

TEST(AnalyticWall, PlaneAndPatchDistances) {
  sph::AnalyticWall<2> plane;
  plane.point = {0, 0};
  plane.normal = {0, 1};
  sph::Vec<2> n;
  EXPECT_DOUBLE_EQ(plane.distance({0.3, 0.02}, n), 0.02);
  EXPECT_DOUBLE_EQ(n[1], 1.0);
  EXPECT_TRUE(plane.behind({0.3, -0.02}, 0.01));
  EXPECT_FALSE(plane.behind({0.3, -0.005}, 0.01));

  sph::AnalyticWall<3> patch;
  patch.type = sph::AnalyticWall<3>::Type::Patch;
  patch.point = {0, 0, 0};
  patch.normal = {0, 0, 1};
  patch.edges = {sph::Vec<3>(1, 0, 0), sph::Vec<3>(0, 1, 0)};
  sph::Vec<3> m;
  EXPECT_NEAR(patch.distance({0.5, 0.5, 0.03}, m), 0.03, 1e-15);
  EXPECT_NEAR(patch.distance({1.03, 0.5, 0.04}, m), 0.05, 1e-15);  // beyond an edge: distance to the edge
  EXPECT_NEAR(m[0], 0.6, 1e-12);
  EXPECT_NEAR(patch.distance({0.5, 0.5, -0.02}, m), 0.02, 1e-15);  // patches are two-sided
  EXPECT_LT(m[2], 0);
}
