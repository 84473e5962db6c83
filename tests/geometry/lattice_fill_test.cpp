// Fluid fill (geometry/lattice_fill.hpp): the square lattice's sites min + i dx with both box
// faces included, and for every lattice all sites inside the box, at its density, none repeated.
#include <gtest/gtest.h>

#include <set>

#include "lattice_fill.hpp"

TEST(LatticeFill, SquareSitesIncludeBothFaces) {
  const auto p = sph::lattice_points<2>(sph::Vec<2>(0, 0), sph::Vec<2>(0.4, 0.21),
                                        sph::make_lattice<2>(sph::LatticeKind::Square, 0.01));
  EXPECT_EQ(p.size(), 41u * 22u);
  EXPECT_NEAR(p.front()[0], 0.0, 1e-15);
  EXPECT_NEAR(p.back()[0], 0.4, 1e-12);
  EXPECT_NEAR(p.back()[1], 0.21, 1e-12);
}

template <int D>
void fill_density(sph::LatticeKind kind) {
  const double dx = 0.01;
  const sph::Vec<D> lo = sph::Vec<D>::Zero(), hi = sph::Vec<D>::Constant(D == 2 ? 0.5 : 0.2);
  const auto L = sph::make_lattice<D>(kind, dx);
  const auto p = sph::lattice_points<D>(lo, hi, L);
  std::set<std::array<long, D>> seen;
  for (const auto& x : p) {
    std::array<long, D> key;
    for (int d = 0; d < D; ++d) {
      EXPECT_GE(x[d], lo[d] - 1e-12);
      EXPECT_LE(x[d], hi[d] + 1e-12);
      key[d] = std::lround(x[d] / (0.01 * dx));
    }
    EXPECT_TRUE(seen.insert(key).second) << "repeated site";
  }
  // density: the box's volume / dx^D within the sites of one layer per face
  const double vol = std::pow(hi[0] - lo[0], D), n = vol / std::pow(dx, D);
  const double surface = 2 * D * std::pow(hi[0] - lo[0], D - 1) / std::pow(dx, D - 1);
  EXPECT_NEAR(static_cast<double>(p.size()), n, surface) << p.size() << " sites, " << n << " expected";
}

TEST(LatticeFill, HexagonalDensity2D) { fill_density<2>(sph::LatticeKind::Hexagonal); }
TEST(LatticeFill, FccDensity3D) { fill_density<3>(sph::LatticeKind::Hexagonal); }
TEST(LatticeFill, SquareDensity3D) { fill_density<3>(sph::LatticeKind::Square); }
