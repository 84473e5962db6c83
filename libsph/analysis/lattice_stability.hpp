#pragma once
// Linear stability of a fluid lattice (core/lattice.hpp: square / simple cubic, or hexagonal /
// face-centred cubic) of one particle per dx^D under a uniform pressure P: the state a still
// water column must hold, locally, to stay at rest.
//
// With the momentum equation (1) in its symmetric form, the SPH particles move as a Hamiltonian
// system of energy E = sum_i m e(rho_i), rho_i = sum_j m W_ij, de/drho = P / rho^2 (continuity,
// eq. 3, integrates to the summation density up to a constant offset per particle, so the linear
// dynamics are the same). A Bloch mode u_j = U exp(i k.R_j) has omega^2 = the eigenvalues of
//   Q(k) = e' m sum_j (2 - 2 cos k.R_j) H_W(R_j) + e'' a a^T,   a = m sum_j W'(R_j) R^_j sin k.R_j,
//   H_W = W'' R^R^T + (W'/R) (I - R^R^T),  e' = P/rho^2,  e'' = C^2/rho^2 - 2P/rho^3 (eq. 4),
// the sum over the lattice neighbours within 2h. The e'' term is the acoustic stiffness; the e'
// term is the "geometric" stiffness of the pre-stressed lattice, negative for transverse motion
// (W' < 0). A negative omega^2 is an unstable mode growing at sqrt(-omega^2) per second. This is
// the lattice analysis of Morris (1996, "A study of the stability properties of SPH", Publ.
// Astron. Soc. Aust. 13) and Dehnen & Aly (2012, MNRAS 425, 1068, Section 5) applied to the
// paper's equations, including the pressure of a column at rest.
//
// Result (tests/core/lattice_stability_test.cpp): with the paper's cubic spline at h = dx the
// square lattice is unstable under any positive pressure (columns sliding against each other,
// k = pi/dx along a lattice axis, transverse polarisation), while Wendland C2 at h = dx is stable;
// the hexagonal 2D lattice is stable with the cubic spline at h = dx (and h/dx 0.975-1.175), the
// face-centred cubic one at h/dx = 1.025-1.125 (at h = dx it grows at 0.3 of the simple cubic rate).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <Eigen/Dense>

#include "core/lattice.hpp"
#include "core/vec.hpp"

