// The gauge's wetting threshold (issue 24): a thin bore (one sparse particle layer, fluid fraction
// at most about 0.34) is dry at the default 0.5 and wet at 0.25; on a thick layer a lower
// threshold reads a higher surface, a higher one a lower surface, 0.5 the top layer + dx/2.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/free_surface.hpp"

namespace {

// 2D: `rows` rows of particles of volume dx^2 at z = dx/2, 3dx/2, ..., `step` dx apart in x, h = dx.
sph::FluidCloud layer(int rows, int step) {
  const double dx = 0.01;
  sph::FluidCloud c;
  c.dim = 2;
  c.h = c.dx = dx;
  for (int r = 0; r < rows; ++r)
    for (int i = -20; i <= 20; i += step) {
      c.x.push_back(i * dx);
      c.x.push_back((r + 0.5) * dx);
      c.vol.push_back(dx * dx);
    }
  return c;
}

}  // namespace

TEST(WaterGauge, ThinBoreIsWetOnlyBelowTheDefaultThreshold) {
  const sph::FreeSurface thin(layer(1, 2));
  const double x0[1] = {0.0};
  EXPECT_TRUE(std::isnan(thin.eta(x0))) << "0.5: " << thin.eta(x0);
  EXPECT_TRUE(std::isnan(thin.eta(x0, 0.5)));
  const double wet = thin.eta(x0, 0.25);
  ASSERT_TRUE(std::isfinite(wet));
  EXPECT_GT(wet, 0.005);  // above the layer's particles, below their kernel's reach
  EXPECT_LT(wet, 0.005 + 0.02);
}

TEST(WaterGauge, ThresholdOrdersTheLevelOnAThickLayer) {
  const sph::FreeSurface slab(layer(6, 1));
  const double x0[1] = {0.0};
  const double e50 = slab.eta(x0), e25 = slab.eta(x0, 0.25), e75 = slab.eta(x0, 0.75);
  EXPECT_NEAR(e50, 0.06, 0.1 * 0.01);  // top layer 0.055 + dx/2
  EXPECT_GT(e25, e50 + 0.1 * 0.01);
  EXPECT_LT(e75, e50 - 0.1 * 0.01);
}
