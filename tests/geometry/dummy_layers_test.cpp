// The dummy-particle layout (geometry/dummy_layers.hpp, physics.boundary = "dummy" in sphgeom):
// layers at dx to the depth 2h, no site in the fluid at a convex corner
// (a ramp meeting a plain), the fluid at dx/2 from every surface, none behind one.
#include <gtest/gtest.h>

#include <cmath>

#include "case_builder.hpp"
#include "dummy_layers.hpp"
#include "params/case_schema.hpp"

namespace {

constexpr double h = 0.02;

// A 2D tank with a ramp from the bed up to a plain (a convex corner at its top), h/dx = hdx.
sph::CaseData<2> ramp_case(double hdx) {
  const std::string toml = R"([case]
name = "ramp"
dim = 2
[resolution]
h = 0.02
h_over_dx = )" + std::to_string(hdx) + R"(
[physics]
boundary = "dummy"
[time]
end = 0.1
[domain]
min = [-0.1, -0.1]
max = [2.1, 0.6]
[[wall]]
point = [0, 0]
normal = [0, 1]
tag = "bed"
[[wall]]
point = [0, 0]
normal = [1, 0]
tag = "left"
[[wall]]
type = "patch"
point = [1.0, 0]
edges = [[0.5, 0.25]]
normal = [-0.25, 0.5]
tag = "ramp"
solid_behind = true
[[wall]]
type = "patch"
point = [1.5, 0.25]
edges = [[0.6, 0]]
normal = [0, 1]
tag = "plain"
solid_behind = true
[[fluid]]
min = [0, 0]
max = [1.5, 0.2]
)";
  return sph::build_case<2>(sph::parse_case_text(toml, "ramp.toml", sph::case_schema()));
}

// Depth of p behind the ramp (z_ramp(x) - y over its outline), the plain, the bed, the left wall.
bool behind_some_surface(const sph::Vec<2>& p) {
  const bool ramp = p[0] >= 1.0 && p[0] <= 1.5 && p[1] < 0.5 * (p[0] - 1.0);
  const bool plain = p[0] >= 1.5 && p[0] <= 2.1 && p[1] < 0.25;
  return ramp || plain || p[1] < 0 || p[0] < 0;
}

}  // namespace

TEST(DummyLayers, LayerCountReachesTheFirstFluidRow) {
  EXPECT_EQ(sph::dummy_layer_count(0.01, 0.01), 2);    // h = dx: rows at dx/2 and 3dx/2
  EXPECT_EQ(sph::dummy_layer_count(0.013, 0.01), 3);   // h/dx 1.3: 2.5 dx < 2.6 dx
  EXPECT_EQ(sph::dummy_layer_count(0.02, 0.01), 4);    // h/dx 2
}

TEST(DummyLayers, NoSiteInTheFluidAndTheFluidAtHalfDx) {
  for (double hdx : {1.0, 1.3}) {
    const auto c = ramp_case(hdx);
    const double dx = h / hdx;
    std::size_t walls = 0;
    for (std::size_t i = 0; i < c.particles.size(); ++i) {
      const sph::Vec<2> p = c.particles.pos(i);
      if (c.particles.kind[i] == static_cast<std::uint8_t>(sph::Kind::Fluid)) {
        EXPECT_FALSE(behind_some_surface(p)) << "fluid behind a wall at " << p.transpose();
        EXPECT_GE(p[1], 0.5 * dx * (1 - 1e-6));  // dx/2 above the bed
        EXPECT_GE(p[0], 0.5 * dx * (1 - 1e-6));  // and off the left wall
        // off the ramp by dx/2 along its normal
        if (p[0] > 1.0 && p[0] < 1.5)
          EXPECT_GE((p - sph::Vec<2>(1.0, 0)).dot(sph::Vec<2>(-0.25, 0.5).normalized()), 0.5 * dx * (1 - 1e-6));
      } else {
        ++walls;
        EXPECT_TRUE(behind_some_surface(p)) << "a dummy site in the fluid at " << p.transpose();
      }
    }
    EXPECT_GT(walls, 0u);
    EXPECT_TRUE(c.walls.empty());  // every wall as particles
  }
}

TEST(DummyLayers, BoxLayersAreCellCentredAndOnlyNearTheSurface) {
  const auto pts = sph::box_layers<2>(sph::Vec<2>(0, 0), sph::Vec<2>(0.3, 0.4), 0.01, 0.02);
  for (const auto& p : pts) {
    const double inner = std::min({p[0], 0.3 - p[0], p[1], 0.4 - p[1]});
    EXPECT_GT(inner, 0.0);
    EXPECT_LE(inner, 0.02 + 1e-12);
    EXPECT_NEAR(std::fmod(p[0] + 1e-9, 0.01), 0.005, 1e-6);  // at dx/2 + k dx
  }
  // two rings of 30 x 40 sites: all but the (30 - 4) x (40 - 4) inner ones
  EXPECT_EQ(pts.size(), 30u * 40u - 26u * 36u);
}
