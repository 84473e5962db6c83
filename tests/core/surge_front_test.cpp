// Front curves against measured points (analysis/surge_front.hpp): interpolation, the
// deviations, and the fitted time origin of the measurements.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/surge_front.hpp"

namespace {
sph::FrontCurve curve(double shift) {  // Z = 1 + 0.4 T^2, delayed by shift, sampled finely
  sph::FrontCurve c;
  for (int k = 0; k <= 4000; ++k) {
    const double T = k * 1e-3, t = std::max(T - shift, 0.0);
    c.emplace_back(T, 1.0 + 0.4 * t * t);
  }
  return c;
}
}  // namespace

TEST(SurgeFront, InterpolatesAndIsNanOutside) {
  const sph::FrontCurve c{{0.0, 1.0}, {1.0, 2.0}, {2.0, 2.5}};
  EXPECT_DOUBLE_EQ(sph::front_at(c, 0.5), 1.5);
  EXPECT_DOUBLE_EQ(sph::front_at(c, 1.5), 2.25);
  EXPECT_DOUBLE_EQ(sph::front_at(c, 0.0), 1.0);
  EXPECT_TRUE(std::isnan(sph::front_at(c, 2.1)));
  EXPECT_TRUE(std::isnan(sph::front_at(c, -0.1)));
}

TEST(SurgeFront, DeviationsAndFittedTimeOrigin) {
  const auto sim = curve(0.0);
  // measurements of the same front released 0.2 later
  const auto late = curve(0.2);
  sph::FrontCurve ref;
  for (double T : {0.8, 1.2, 2.0, 2.5, 3.3}) ref.emplace_back(T, sph::front_at(late, T));
  const auto strict = sph::compare_front(sim, ref, 0.5, 3.0);
  EXPECT_EQ(strict.points, 4);  // 3.3 is beyond T_hi
  const double z = 1.0 + 0.4 * 1.2 * 1.2, zr = 1.0 + 0.4 * 1.0 * 1.0;
  EXPECT_GE(strict.worst, (z - zr) / zr - 1e-6);
  const auto fit = sph::fit_front_time_origin(sim, ref, 0.5, 3.0, 0.3);
  EXPECT_NEAR(fit.t0, 0.2, 1e-9);
  EXPECT_LT(fit.worst, 1e-5);
  // a point the curve does not reach: no comparison
  EXPECT_EQ(sph::compare_front(sim, {{4.5, 3.0}}, 0.5, 5.0).points, 0);
}
