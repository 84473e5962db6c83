#include "solid_fill.hpp"

#include "mesh_test_shapes.hpp"
#include "params/input_error.hpp"

#include <gtest/gtest.h>

using namespace sph::mesh;

TEST(SolidFill, CubeCellCentredLattice) {
  const auto pts = solid_fill(test::cube(), 0.1);
  EXPECT_EQ(pts.size(), 1000u);
  for (const auto& p : pts) EXPECT_TRUE((p.array() > 0).all() && (p.array() < 1).all());
  // Explicit origin on the faces: surface points are left out, 9^3 remain.
  EXPECT_EQ(solid_fill(test::cube(), 0.1, Eigen::Vector3d::Zero()).size(), 729u);
}

TEST(SolidFill, SphereVolume) {
  const TriMesh s = test::sphere(1.0, 64, 32);
  const double h = 0.05;
  const auto pts = solid_fill(s, h);
  EXPECT_NEAR(pts.size() * h * h * h / signed_volume(s), 1.0, 0.02);
  for (const auto& p : pts) EXPECT_LT(p.norm(), 1.0);
}

TEST(SolidFill, RefusesOpenMeshAndBadSpacing) {
  TriMesh open = test::cube();
  open.triangles.pop_back();
  open.tri_part.pop_back();
  EXPECT_THROW(solid_fill(open, 0.1), sph::InputError);
  EXPECT_THROW(solid_fill(test::cube(), 0.0), sph::InputError);
}
