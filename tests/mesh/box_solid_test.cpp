#include "box_solid.hpp"

#include "mesh_topology.hpp"

#include <gtest/gtest.h>

using namespace sph::mesh;

TEST(BoxSolid, WallWithWindowAndDoorIsClosed) {
  const Box wall{{0, 0, 0}, {1.0, 0.1, 0.5}};
  const Box window{{0.2, 0, 0.2}, {0.4, 0.1, 0.3}};
  const Box door{{0.6, 0, 0}, {0.8, 0.1, 0.4}};
  const TriMesh m = box_solid({wall}, {window, door}, "wall");
  const EdgeReport r = check_edges(m);
  EXPECT_TRUE(r.closed());
  EXPECT_EQ(r.misoriented_edges, 0);
  const double vol = 0.05 - 0.1 * 0.2 * 0.1 - 0.1 * 0.2 * 0.4;
  EXPECT_NEAR(signed_volume(m), vol, 1e-12);
  // Outer area: two faces with holes, the rim, and the hole reveals.
  const double face = 0.5 - 0.02 - 0.08;
  const double rim = 2 * (1.0 + 0.5) * 0.1 - 0.2 * 0.1;  // the door removes part of the bottom
  const double reveals = (2 * 0.2 + 2 * 0.1) * 0.1 + (2 * 0.4 + 0.2) * 0.1;
  EXPECT_NEAR(surface_area(m), 2 * face + rim + reveals, 1e-12);
}

TEST(BoxSolid, UnionOfTouchingBoxesHasNoInnerFaces) {
  const TriMesh m = box_solid({{{0, 0, 0}, {1, 1, 1}}, {{1, 0, 0}, {2, 1, 1}}}, {}, "bar");
  EXPECT_TRUE(check_edges(m).closed());
  EXPECT_NEAR(surface_area(m), 10.0, 1e-12);
  EXPECT_NEAR(signed_volume(m), 2.0, 1e-12);
}
