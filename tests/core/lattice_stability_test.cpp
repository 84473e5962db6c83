// Linear stability of the fluid lattice under pressure (analysis/lattice_stability.hpp): the
// Bloch analysis against a brute-force energy of a periodic lattice, and its verdict on the two
// kernels at the paper's h = dx.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/lattice_stability.hpp"
#include "kernel/cubic_spline.hpp"
#include "kernel/wendland_c2.hpp"

namespace {

constexpr double rho0 = 1000, c = 20, g = 9.8, d = 0.21;

// E = sum_i m e(rho_i) of an N x N periodic square lattice (2D) displaced by u_j = eps * pol *
// cos(k.R_j), with rho_i = sum_j m W_ij plus a constant that puts the undisplaced lattice at
// pressure P (the continuity density's offset), e(rho) of the linear EOS: de/drho = P/rho^2.
template <class K>
double lattice_energy(const K& ker, double dx, int N, double P, double eps, const Eigen::Vector2d& k,
                      const Eigen::Vector2d& pol) {
  const double m = rho0 * dx * dx, L = N * dx;
  const double rho_target = rho0 + P / (c * c);
  auto rho_sum = [&](const std::vector<Eigen::Vector2d>& x, int i) {
    double s = 0;
    for (std::size_t j = 0; j < x.size(); ++j)
      for (int a = -2; a <= 2; ++a)
        for (int b = -2; b <= 2; ++b) {
          const Eigen::Vector2d r = x[i] - x[j] - Eigen::Vector2d(a * L, b * L);
          s += m * ker.W(r.norm());
        }
    return s;
  };
  std::vector<Eigen::Vector2d> x0, x;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) x0.emplace_back(i * dx, j * dx);
  const double offset = rho_target - rho_sum(x0, 0);
  for (const auto& p : x0) x.push_back(p + eps * std::cos(k.dot(p)) * pol);
  double E = 0;
  for (int i = 0; i < N * N; ++i) {
    const double rho = rho_sum(x, i) + offset;
    E += m * c * c * (std::log(rho / rho0) + rho0 / rho);
  }
  return E;
}

}  // namespace

// omega^2 of a mode from the energy's second difference, E(eps) - E(0) = N^2 m omega^2 eps^2 <cos^2> / 2,
// against the smallest eigenvalue from the analysis, at the k where it occurs.
TEST(LatticeStability, BlochAnalysisMatchesBruteForceEnergy) {
  const double h = 0.01, dx = h, P = 2000;
  sph::CubicSpline<2> ker(h);
  const auto ls = sph::lattice_stability<2>(ker, dx, rho0, c, P);
  ASSERT_FALSE(ls.stable());
  // the unstable mode: k = pi/dx along one axis, displacement across it (columns sliding)
  EXPECT_NEAR(ls.k.norm() * dx / M_PI, 1.0, 1e-9);
  const Eigen::Vector2d k = ls.k, pol = Eigen::Vector2d(-k[1], k[0]).normalized();
  const int N = 4;  // 4 x 4 periodic cells hold k = pi/dx
  const double eps = 1e-4 * dx, m = rho0 * dx * dx;
  const double dE = lattice_energy(ker, dx, N, P, eps, k, pol) - lattice_energy(ker, dx, N, P, 0.0, k, pol);
  const double omega2 = 2.0 * dE / (N * N * m * eps * eps);  // <cos^2> = 1 at k = pi/dx
  EXPECT_NEAR(omega2 / ls.min_omega2, 1.0, 0.02) << "brute force " << omega2 << ", Bloch " << ls.min_omega2;
  // a longitudinal mode at k = pi/(2 dx): acoustic and geometric stiffness together, <cos^2> = 1/2
  const Eigen::Vector2d k2(M_PI / (2 * dx), 0), pol2(1, 0);
  const double dE2 = lattice_energy(ker, dx, N, P, eps, k2, pol2) - lattice_energy(ker, dx, N, P, 0.0, k2, pol2);
  const double omega2_bf = 2.0 * dE2 / (N * N * m * eps * eps * 0.5);
  // Q(k) at that k: x is an eigenvector by symmetry
  const auto Q = sph::bloch_matrix<2>(sph::lattice_neighbours<2>(ker, sph::make_lattice<2>(sph::LatticeKind::Square, dx)), dx, rho0, c, P, k2);
  EXPECT_NEAR(Q(0, 1), 0.0, 1e-9 * Q(0, 0));
  EXPECT_NEAR(omega2_bf / Q(0, 0), 1.0, 0.02) << "brute force " << omega2_bf << ", Bloch " << Q(0, 0);
  std::printf("omega^2: transverse k = pi/dx %.1f (brute force %.1f), longitudinal k = pi/2dx %.4g (%.4g) 1/s^2\n",
              ls.min_omega2, omega2, Q(0, 0), omega2_bf);
}

