// Lattice jitter (geometry/lattice_jitter.hpp, resolution.jitter and resolution.seed): offsets
// uniform within the amplitude and fixed by the seed; in a built case every fluid particle within
// the amplitude of its lattice site, the particle count unchanged, none within r0 of a wall or
// out of its fluid box, and overlapping fluid boxes still give one particle per site.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../validation/case_runner.hpp"  // tank_walls_2d
#include "case_builder.hpp"
#include "lattice_jitter.hpp"
#include "params/case_schema.hpp"

TEST(LatticeJitter, OffsetsUniformWithinTheAmplitude) {
  sph::LatticeJitter<3> j(0.002, 7);
  const int n = 30000;
  double sum = 0, sum2 = 0, lo = 1, hi = -1;
  for (int k = 0; k < n; ++k) {
    const auto o = j.next();
    for (int d = 0; d < 3; ++d) {
      sum += o[d];
      sum2 += o[d] * o[d];
      lo = std::min(lo, o[d]);
      hi = std::max(hi, o[d]);
    }
  }
  const double m = 3.0 * n;
  EXPECT_GE(lo, -0.002);
  EXPECT_LT(hi, 0.002);
  EXPECT_LT(lo, -0.00199);  // the whole range is used
  EXPECT_GT(hi, 0.00199);
  EXPECT_NEAR(sum / m, 0.0, 4 * 0.002 / std::sqrt(3 * m));
  EXPECT_NEAR(sum2 / m, 0.002 * 0.002 / 3, 0.02 * 0.002 * 0.002 / 3);  // variance of U(-a, a): a^2 / 3
}

TEST(LatticeJitter, TheSeedFixesTheOffsets) {
  sph::LatticeJitter<2> a(1.0, 3), b(1.0, 3), c(1.0, 4);
  bool differ = false;
  for (int k = 0; k < 100; ++k) {
    const auto oa = a.next(), ob = b.next(), oc = c.next();
    EXPECT_EQ(oa, ob);
    differ = differ || oa != oc;
  }
  EXPECT_TRUE(differ);
}

namespace {

// A 2D tank with two overlapping fluid boxes.
sph::CaseData<2> tank(double jitter, int seed) {
  const std::string toml = R"(
[case]
dim = 2
[resolution]
h = 0.01
jitter = )" + std::to_string(jitter) + "\nseed = " + std::to_string(seed) + R"(
[time]
end = 0.1
[domain]
min = [-0.1, -0.1]
max = [0.5, 0.5]
[[fluid]]
min = [0, 0]
max = [0.25, 0.2]
[[fluid]]
min = [0.15, 0]
max = [0.4, 0.15]
)" + sph::test::tank_walls_2d(0.4);
  return sph::build_case<2>(sph::parse_case_text(toml, "jitter.toml", sph::case_schema()));
}

}  // namespace

TEST(LatticeJitter, CaseParticlesStayNearTheirSitesClearOfTheWalls) {
  const auto base = tank(0.0, 1), jit = tank(0.1, 1), other = tank(0.1, 2);
  const auto& P0 = base.particles;
  const auto& P = jit.particles;
  ASSERT_EQ(P.size(), P0.size());  // one particle per site, also where the boxes overlap
  ASSERT_EQ(other.particles.size(), P0.size());
  const double dx = 0.01, r0 = jit.r0;
  std::size_t moved = 0, differ = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    for (int d = 0; d < 2; ++d) EXPECT_LE(std::abs(P.x[d][i] - P0.x[d][i]), 0.1 * dx + 1e-15);
    moved += P.pos(i) != P0.pos(i);
    differ += P.pos(i) != other.particles.pos(i);
    EXPECT_GE(P.x[1][i], r0 * (1 - 1e-6));  // clear of the bed and the end walls
    EXPECT_GE(P.x[0][i], r0 * (1 - 1e-6));
    EXPECT_LE(P.x[0][i], 0.4 - r0 * (1 - 1e-6));
    EXPECT_LE(P.x[1][i], 0.2 + 1e-12);  // inside the boxes
    if (P.x[0][i] > 0.25 + 1e-12) {
      EXPECT_LE(P.x[1][i], 0.15 + 1e-12);
    }
  }
  // the sites at r0 from a wall or on a box face move only where the offset points inwards
  EXPECT_GT(moved, P.size() * 8 / 10);
  EXPECT_GT(differ, P.size() * 8 / 10);
}
