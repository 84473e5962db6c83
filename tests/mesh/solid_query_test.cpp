#include "solid_query.hpp"

#include "mesh_import.hpp"
#include "mesh_test_shapes.hpp"
#include "params/input_error.hpp"

#include <gtest/gtest.h>

using namespace sph::mesh;

TEST(SolidQuery, CubeInsideAndDistance) {
  const SolidQuery q(test::cube());
  EXPECT_TRUE(q.inside({0.5, 0.5, 0.5}));
  EXPECT_TRUE(q.inside({0.01, 0.99, 0.5}));
  EXPECT_FALSE(q.inside({1.01, 0.5, 0.5}));
  EXPECT_FALSE(q.inside({-0.5, -0.5, -0.5}));
  EXPECT_NEAR(q.distance({0.5, 0.5, 0.5}), 0.5, 1e-12);
  EXPECT_NEAR(q.distance({0.5, 0.5, 1.3}), 0.3, 1e-12);
  EXPECT_NEAR(q.distance({2, 2, 0.5}), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(q.distance({0.2, 0.5, 0.5}), 0.2, 1e-12);
  EXPECT_TRUE(q.closest_point({0.5, 0.5, 1.3}).isApprox(Eigen::Vector3d(0.5, 0.5, 1.0)));
}

TEST(SolidQuery, LoadedSphereAndParts) {
  test::TempDir dir;
  TriMesh two = test::sphere(1.0, 64, 32);
  TriMesh c = test::cube(1.0, "box");
  transform_mesh(c, 1.0, 0.0, Eigen::Vector3d(1.0, -0.5, -0.5));  // touches the sphere
  append(two, c);
  const TriMesh m = load_mesh(test::at(test::write_as(two, test::Format::Obj, dir, "two")));
  const SolidQuery q(m);
  EXPECT_EQ(q.num_parts(), 2);
  EXPECT_TRUE(q.inside({0, 0, 0}));
  EXPECT_TRUE(q.inside({0.7, 0.0, 0.6}));
  EXPECT_FALSE(q.inside({0.7, 0.7, 0.7}));  // outside the sphere (r = 1.21), off the box
  EXPECT_TRUE(q.inside({1.5, 0.0, 0.0}));
  EXPECT_TRUE(q.inside_part({1.5, 0.0, 0.0}, find_part(m, "box")));
  EXPECT_FALSE(q.inside_part({1.5, 0.0, 0.0}, find_part(m, "sphere")));
  EXPECT_NEAR(q.distance({0, 0, 0}), 1.0, 0.005);  // the tessellation is inside the sphere
  EXPECT_NEAR(q.distance({0, 0, 3}), 2.0, 1e-6);
  EXPECT_NEAR(q.distance({2.5, 0, 0}), 0.5, 1e-6);
}

TEST(SolidQuery, RefusesOpenMesh) {
  TriMesh open = test::cube();
  open.triangles.pop_back();
  open.tri_part.pop_back();
  EXPECT_THROW(SolidQuery q(open), sph::InputError);
  TriMesh flagged = test::cube();
  flagged.closed = false;
  EXPECT_THROW(SolidQuery q(flagged), sph::InputError);
}