// The paper's cubic spline at h = dx: unstable under the pressure of a still 0.21 m column, in
// 2D and 3D; stable without pressure. Wendland C2 at h = dx: stable.
TEST(LatticeStability, CubicSplineUnstableWendlandStableAtHEqualsDx) {
  const double h = 0.01, P = rho0 * g * d;
  const auto c2 = sph::lattice_stability<2>(sph::CubicSpline<2>(h), h, rho0, c, P);
  const auto c3 = sph::lattice_stability<3>(sph::CubicSpline<3>(h), h, rho0, c, P, 8);
  const auto w2 = sph::lattice_stability<2>(sph::WendlandC2<2>(h), h, rho0, c, P);
  const auto w3 = sph::lattice_stability<3>(sph::WendlandC2<3>(h), h, rho0, c, P, 8);
  std::printf("growth rates at %.0f Pa, h = dx: cubic spline 2D %.1f 1/s, 3D %.1f 1/s; Wendland C2 2D %.1f, 3D %.1f\n",
              P, c2.growth_rate(), c3.growth_rate(), w2.growth_rate(), w3.growth_rate());
  EXPECT_FALSE(c2.stable());
  EXPECT_FALSE(c3.stable());
  EXPECT_NEAR(c2.growth_rate(), 63, 3);  // sqrt(-omega^2); grows with sqrt(P)
  EXPECT_TRUE(w2.stable());
  EXPECT_TRUE(w3.stable());
  EXPECT_TRUE((sph::lattice_stability<2>(sph::CubicSpline<2>(h), h, rho0, c, 0.0).stable()));
  // the cubic spline is stable at h = 1.2 dx in 2D (not the paper's resolution)
  EXPECT_TRUE((sph::lattice_stability<2>(sph::CubicSpline<2>(h), h / 1.2, rho0, c, P).stable()));
}

// The hexagonal (2D) and face-centred cubic (3D) lattices at the same particle volume dx^D: with
// the cubic spline, the hexagonal one is stable at h = dx, the fcc one unstable at h = dx but
// growing much slower than the simple cubic one, and stable at h/dx = 1.05-1.1; with Wendland C2
// the hexagonal one is unstable at h = dx (its stable lattice is the square one).
TEST(LatticeStability, HexagonalAndFccLattices) {
  const double dx = 0.01, P = rho0 * g * d;
  const auto hex = sph::make_lattice<2>(sph::LatticeKind::Hexagonal, dx);
  const auto fcc = sph::make_lattice<3>(sph::LatticeKind::Hexagonal, dx);
  const auto c2 = sph::lattice_stability<2>(sph::CubicSpline<2>(dx), hex, rho0, c, P, 16);
  const auto w2 = sph::lattice_stability<2>(sph::WendlandC2<2>(dx), hex, rho0, c, P, 16);
  const auto c3 = sph::lattice_stability<3>(sph::CubicSpline<3>(dx), fcc, rho0, c, P, 8);
  const auto sc = sph::lattice_stability<3>(sph::CubicSpline<3>(dx), dx, rho0, c, P, 8);
  std::printf("growth rates at %.0f Pa, h = dx: cubic spline hexagonal %.1f 1/s, fcc %.1f 1/s (simple cubic %.1f); "
              "Wendland C2 hexagonal %.1f 1/s\n", P, c2.growth_rate(), c3.growth_rate(), sc.growth_rate(),
              w2.growth_rate());
  EXPECT_TRUE(c2.stable());
  EXPECT_FALSE(w2.stable());
  EXPECT_FALSE(c3.stable());
  EXPECT_LT(c3.growth_rate(), 0.5 * sc.growth_rate());
  for (double hdx : {1.05, 1.1})
    EXPECT_TRUE((sph::lattice_stability<3>(sph::CubicSpline<3>(hdx * dx), fcc, rho0, c, P, 8).stable())) << hdx;
  // the square lattice through the general path: the same verdict and rate as before
  const auto sq = sph::lattice_stability<2>(sph::CubicSpline<2>(dx), sph::make_lattice<2>(sph::LatticeKind::Square, dx),
                                            rho0, c, P);
  EXPECT_NEAR(sq.growth_rate(), 63, 3);
}
