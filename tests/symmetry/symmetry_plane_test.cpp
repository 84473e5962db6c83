// A mirror-symmetry plane (symmetry/): the kept half of a symmetric scene with its ghosts has the
// rates of the whole scene (fluid rows on the plane at half mass, or midway), for both boundary
// models, and a part across the plane the load of the whole part (with its mirror image); a few
// steps later the two runs still agree; with either time scheme.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

#include "../validation/case_runner.hpp"

namespace {

constexpr double kAt = 0.2;  // the plane y = 0.2

// A 3D tank of water with a column across the plane; fluid_y0 = 0 puts a fluid row on the plane
// (h = dx = 0.02), 0.01 puts the plane between two rows.
std::string tank(bool half, const std::string& boundary, double fluid_y0, const std::string& scheme) {
  std::string t = R"([case]
name = "sym"
dim = 3
[resolution]
h = 0.02
[physics]
boundary = ")" + boundary + R"("
initial_density = "hydrostatic"
[damping]
enabled = false
[time]
end = 0.01
scheme = ")" + scheme + R"("
[domain]
min = [-0.1, -0.1, -0.1]
max = [0.7, 0.5, 0.5]
)";
  if (half) t += "symmetry_axis = \"y\"\nsymmetry_at = 0.2\n";
  t += "[[fluid]]\nmin = [0, " + std::to_string(fluid_y0) + ", 0]\nmax = [0.6, 0.4, 0.16]\n";
  for (const char* w : {"[0, 0, 0]\nnormal = [0, 0, 1]\ntag = \"bed\"", "[0, 0, 0]\nnormal = [1, 0, 0]\ntag = \"left\"",
                        "[0.6, 0, 0]\nnormal = [-1, 0, 0]\ntag = \"right\"",
                        "[0, 0, 0]\nnormal = [0, 1, 0]\ntag = \"south\"",
                        "[0, 0.4, 0]\nnormal = [0, -1, 0]\ntag = \"north\""})
    t += std::string("[[wall]]\npoint = ") + w + "\n";
  t += "[[box]]\nmin = [0.3, 0.12, 0.0]\nmax = [0.38, 0.28, 0.3]\ntag = \"column\"\n";
  return t;
}

// A flow symmetric about the plane: v_y odd in y - at, the rest even; the density perturbed;
// the fluid moved toward the walls and the column (within r0 of them: eq. 6 acts).
template <int D>
void set_flow(sph::Simulation<D>& s) {
  auto& P = s.P;
  for (std::size_t i = 0; i < s.fluid_count(); ++i) {
    P.x[0][i] = 0.34 + (P.x[0][i] - 0.34) * 0.97;
    P.x[1][i] = kAt + (P.x[1][i] - kAt) * 1.07;
    P.x[2][i] *= 0.97;
    const double x = P.x[0][i], y = P.x[1][i] - kAt, z = P.x[2][i];
    P.v[0][i] = 0.3 * std::cos(5 * x) * (1 + 4 * y * y) + 0.05 * z;
    P.v[1][i] = 0.4 * y * std::sin(7 * x + 3 * z);
    P.v[2][i] = 0.1 * std::sin(4 * x) * std::cos(9 * y);
    P.rho[i] *= 1 + 0.002 * std::cos(9 * x) * std::cos(5 * y);
    P.p[i] = sph::LinearEOS(s.prm.c, s.prm.rho0).pressure(P.rho[i]);
  }
}

using Key = std::tuple<long, long, long>;
Key key(double x, double y, double z) { return {std::lround(x * 1e7), std::lround(y * 1e7), std::lround(z * 1e7)}; }

