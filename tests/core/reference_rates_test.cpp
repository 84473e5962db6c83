// The optimised passes of the solver (sorted cells, distance filter, SIMD lanes, single-
// precision rates) against the plain pair-by-pair reference, on random particles: a jittered
// lattice of fluid with random velocities and densities, a row of boundary particles in two
// tag groups and an analytic wall, in 2D and 3D, for both kernels, with and without delta-SPH,
// on every SIMD path this CPU runs (neighbour/simd_path.hpp), for the passes of both time schemes
// (the leapfrog's two, the Verlet scheme's one).
#include <gtest/gtest.h>

#include <random>

#include "kernel/cubic_spline.hpp"
#include "kernel/wendland_c2.hpp"
#include "neighbour/simd_path.hpp"
#include "solver/default_params.hpp"
#include "solver/reference_rates.hpp"
#include "solver/simulation.hpp"

namespace {

template <int D>
sph::Particles<D> random_particles(unsigned seed, int side, double dx) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  sph::Particles<D> P;
  const double m = 1000.0 * std::pow(dx, D);
  // fluid: a jittered lattice above the boundary row, shuffled so the solver must reorder it
  std::vector<sph::Vec<D>> pts;
  const int nz = side;
  for (int a = 0; a < side; ++a)
    for (int b = 0; b < (D == 3 ? side : 1); ++b)
      for (int c = 0; c < nz; ++c) {
        sph::Vec<D> x;
        x[0] = (a + 0.5) * dx + 0.3 * dx * u(rng);
        if constexpr (D == 3) x[1] = (b + 0.5) * dx + 0.3 * dx * u(rng);
        x[D - 1] = (c + 1.0) * dx + 0.3 * dx * u(rng);
        pts.push_back(x);
      }
  std::shuffle(pts.begin(), pts.end(), rng);
  for (const auto& x : pts) {
    sph::Vec<D> v;
    for (int d = 0; d < D; ++d) v[d] = 0.5 * u(rng);
    P.push(x, v, m, 1000.0 + 5.0 * u(rng), sph::Kind::Fluid, -1);
  }
  // boundary particles at dx/2 along the bottom, interleaved with the fluid in the arrays
  sph::Particles<D> Q;
  std::size_t f = 0;
  for (int a = 0; a < 2 * side; ++a)
    for (int b = 0; b < (D == 3 ? 2 * side : 1); ++b) {
      sph::Vec<D> x = sph::Vec<D>::Zero();
      x[0] = (a + 0.25) * 0.5 * dx;
      if constexpr (D == 3) x[1] = (b + 0.25) * 0.5 * dx;
      x[D - 1] = 0.2 * dx;
      if (f < P.size()) {
        Q.push(P.pos(f), P.vel(f), P.m[f], P.rho[f], sph::Kind::Fluid, -1);
        ++f;
      }
      Q.push(x, sph::Vec<D>::Zero(), m, 1000.0, sph::Kind::Boundary, a < side ? 0 : 1);
    }
  for (; f < P.size(); ++f) Q.push(P.pos(f), P.vel(f), P.m[f], P.rho[f], sph::Kind::Fluid, -1);
  return Q;
}

