// Fluid lattices (core/lattice.hpp): one particle per dx^D, the motif made of lattice sites, and
// the nearest-neighbour distances of the square, hexagonal and face-centred cubic lattices.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "core/lattice.hpp"

namespace {

template <int D>
double nearest(const sph::Lattice<D>& L) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j)
      for (int k = (D == 3 ? -2 : 0); k <= (D == 3 ? 2 : 0); ++k) {
        Eigen::Matrix<double, D, 1> n;
        n[0] = i;
        n[1] = j;
        if constexpr (D == 3) n[2] = k;
        const double r = (L.basis * n).norm();
        if (r > 0) best = std::min(best, r);
      }
  return best;
}

template <int D>
void check(sph::LatticeKind kind, double expected_nearest) {
  const double dx = 0.02;
  const auto L = sph::make_lattice<D>(kind, dx);
  EXPECT_NEAR(std::abs(L.basis.determinant()), std::pow(dx, D), 1e-12 * std::pow(dx, D));
  EXPECT_NEAR(L.cell.prod() / L.motif.size(), std::pow(dx, D), 1e-12 * std::pow(dx, D));
  const auto inv = L.basis.inverse();
  for (const auto& m : L.motif) {  // every motif site is a lattice site
    const auto n = inv * m;
    for (int d = 0; d < D; ++d) EXPECT_NEAR(n[d], std::round(n[d]), 1e-9);
    for (int d = 0; d < D; ++d) EXPECT_TRUE(m[d] >= 0 && m[d] < L.cell[d]);
  }
  for (int d = 0; d < D; ++d) {  // the conventional cell's edges are lattice vectors
    Eigen::Matrix<double, D, 1> e = Eigen::Matrix<double, D, 1>::Zero();
    e[d] = L.cell[d];
    const auto n = inv * e;
    for (int k = 0; k < D; ++k) EXPECT_NEAR(n[k], std::round(n[k]), 1e-9);
  }
  EXPECT_NEAR(nearest(L) / dx, expected_nearest, 1e-9);
}

}  // namespace

TEST(Lattice, Square2D) { check<2>(sph::LatticeKind::Square, 1.0); }
TEST(Lattice, SimpleCubic3D) { check<3>(sph::LatticeKind::Square, 1.0); }
TEST(Lattice, Hexagonal2D) { check<2>(sph::LatticeKind::Hexagonal, std::sqrt(2.0 / std::sqrt(3.0))); }
TEST(Lattice, FaceCentredCubic3D) { check<3>(sph::LatticeKind::Hexagonal, std::cbrt(4.0) / std::sqrt(2.0)); }
TEST(Lattice, NamesAndBadName) {
  EXPECT_EQ(sph::lattice_kind("square"), sph::LatticeKind::Square);
  EXPECT_EQ(sph::lattice_kind("hexagonal"), sph::LatticeKind::Hexagonal);
  EXPECT_THROW(sph::lattice_kind("cubic"), std::invalid_argument);
}
