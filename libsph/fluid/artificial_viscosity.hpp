#pragma once
// Artificial viscosity of eq. (5), as written in the paper:
//   Pi_ij = -alpha c h / (0.5 (rho_i + rho_j)) * min(0, v_ij . r_ij) / (|r_ij|^2 + 0.01 h^2)
namespace sph {

struct ArtificialViscosity {
  double alpha, c, h;
  double pi(double vr, double r2, double rho_i, double rho_j) const {
    if (vr >= 0.0) return 0.0;
    return -alpha * c * h * vr / (0.5 * (rho_i + rho_j) * (r2 + 0.01 * h * h));
  }
};

}  // namespace sph
