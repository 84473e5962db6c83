// sphgeom's half of a symmetric case (geometry/symmetry_cut.hpp): half the fluid mass, the rows on
// the plane at half mass, a body across the plane with the mass of its kept part and fixed along
// the normal, the lattice shifted so that the plane lies on a row or midway; points beyond the
// plane and a vertical plane refused with the key and the allowed values.
#include <gtest/gtest.h>

#include <cmath>

#include "case_builder.hpp"
#include "params/case_schema.hpp"
#include "params/input_error.hpp"
#include "symmetry_cut.hpp"

namespace {

std::string tank(const std::string& extra, double h = 0.02) {
  return R"([case]
name = "sym"
dim = 3
[resolution]
h = )" + std::to_string(h) + R"(
[time]
end = 1
[domain]
min = [-0.1, -0.1, -0.1]
max = [0.9, 0.5, 0.8]
)" + extra + R"(
[[fluid]]
min = [0, 0, 0]
max = [0.6, 0.4, 0.16]
[[wall]]
point = [0, 0, 0]
normal = [0, 0, 1]
tag = "bed"
[[body]]
tag = "block"
min = [0.65, 0.0, 0.3]
max = [0.8, 0.4, 0.5]
mass = 12.0
motion = "translation"
)";
}

sph::CaseData<3> build(const std::string& toml) {
  return sph::build_case<3>(sph::parse_case_text(toml, "test.toml", sph::case_schema()));
}

double fluid_mass(const sph::Particles<3>& P) {
  double m = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == static_cast<std::uint8_t>(sph::Kind::Fluid)) m += P.m[i];
  return m;
}

}  // namespace

TEST(SymmetryCut, HalvesTheFluidAndTheBody) {
  const auto full = build(tank(""));
  const auto half = build(tank("symmetry_axis = \"y\"\nsymmetry_at = 0.2"));
  EXPECT_NEAR(fluid_mass(half.particles), 0.5 * fluid_mass(full.particles), 1e-9 * fluid_mass(full.particles));
  std::size_t on_plane = 0;
  for (std::size_t i = 0; i < half.particles.size(); ++i) {
    EXPECT_LE(half.particles.x[1][i], 0.2);
    if (half.particles.x[1][i] == 0.2 && half.particles.kind[i] == 0) {
      ++on_plane;
      EXPECT_DOUBLE_EQ(half.particles.m[i], 0.5 * full.particles.m[0]);
    }
  }
  EXPECT_GT(on_plane, 100u);  // the row y = 0.2 (10 dx from the wall y = 0)
  ASSERT_EQ(half.bodies.size(), 1u);
  EXPECT_DOUBLE_EQ(half.bodies[0].mass, 6.0);
  EXPECT_FALSE(half.bodies[0].free[1]);
  EXPECT_TRUE(half.bodies[0].free[0] && half.bodies[0].free[2]);
}

TEST(SymmetryCut, ShiftsTheLatticeOntoThePlane) {
  // h = 0.015: 0.2 / 0.0075 is not whole; the rows are shifted so that the plane lies on one or
  // midway, and every fluid particle's mirror image is on the same lattice
  const auto half = build(tank("symmetry_axis = \"y\"\nsymmetry_at = 0.2", 0.015));
  const double dx = half.dx;
  for (std::size_t i = 0; i < half.particles.size(); ++i) {
    if (half.particles.kind[i] != 0) continue;
    const double k = (0.2 - half.particles.x[1][i]) / (0.5 * dx);
    EXPECT_NEAR(k, std::round(k), 1e-6) << "y = " << half.particles.x[1][i];
  }
  EXPECT_NEAR(sph::lattice_shift(0.0, 0.2, 0.015), 0.2 - 0.0075 * 26, 1e-12);  // toward the plane
  EXPECT_DOUBLE_EQ(sph::lattice_shift(0.0, 0.2, 0.02), 0.0);
}

TEST(SymmetryCut, RefusesPointsBeyondAndAVerticalPlane) {
  try {
    build(tank("symmetry_axis = \"y\"\nsymmetry_at = 0.2\n[[monitor]]\nname = \"g\"\ntype = \"gauge\"\npoint = [0.3, 0.3, 0.1]"));
    FAIL() << "a gauge beyond the plane was accepted";
  } catch (const sph::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("test.toml"), std::string::npos) << m;
    EXPECT_NE(m.find("point"), std::string::npos) << m;
    EXPECT_NE(m.find("y <= 0.2"), std::string::npos) << m;
    EXPECT_NE(m.find("y = 0.1"), std::string::npos) << m;  // its mirror image
  }
  const std::string toml2d = R"([case]
name = "sym"
dim = 2
[resolution]
h = 0.02
[time]
end = 1
[domain]
min = [-0.1, -0.1]
max = [0.9, 0.5]
symmetry_axis = "y"
[[fluid]]
min = [0, 0]
max = [0.6, 0.16]
)";
  try {
    sph::build_case<2>(sph::parse_case_text(toml2d, "test.toml", sph::case_schema()));
    FAIL() << "a horizontal symmetry plane in 2D was accepted";
  } catch (const sph::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("symmetry_axis"), std::string::npos) << m;
    EXPECT_NE(m.find("\"x\""), std::string::npos) << m;
  }
}
