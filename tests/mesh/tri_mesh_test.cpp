#include "tri_mesh.hpp"

#include "mesh_test_shapes.hpp"

#include <gtest/gtest.h>

using namespace sph::mesh;

TEST(TriMesh, CubeAreaVolumeBounds) {
  const TriMesh c = test::cube(2.0);
  EXPECT_NEAR(surface_area(c), 24.0, 1e-12);
  EXPECT_NEAR(signed_volume(c), 8.0, 1e-12);
  Eigen::Vector3d lo, hi;
  bounding_box(c, lo, hi);
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3d::Zero()) || lo.norm() < 1e-15);
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(2, 2, 2)));
  EXPECT_EQ(find_part(c, "cube"), 0);
  EXPECT_EQ(find_part(c, "nope"), -1);
}

TEST(TriMesh, AppendMergesPartNames) {
  TriMesh a = test::cube(1.0, "x");
  TriMesh b = test::cube(1.0, "y");
  append(a, b);
  append(a, test::cube(1.0, "x"));
  ASSERT_EQ(a.part_names.size(), 2u);
  EXPECT_EQ(a.triangles.size(), 36u);
  EXPECT_NEAR(signed_volume(a, 0), 2.0, 1e-12);  // two unit cubes in part x
  EXPECT_NEAR(signed_volume(a, 1), 1.0, 1e-12);
}

TEST(TriMesh, TransformScaleThenRotateThenTranslate) {
  TriMesh c = test::cube();
  transform_mesh(c, 2.0, 90.0, Eigen::Vector3d(10, 0, 0));
  // Vertex (1,0,0) -> scaled (2,0,0) -> rotated (0,2,0) -> translated (10,2,0).
  EXPECT_TRUE(c.vertices[1].isApprox(Eigen::Vector3d(10, 2, 0), 1e-12));
  EXPECT_NEAR(signed_volume(c), 8.0, 1e-12);
}
