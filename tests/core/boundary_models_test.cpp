// The boundary-model family (boundary/boundary_model.hpp): both members of eq. (6) push a fluid
// particle away from the wall with the force whose potential they report, put the reaction of
// eq. (8) on the wall's group, and state the leapfrog limit of their stiffness.
#include <gtest/gtest.h>

#include "boundary/repulsive_particles.hpp"
#include "boundary/repulsive_walls.hpp"
#include "solver/stability_limit.hpp"

namespace {

const sph::RepulsiveForce kRep{10.0, 0.01};

// A fluid particle of mass m at height z above the plane z = 0 of each model: a wall, or one
// boundary particle at the origin (tag 1).
template <class Model>
sph::Vec<3> accel(const Model& b, double z, std::vector<sph::Vec<3>>& groups, double m = 2.0) {
  sph::Vec<3> a = sph::Vec<3>::Zero();
  b.accelerate(sph::Vec<3>(0, 0, z), m, a, groups.data());
  return a;
}

}  // namespace

TEST(BoundaryModels, WallForceIsMinusTheGradientOfItsPotential) {
  std::vector<sph::AnalyticWall<3>> walls(1);
  walls[0].normal = sph::Vec<3>::UnitZ();
  walls[0].tag = 1;
  const sph::RepulsiveWalls<3> model(walls, kRep);
  std::vector<sph::Vec<3>> groups(2, sph::Vec<3>::Zero());
  for (double z : {0.3e-2, 0.5e-2, 0.8e-2}) {
    const double e = 1e-7;
    const double dphi = (model.potential(sph::Vec<3>(0, 0, z + e)) - model.potential(sph::Vec<3>(0, 0, z - e))) / (2 * e);
    const sph::Vec<3> a = accel(model, z, groups);
    EXPECT_NEAR(a[2], -dphi, 1e-5 * std::abs(dphi)) << z;
    EXPECT_GT(a[2], 0.0);
  }
  EXPECT_EQ(accel(model, 0.011, groups)[2], 0.0);  // beyond r0
  groups.assign(2, sph::Vec<3>::Zero());
  const sph::Vec<3> a = accel(model, 0.5e-2, groups, 2.0);
  EXPECT_DOUBLE_EQ(groups[1][2], -2.0 * a[2]);  // eq. (8): the reaction on the wall's group
  EXPECT_EQ(groups[0][2], 0.0);
  walls[0].active = false;  // a gate, opened
  EXPECT_EQ(accel(model, 0.5e-2, groups)[2], 0.0);
}

TEST(BoundaryModels, ParticleForceIsMinusTheGradientOfItsPotential) {
  sph::Particles<3> P;
  P.push(sph::Vec<3>(0, 0, 0.5), sph::Vec<3>::Zero(), 1.0, 1000.0, sph::Kind::Fluid, -1);  // not gridded
  P.push(sph::Vec<3>::Zero(), sph::Vec<3>::Zero(), 1.0, 1000.0, sph::Kind::Boundary, 1);
  sph::RepulsiveParticles<3> model(kRep);
  model.grid_fixed(P, 1, 2);
  model.grid_bodies(P, 2, 2);
  std::vector<sph::Vec<3>> groups(2, sph::Vec<3>::Zero());
  for (double z : {0.3e-2, 0.5e-2, 0.8e-2}) {
    const double e = 1e-7;
    const double dphi = (model.potential(sph::Vec<3>(0, 0, z + e)) - model.potential(sph::Vec<3>(0, 0, z - e))) / (2 * e);
    EXPECT_NEAR(accel(model, z, groups)[2], -dphi, 1e-5 * std::abs(dphi)) << z;
  }
  groups.assign(2, sph::Vec<3>::Zero());
  const sph::Vec<3> a = accel(model, 0.5e-2, groups, 3.0);
  EXPECT_DOUBLE_EQ(groups[1][2], -3.0 * a[2]);
}

TEST(BoundaryModels, StableStepOfTheRepulsiveStiffness) {
  // about r0 the force is a spring -df/dr = 2 D / r0^2: check it by a difference, then the limit
  const double e = 1e-8, r0 = kRep.r0;
  const double k = -(kRep.magnitude(r0 - e) - kRep.magnitude(r0 - 3 * e)) / (2 * e);
  EXPECT_NEAR(k, 2 * kRep.D_rep / (r0 * r0), 1e-3 * k);
  std::vector<sph::AnalyticWall<3>> walls;
  EXPECT_DOUBLE_EQ(sph::RepulsiveWalls<3>(walls, kRep).stable_dt(), 2.0 / std::sqrt(2 * kRep.D_rep / (r0 * r0)));
  EXPECT_DOUBLE_EQ(sph::RepulsiveParticles<3>(kRep).stable_dt(), sph::RepulsiveWalls<3>(walls, kRep).stable_dt());
  const auto all = sph::boundary_models();
  ASSERT_EQ(all.size(), 3u);
  EXPECT_TRUE(all[0].layout.particles);
  EXPECT_FALSE(all[1].layout.particles);
  // the dummy particles: at the fluid's spacing, the fluid at dx/2 from the wall
  EXPECT_TRUE(all[2].layout.particles);
  EXPECT_DOUBLE_EQ(all[2].layout.spacing, 1.0);
  EXPECT_DOUBLE_EQ(all[2].layout.fluid_gap, 0.5);
}

TEST(BoundaryModels, FixedStepAboveTheWallLimitIsWarned) {
  sph::SolverParams<2> p;
  p.h = 1.0;  // an acoustic limit far above the step: only the wall's can speak
  p.c = 1.0;
  p.D_rep = kRep.D_rep;
  p.r0 = kRep.r0;
  const double wall = sph::repulsive_stable_dt(kRep);
  p.dt_fixed = 0.9 * wall;
  EXPECT_FALSE(sph::time_step_warning(p).has_value());
  p.dt_fixed = 1.5 * wall;
  const auto w = sph::time_step_warning(p);
  ASSERT_TRUE(w.has_value());
  EXPECT_NE(w->find("repulsive boundary force of eq. (6)"), std::string::npos) << *w;
}