namespace sph {

template <int D>
struct LatticeStability {
  double min_omega2 = 0;      // smallest eigenvalue of Q(k) over the Brillouin zone [1/s^2]
  Vec<D> k = Vec<D>::Zero();  // the Bloch wave vector where it occurs [1/m]
  double scale = 1;           // (C pi / dx)^2, the acoustic scale of omega^2 [1/s^2]
  bool stable() const { return min_omega2 > -1e-9 * scale; }
  double growth_rate() const { return min_omega2 < 0 ? std::sqrt(-min_omega2) : 0.0; }  // [1/s]
};

// The neighbours of a lattice site within the kernel support, with what Q(k) needs of each.
template <int D>
struct LatticeNeighbour {
  Vec<D> R;                        // offset of the neighbour
  Eigen::Matrix<double, D, D> H;   // H_W(R)
  double Wp;                       // W'(|R|)
};

template <int D, class Kernel>
std::vector<LatticeNeighbour<D>> lattice_neighbours(const Kernel& K, const Lattice<D>& L) {
  using Mat = Eigen::Matrix<double, D, D>;
  const double support = 2.0 * K.h;
  auto dW = [&](double r) { return K.dW_over_r(r) * r; };
  auto d2W = [&](double r) {  // central difference of W' (the kernels are C2 within the support)
    const double e = 1e-6 * K.h;
    return (dW(r + e) - dW(r - e)) / (2.0 * e);
  };
  // integer coordinates up to n cover the support: |B n| >= |n|_inf / |B^-1|_inf
  const double inv_norm = L.basis.inverse().cwiseAbs().rowwise().sum().maxCoeff();
  const int n = static_cast<int>(std::ceil(support * inv_norm)) + 1;
  const int span = 2 * n + 1;
  const int total = D == 2 ? span * span : span * span * span;
  std::vector<LatticeNeighbour<D>> nbs;
  for (int c0 = 0; c0 < total; ++c0) {
    int r = c0;
    Vec<D> ij;
    for (int d = 0; d < D; ++d) {
      ij[d] = r % span - n;
      r /= span;
    }
    const Vec<D> R = L.basis * ij;
    const double len = R.norm();
    if (len == 0.0 || len >= support) continue;
    const Vec<D> e = R / len;
    const Mat ee = e * e.transpose();
    nbs.push_back({R, d2W(len) * ee + (dW(len) / len) * (Mat::Identity() - ee), dW(len)});
  }
  return nbs;
}

// Q(k) of a lattice of one particle per dx^D at pressure P (linear EOS, eq. 4); its eigenvalues
// are omega^2 of the Bloch modes of wave vector k.
template <int D>
Eigen::Matrix<double, D, D> bloch_matrix(const std::vector<LatticeNeighbour<D>>& nbs, double dx, double rho0, double c,
                                         double P, const Vec<D>& k) {
  using Mat = Eigen::Matrix<double, D, D>;
  const double rho = rho0 + P / (c * c);
  const double m = rho0 * std::pow(dx, D);
  const double e1 = P / (rho * rho), e2 = c * c / (rho * rho) - 2.0 * P / (rho * rho * rho);
  Mat Q = Mat::Zero();
  Vec<D> a = Vec<D>::Zero();
  for (const auto& b : nbs) {
    const double ph = k.dot(b.R);
    Q += (e1 * m * (2.0 - 2.0 * std::cos(ph))) * b.H;
    a += (m * b.Wp * std::sin(ph) / b.R.norm()) * b.R;
  }
  Q += e2 * a * a.transpose();
  return Q;
}

// The smallest omega^2 over the Brillouin zone, sampled as k = B s on a (2 nk)^D grid of s in
// [0, 1)^D, B the reciprocal basis (for the square lattice: steps of pi / (nk dx), k = pi/dx on it).
template <int D, class Kernel>
LatticeStability<D> lattice_stability(const Kernel& K, const Lattice<D>& L, double rho0, double c, double P,
                                      int nk = 12) {
  using Mat = Eigen::Matrix<double, D, D>;
  const double dx = L.spacing();
  const auto nbs = lattice_neighbours<D>(K, L);
  const Mat B = 2.0 * std::numbers::pi * L.basis.inverse().transpose();
  LatticeStability<D> out;
  out.min_omega2 = std::numeric_limits<double>::infinity();
  out.scale = std::pow(c * std::numbers::pi / dx, 2);
  const int m = 2 * nk;
  const int nkt = D == 2 ? m * m : m * m * m;
  for (int c0 = 0; c0 < nkt; ++c0) {
    int r = c0;
    Vec<D> s;
    for (int d = 0; d < D; ++d) {
      s[d] = static_cast<double>(r % m) / m;
      r /= m;
    }
    const Vec<D> k = B * s;
    const double lo = Eigen::SelfAdjointEigenSolver<Mat>(bloch_matrix<D>(nbs, dx, rho0, c, P, k)).eigenvalues()[0];
    if (lo < out.min_omega2) {
      out.min_omega2 = lo;
      out.k = k;
    }
  }
  return out;
}

// The square (2D) / simple cubic (3D) lattice of spacing dx.
template <int D, class Kernel>
LatticeStability<D> lattice_stability(const Kernel& K, double dx, double rho0, double c, double P, int nk = 12) {
  return lattice_stability<D>(K, make_lattice<D>(LatticeKind::Square, dx), rho0, c, P, nk);
}

}  // namespace sph
