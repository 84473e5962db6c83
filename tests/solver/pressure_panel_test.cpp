// The force of the pressure on a panel (monitor/pressure_panel.hpp): on the bed of a still 2D tank
// (hydrostatic initial density) the water's pressure rho g d over the panel's length, for both
// boundary models; in 3D, a panel across a symmetry plane reads in the half case what the whole
// case gives.
#include <gtest/gtest.h>

#include <cmath>

#include "../validation/case_runner.hpp"
#include "kernel/cubic_spline.hpp"
#include "monitor/pressure_panel.hpp"
#include "symmetry/ghost_copies.hpp"

namespace {

std::string tank2d(const std::string& boundary) {
  return R"([case]
name = "still"
dim = 2
[resolution]
h = 0.01
[physics]
boundary = ")" + boundary + R"("
initial_density = "hydrostatic"
[time]
end = 0.1
[domain]
min = [-0.05, -0.05]
max = [0.45, 0.3]
[[fluid]]
min = [0, 0]
max = [0.4, 0.2]
)" + sph::test::tank_walls_2d(0.4);
}

}  // namespace

TEST(PressurePanel, BedOfAStillTankCarriesTheWater) {
  for (const std::string model : {"repulsive", "dummy"}) {
    sph::test::CaseRun<2> c(tank2d(model));
    const auto& s = *c.sim;
    sph::Panel<2> bed;
    bed.corner = sph::Vec<2>(0.1, 0.0);
    bed.edges[0] = sph::Vec<2>(0.2, 0.0);
    bed.normal = sph::Vec<2>(0.0, 1.0);
    bed.samples = 20;
    const sph::CubicSpline<2> W(s.prm.h);
    const auto f = sph::panel_force<2>(s.P, W, s.prm.h, s.prm.g, bed, model == "dummy");
    const double expect = 1000.0 * 9.8 * 0.2 * 0.2;  // rho g d times the length, downward on the bed
    EXPECT_NEAR(f.force[1], -expect, 0.03 * expect) << model;
    EXPECT_NEAR(f.force[0], 0.0, 1e-3 * expect) << model;
    EXPECT_DOUBLE_EQ(f.wet, 1.0) << model;
    // a panel in the air is dry and carries nothing
    bed.corner = sph::Vec<2>(0.1, 0.28);
    const auto dry = sph::panel_force<2>(s.P, W, s.prm.h, s.prm.g, bed, model == "dummy");
    EXPECT_EQ(dry.wet, 0.0) << model;
    EXPECT_EQ(dry.force.norm(), 0.0) << model;
  }
}

TEST(PressurePanel, AcrossASymmetryPlaneTheWholePanel) {
  auto tank3d = [](bool half) {
    std::string t = R"([case]
name = "sym"
dim = 3
[resolution]
h = 0.02
[physics]
initial_density = "hydrostatic"
[time]
end = 0.1
[domain]
min = [-0.1, -0.1, -0.1]
max = [0.5, 0.5, 0.4]
)";
    if (half) t += "symmetry_axis = \"y\"\nsymmetry_at = 0.2\n";
    return t + R"([[fluid]]
min = [0, 0, 0]
max = [0.4, 0.4, 0.16]
[[wall]]
point = [0, 0, 0]
normal = [0, 0, 1]
tag = "bed"
[[wall]]
point = [0.4, 0, 0]
normal = [-1, 0, 0]
tag = "end"
)";
  };
  sph::test::CaseRun<3> full(tank3d(false)), half(tank3d(true));
  sph::Panel<3> end;  // on the end wall x = 0.4, y 0.12 - 0.36 (across the plane, off-centre), z 0.02 - 0.12
  end.corner = sph::Vec<3>(0.4, 0.12, 0.02);
  end.edges = {sph::Vec<3>(0, 0.24, 0), sph::Vec<3>(0, 0, 0.1)};
  end.normal = sph::Vec<3>(-1, 0, 0);
  end.samples = 12;
  const sph::CubicSpline<3> W(0.02);
  const auto a = sph::panel_force<3>(full.sim->P, W, 0.02, 9.8, end, false);
  const auto ghosts = sph::with_ghosts<3>(half.sim->P, half.sim->prm.mirror, 0.08);
  const auto b = sph::panel_force<3>(ghosts, W, 0.02, 9.8, end, false, half.sim->prm.mirror);
  // the water pushes the end wall outward, +x: rho g (d - z) over the panel, d = 0.16
  const double expect = 1000.0 * 9.8 * 0.24 * (0.16 * 0.1 - 0.5 * (0.12 * 0.12 - 0.02 * 0.02));
  EXPECT_NEAR(a.force[0], expect, 0.05 * expect);
  EXPECT_NEAR(b.force[0], a.force[0], 1e-9 * a.force[0]);
  EXPECT_NEAR(b.wet, a.wet, 1e-12);
}
