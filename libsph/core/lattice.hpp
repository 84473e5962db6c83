#pragma once
// Fluid lattices of one particle per dx^D (Section 2.4 fills the fluid on a lattice of spacing
// dx): square (2D) / simple cubic (3D) as in the paper, or hexagonal (2D, triangular) /
// face-centred cubic (3D) at the same particle volume dx^D, so the particle mass rho0 dx^D is the
// same. Their rows lie along the axes: flat walls along x, y (and z) meet whole rows.
//
// Why a second lattice: with the paper's cubic spline at h = dx the square lattice is linearly
// unstable under the pressure of a water column (analysis/lattice_stability.hpp), and the
// hexagonal one is not (2D); in 3D the face-centred cubic one grows 10-20 times slower than the
// simple cubic one at h = dx and is stable for h/dx = 1.025-1.125.
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "core/vec.hpp"

namespace sph {

enum class LatticeKind { Square, Hexagonal };

inline LatticeKind lattice_kind(const std::string& name) {
  if (name == "square") return LatticeKind::Square;
  if (name == "hexagonal") return LatticeKind::Hexagonal;
  throw std::invalid_argument("unknown lattice '" + name + "' (allowed: square, hexagonal)");
}

template <int D>
struct Lattice {
  Eigen::Matrix<double, D, D> basis;  // primitive vectors (columns): the sites are integer combinations
  Vec<D> cell;                        // sides of the axis-aligned conventional cell
  std::vector<Vec<D>> motif;          // the sites in one conventional cell
  // The spacing dx of one particle per dx^D (the volume of the primitive cell).
  double spacing() const { return std::pow(std::abs(basis.determinant()), 1.0 / D); }
};

template <int D>
Lattice<D> make_lattice(LatticeKind kind, double dx) {
  Lattice<D> L;
  if (kind == LatticeKind::Square) {
    L.basis = dx * Eigen::Matrix<double, D, D>::Identity();
    L.cell = Vec<D>::Constant(dx);
    L.motif = {Vec<D>::Zero()};
  } else if constexpr (D == 2) {
    const double a = dx * std::sqrt(2.0 / std::sqrt(3.0)), b = a * std::sqrt(3.0) / 2;  // a b = dx^2
    L.basis << a, a / 2, 0, b;
    L.cell = Vec<D>(a, 2 * b);
    L.motif = {Vec<D>(0, 0), Vec<D>(a / 2, b)};
  } else {
    const double f = std::cbrt(4.0) * dx, s = f / 2;  // 4 sites per f^3
    L.basis << 0, s, s, s, 0, s, s, s, 0;
    L.cell = Vec<D>::Constant(f);
    L.motif = {Vec<D>(0, 0, 0), Vec<D>(0, s, s), Vec<D>(s, 0, s), Vec<D>(s, s, 0)};
  }
  return L;
}

}  // namespace sph