// The largest difference of the half run's fluid rates from the whole run's at the same
// particles, relative to the largest rate of each kind.
void expect_same_rates(const sph::Simulation<3>& full, const sph::Simulation<3>& half) {
  std::map<Key, std::size_t> at;
  for (std::size_t i = 0; i < full.fluid_count(); ++i) at[key(full.P.x[0][i], full.P.x[1][i], full.P.x[2][i])] = i;
  double amax = 0, rmax = 0, wmax = 0, da = 0, dr = 0, dw = 0;
  for (std::size_t i = 0; i < full.fluid_count(); ++i)
    for (int d = 0; d < 3; ++d) {
      amax = std::max(amax, std::abs(double(full.acc[d][i])));
      wmax = std::max(wmax, std::abs(double(full.xsph[d][i])));
      rmax = std::max(rmax, std::abs(double(full.drho[i])));
    }
  std::size_t matched = 0;
  for (std::size_t i = 0; i < half.fluid_count(); ++i) {
    const auto it = at.find(key(half.P.x[0][i], half.P.x[1][i], half.P.x[2][i]));
    ASSERT_NE(it, at.end()) << "a particle of the half case the whole case lacks, y = " << half.P.x[1][i];
    const std::size_t j = it->second;
    ++matched;
    for (int d = 0; d < 3; ++d) {
      da = std::max(da, std::abs(double(half.acc[d][i]) - full.acc[d][j]));
      dw = std::max(dw, std::abs(double(half.xsph[d][i]) - full.xsph[d][j]));
    }
    dr = std::max(dr, std::abs(double(half.drho[i]) - full.drho[j]));
  }
  EXPECT_GT(matched, full.fluid_count() / 2 - 1);
  EXPECT_LT(matched, full.fluid_count() * 6 / 10);
  EXPECT_GT(amax, 1.0);
  EXPECT_GT(rmax, 1.0);
  EXPECT_GT(wmax, 1e-3);
  EXPECT_LT(da, 1e-5 * amax);
  EXPECT_LT(dr, 1e-5 * rmax);
  EXPECT_LT(dw, 1e-5 * wmax);
}

// The load on a group of the whole scene and, in the half, on the same group: with its image for
// a part across the plane, as it is for one off it.
void expect_same_load(const sph::Simulation<3>& full, const sph::Simulation<3>& half, const std::string& tag,
                      bool across = true) {
  auto force = [](const sph::Simulation<3>& s, const std::string& t) {
    for (std::size_t k = 0; k < s.tag_names.size(); ++k)
      if (s.tag_names[k] == t) return s.tag_force[k];
    return sph::Vec<3>(sph::Vec<3>::Zero());
  };
  const sph::Vec<3> f = force(full, tag);
  const sph::Vec<3> g = across ? half.prm.mirror.with_image(force(half, tag)) : force(half, tag);
  EXPECT_GT(f.norm(), 0.0) << tag;
  EXPECT_LT((f - g).norm(), 1e-6 * f.norm()) << tag << ": whole " << f.transpose() << ", half " << g.transpose();
}

void compare(const std::string& boundary, double fluid_y0, const std::string& scheme = "leapfrog") {
  sph::test::CaseRun<3> full(tank(false, boundary, fluid_y0, scheme)), half(tank(true, boundary, fluid_y0, scheme));
  ASSERT_TRUE(half.sim->prm.mirror.on());
  set_flow(*full.sim);
  set_flow(*half.sim);
  full.sim->compute_rates();
  half.sim->compute_rates();
  expect_same_rates(*full.sim, *half.sim);
  expect_same_load(*full.sim, *half.sim, "column");
  expect_same_load(*full.sim, *half.sim, "bed");
  expect_same_load(*full.sim, *half.sim, "south", false);
  // a few steps on: the same flow (the sums differ in their order only)
  for (int k = 0; k < 10; ++k) {
    const double dt = full.sim->stable_dt();
    full.sim->step(dt);
    half.sim->step(dt);
  }
  expect_same_rates(*full.sim, *half.sim);
}

}  // namespace

TEST(SymmetryPlane, RepulsiveRowOnThePlane) { compare("repulsive", 0.0); }
TEST(SymmetryPlane, RepulsivePlaneBetweenRows) { compare("repulsive", 0.01); }
TEST(SymmetryPlane, DummyWalls) { compare("dummy", 0.0); }
// The Verlet scheme's single pass (both functors read the ghosts) and its state of the step before.
TEST(SymmetryPlane, RepulsiveVerlet) { compare("repulsive", 0.01, "verlet"); }
TEST(SymmetryPlane, DummyWallsVerlet) { compare("dummy", 0.0, "verlet"); }
