#include "mesh_topology.hpp"

#include "mesh_test_shapes.hpp"

#include <gtest/gtest.h>

using namespace sph::mesh;

TEST(MeshTopology, ClosedCube) {
  const EdgeReport r = check_edges(test::cube());
  EXPECT_EQ(r.edges, 18);
  EXPECT_TRUE(r.closed());
  EXPECT_EQ(r.misoriented_edges, 0);
}

TEST(MeshTopology, OpenAndNonManifold) {
  TriMesh open = test::cube();
  open.triangles.pop_back();
  open.tri_part.pop_back();
  EdgeReport r = check_edges(open);
  EXPECT_EQ(r.boundary_edges, 3);
  EXPECT_FALSE(r.closed());

  TriMesh fin = test::cube();  // a fin on edge 0-1: three triangles use it
  fin.vertices.emplace_back(0.5, -1.0, -1.0);
  fin.triangles.push_back({0, 1, 8});
  fin.tri_part.push_back(0);
  r = check_edges(fin);
  EXPECT_EQ(r.nonmanifold_edges, 1);
  EXPECT_TRUE(r.nonmanifold_a.isApprox(Eigen::Vector3d(0, 0, 0)) || r.nonmanifold_a.norm() < 1e-15);
}

TEST(MeshTopology, OrientsInvertedAndMixedWinding) {
  TriMesh c = test::cube();
  for (auto& t : c.triangles) std::swap(t[1], t[2]);
  std::swap(c.triangles[3][1], c.triangles[3][2]);  // one triangle now disagrees with the rest
  EXPECT_GT(check_edges(c).misoriented_edges, 0);
  const OrientResult o = orient_outward(c);
  EXPECT_TRUE(o.orientable);
  EXPECT_EQ(check_edges(c).misoriented_edges, 0);
  EXPECT_NEAR(signed_volume(c), 1.0, 1e-12);
}

TEST(MeshTopology, CavityStaysInward) {
  TriMesh shell = test::cube(3.0, "shell");
  TriMesh inner = test::cube(1.0, "shell");
  transform_mesh(inner, 1.0, 0.0, Eigen::Vector3d(1, 1, 1));
  append(shell, inner);
  orient_outward(shell);
  EXPECT_NEAR(signed_volume(shell), 27.0 - 1.0, 1e-12);
}
