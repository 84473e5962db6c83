// A rigid body with analytic faces ([[body]] representation = "analytic"): no particles, its
// four faces patches that move with it, eq. (6) from the distance to them. The block falls into
// the water as the block of boundary particles does.
#include <gtest/gtest.h>

#include <cmath>

#include "../validation/case_runner.hpp"
#include "params/input_error.hpp"

namespace {

std::unique_ptr<sph::test::CaseRun<2>> falling_block(const std::string& representation) {
  const std::string toml = R"([case]
name = "block"
dim = 2
[resolution]
h = 0.02
[time]
end = 0.4
[damping]
min_time = 0.05
max_time = 0.1
[domain]
min = [-0.1, -0.1]
max = [1.2, 0.8]
[[fluid]]
min = [0, 0]
max = [1.0, 0.2]
[[body]]
tag = "block"
min = [0.0, 0.2]
max = [0.2, 0.4]
mass = 20.0
width = 0.4
motion = "vertical"
representation = ")" + representation + R"("
)";
  return std::make_unique<sph::test::CaseRun<2>>(toml + sph::test::tank_walls_2d(1.0));
}

}  // namespace

TEST(AnalyticBody, FallsLikeTheBlockOfParticles) {
  auto part = falling_block("particles"), ana = falling_block("analytic");
  EXPECT_GT(part->sim->P.size(), part->sim->fluid_count());
  EXPECT_EQ(ana->sim->P.size(), ana->sim->fluid_count());  // no boundary particle at all
  ASSERT_EQ(ana->sim->walls.size(), 3u + 4u);               // the tank's three planes, the block's four faces
  double lowest_p = 1e9, lowest_a = 1e9;
  sph::RunHooks<2> hp, ha;
  hp.on_step = [&](const auto& s) { lowest_p = std::min(lowest_p, s.bodies[0].pos[1]); };
  ha.on_step = [&](const auto& s) { lowest_a = std::min(lowest_a, s.bodies[0].pos[1]); };
  ASSERT_TRUE(sph::run_case(*part->sim, part->opt, hp).ok);
  ASSERT_TRUE(sph::run_case(*ana->sim, ana->opt, ha).ok);
  // the faces went with the block: the bottom face (normal -y) at its reference point's height
  const auto& s = *ana->sim;
  for (const auto& w : s.walls)
    if (w.tag == s.bodies[0].tag && w.normal[1] < -0.5) {
      EXPECT_DOUBLE_EQ(w.point[1], s.bodies[0].pos[1]);
    }
  // it penetrated the water and the water held it: the same depth within a fifth of the fall
  const double fall_p = 0.2 - lowest_p, fall_a = 0.2 - lowest_a;
  EXPECT_GT(fall_p, 0.05);
  EXPECT_GT(fall_a, 0.05);
  EXPECT_NEAR(fall_a, fall_p, 0.2 * fall_p);
  EXPECT_GT(s.bodies[0].force[1], 0.0);  // the fluid pushes it up
}

TEST(AnalyticBody, RefusedWithDummyWalls) {
  const std::string toml = R"([case]
name = "block"
dim = 2
[resolution]
h = 0.02
[physics]
boundary = "dummy"
[time]
end = 0.1
[domain]
min = [-0.1, -0.1]
max = [1.2, 0.8]
[[fluid]]
min = [0, 0]
max = [1.0, 0.2]
[[body]]
tag = "block"
min = [0.0, 0.2]
max = [0.2, 0.4]
representation = "analytic"
)";
  try {
    sph::test::CaseRun<2> c(toml + sph::test::tank_walls_2d(1.0));
    FAIL() << "accepted";
  } catch (const sph::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("representation"), std::string::npos) << e.what();
  }
}