template <int D, class K>
void compare_on_path(double delta, unsigned seed, sph::TimeScheme scheme) {
  const double dx = 0.01;
  sph::SolverParams<D> prm = sph::default_solver_params<D>(dx, 0.2);  // h = dx, r0 = dx, D = 5 g 0.2 m
  prm.delta = delta;
  prm.kernel = std::is_same_v<K, sph::WendlandC2<D>> ? sph::KernelKind::WendlandC2 : sph::KernelKind::CubicSpline;
  prm.alpha = 0.3;  // large, so that the viscosity term matters in the comparison
  prm.scheme = scheme;  // verlet: every rate in one neighbour walk (solver/passes/all_rates_pass.hpp)
  std::vector<sph::AnalyticWall<D>> walls(1);
  walls[0].point = sph::Vec<D>::Zero();
  walls[0].normal = sph::Vec<D>::UnitX();  // the left wall, tag 2
  walls[0].tag = 2;
  sph::Simulation<D> sim(random_particles<D>(seed, D == 3 ? 9 : 24, dx), walls, prm, {"a", "b", "left"});
  // evaluate twice so that the continuity pass sees non-zero XSPH velocities of the last evaluation
  std::vector<sph::Vec<D>> old(sim.P.size(), sph::Vec<D>::Zero());
  for (std::size_t i = 0; i < sim.fluid_count(); ++i)
    for (int d = 0; d < D; ++d) old[i][d] = sim.xsph[d][i];
  sim.compute_rates();
  const auto ref = sph::reference_rates<D, K>(sim.P, sim.walls, sim.prm, sim.alpha, 3, old);
  double amax = 0, xmax = 0, dmax = 0;
  for (std::size_t i = 0; i < sim.fluid_count(); ++i) {
    amax = std::max(amax, ref.acc[i].norm());
    xmax = std::max(xmax, ref.xsph[i].norm());
    dmax = std::max(dmax, std::abs(ref.drho[i]));
  }
  ASSERT_GT(xmax, 1e-3);
  ASSERT_GT(dmax, 1.0);
  ASSERT_GT(sim.fluid_count(), 100u);
  int close_to_wall = 0;
  for (std::size_t i = 0; i < sim.fluid_count(); ++i) {
    ASSERT_TRUE(sim.is_fluid(i));
    for (int d = 0; d < D; ++d) {
      // single-precision storage of the rates: relative 1e-6 of the largest value
      EXPECT_NEAR(sim.acc[d][i], ref.acc[i][d], 1e-6 * amax) << "particle " << sim.P.id[i] << " acc " << d;
      EXPECT_NEAR(sim.xsph[d][i], ref.xsph[i][d], 1e-6 * xmax) << "particle " << sim.P.id[i] << " xsph " << d;
    }
    EXPECT_NEAR(sim.drho[i], ref.drho[i], 1e-6 * dmax) << "particle " << sim.P.id[i];
    close_to_wall += sim.P.x[0][i] < dx;
  }
  EXPECT_GT(close_to_wall, 0);  // the wall force was exercised
  for (int t = 0; t < 3; ++t) {
    EXPECT_GT(ref.tag_force[t].norm(), 0.0) << t;
    EXPECT_NEAR((sim.tag_force[t] - ref.tag_force[t]).norm(), 0.0, 1e-9 * ref.tag_force[t].norm() + 1e-12) << t;
  }
  std::int64_t pairs = 0;
  for (std::size_t i = 0; i < sim.fluid_count(); ++i)
    for (std::size_t j = 0; j < sim.fluid_count(); ++j)
      pairs += i != j && (sim.P.pos(i) - sim.P.pos(j)).norm() < 2 * dx;
  EXPECT_EQ(sim.pair_count, pairs);
}

template <int D, class K>
void compare(double delta, unsigned seed) {
  const sph::SimdPath before = sph::selected_simd_path();
  int paths = 0;
  for (sph::SimdPath path : {sph::SimdPath::Scalar, sph::SimdPath::Avx2, sph::SimdPath::Avx512}) {
    if (!sph::simd_path_supported(path)) continue;
    SCOPED_TRACE(std::string("SIMD path ") + sph::simd_path_name(path));
    sph::select_simd_path(path);
    for (sph::TimeScheme scheme : {sph::TimeScheme::Leapfrog, sph::TimeScheme::Verlet}) {
      SCOPED_TRACE(std::string("time scheme ") + sph::time_scheme_name(scheme));
      compare_on_path<D, K>(delta, seed, scheme);
    }
    ++paths;
  }
  sph::select_simd_path(before);
  EXPECT_GE(paths, 1);
}

}  // namespace

TEST(ReferenceRates, Optimised2DCubicSpline) { compare<2, sph::CubicSpline<2>>(0.0, 1); }
TEST(ReferenceRates, Optimised2DWendlandDelta) { compare<2, sph::WendlandC2<2>>(0.1, 2); }
TEST(ReferenceRates, Optimised3DCubicSpline) { compare<3, sph::CubicSpline<3>>(0.0, 3); }
TEST(ReferenceRates, Optimised3DCubicSplineDelta) { compare<3, sph::CubicSpline<3>>(0.1, 4); }
TEST(ReferenceRates, Optimised3DWendland) { compare<3, sph::WendlandC2<3>>(0.0, 5); }
