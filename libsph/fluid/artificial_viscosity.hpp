#pragma once
// Artificial viscosity of eq. (5), as written in the paper:
//   Pi_ij = -alpha c h / (0.5 (rho_i + rho_j)) * min(0, v_ij . r_ij) / (|r_ij|^2 + 0.01 h^2)
namespace sph {

struct ArtificialViscosity {
  double alpha, c, h;
  double pi(double vr, double r2, double rho_i, double rho_j) const {
    // branch-free (a select), so that pair loops vectorise
    const double pi = -alpha * c * h * vr / (0.5 * (rho_i + rho_j) * (r2 + 0.01 * h * h));
    return vr < 0.0 ? pi : 0.0;
  }
};

}  // namespace sph
