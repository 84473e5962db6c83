#include "obj_writer.hpp"

#include "mesh_import.hpp"
#include "mesh_test_shapes.hpp"
#include "params/input_error.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace sph::mesh;

TEST(ObjWriter, RoundTripsPartsThroughLoadMesh) {
  test::TempDir dir;
  TriMesh two = test::cube(1.0, "a");
  append(two, test::sphere(0.5, 16, 8));
  transform_mesh(two, 1.0, 0.0, Eigen::Vector3d::Zero());
  const std::string f = dir.file("out.obj");
  write_obj(two, f);
  EXPECT_FALSE(std::filesystem::exists(f + ".tmp" + std::to_string(::getpid())));
  const TriMesh m = load_mesh(test::at(f));
  ASSERT_EQ(m.part_names.size(), 2u);
  EXPECT_EQ(m.part_names[1], "sphere");
  EXPECT_EQ(m.triangles.size(), two.triangles.size());
  EXPECT_NEAR(surface_area(m, 1), surface_area(two, 1), 1e-6);
  EXPECT_THROW(write_obj(two, dir.file("no/such/dir/x.obj")), sph::InputError);
}

TEST(ObjWriter, OneGroupPerPartInOrder) {
  test::TempDir dir;
  TriMesh two = test::cube(1.0, "front_wall");
  append(two, test::cube(2.0, "roof"));
  const std::string f = dir.file("g.obj");
  write_obj(two, f);
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const auto g1 = text.find("g front_wall\n"), g2 = text.find("g roof\n");
  ASSERT_NE(g1, std::string::npos);
  ASSERT_NE(g2, std::string::npos);
  EXPECT_LT(g1, g2);
}
