// The absorbing zone (solver/absorbing_zone.hpp): no damping at its entrance, the full rate at its
// far end, quadratic between (rate / 4 half-way), none outside the box; "-x" turns it around.
#include <gtest/gtest.h>

#include "solver/absorbing_zone.hpp"

TEST(AbsorbingZone, RateGrowsQuadraticallyIntoTheZone) {
  sph::AbsorbingZone z{{3.0, -0.1}, {4.5, 0.8}, 0, 1, 10.0};
  EXPECT_EQ(z.rate_at<2>(sph::Vec<2>(3.0, 0.1)), 0.0);
  EXPECT_NEAR(z.rate_at<2>(sph::Vec<2>(3.75, 0.1)), 2.5, 1e-12);
  EXPECT_NEAR(z.rate_at<2>(sph::Vec<2>(4.5, 0.1)), 10.0, 1e-12);
  EXPECT_EQ(z.rate_at<2>(sph::Vec<2>(2.9, 0.1)), 0.0);
  EXPECT_EQ(z.rate_at<2>(sph::Vec<2>(4.0, 0.9)), 0.0);  // above the box
  sph::AbsorbingZone back{{0.0, -0.1}, {1.0, 0.8}, 0, -1, 8.0};
  EXPECT_NEAR(back.rate_at<2>(sph::Vec<2>(0.0, 0.1)), 8.0, 1e-12);
  EXPECT_EQ(back.rate_at<2>(sph::Vec<2>(1.0, 0.1)), 0.0);
}
