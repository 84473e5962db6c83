// Openings too narrow for the fluid (geometry/opening_check.hpp): the traditional house's doors
// are 0.04 m wide and its windows 0.04 x 0.03 m, so with the fluid kept a little over 0.02 m
// from every surface (r0 = dx at h = 0.021) its inside stays dry, and the check finds the room
// and an opening about 0.04 m wide; at 0.016 m (the door's half-width less the grid's step) it
// finds none; the modified design (0.05 m doors, 0.11 m end openings) is open at 0.021 m.
#include <gtest/gtest.h>

#include "mesh_solid_provider.hpp"
#include "opening_check.hpp"

namespace {

std::unique_ptr<sph::SolidProvider> house(const std::string& design) {
  sph::MeshRequest req;
  req.file = std::string(SPH_SOURCE_DIR) + "/meshes/house_" + design + ".obj";
  req.where = "test";
  req.spacing = 0.01;
  return sph::mesh::load_mesh_solid(req);
}

}  // namespace

TEST(OpeningCheck, TraditionalHouseClosedAtItsDoorsHalfWidth) {
  const auto s = house("traditional");
  const auto closed = sph::closed_regions(*s, 0.021, std::pow(0.06, 3));
  ASSERT_EQ(closed.size(), 1u);
  const auto& r = closed[0];
  // the room: inside the walls (x 0.03-0.33, y -0.1-0.1, z above the floor)
  EXPECT_GT(r.inside[0], 0.03);
  EXPECT_LT(r.inside[0], 0.33);
  EXPECT_GT(r.volume, 1e-3);   // the room is 0.28 x 0.18 x 0.095 m: 4.8e-3 m^3 (less the 0.02 m margin)
  EXPECT_NEAR(2 * r.half_width, 0.04, 0.006);  // the door's width, to the grid's step
  EXPECT_TRUE(sph::closed_regions(*s, 0.016, std::pow(0.048, 3)).empty());
}

TEST(OpeningCheck, ModifiedHouseOpenThere) {
  EXPECT_TRUE(sph::closed_regions(*house("modified"), 0.021, std::pow(0.063, 3)).empty());
}
