#pragma once
// Eq. (1), momentum: dv_i/dt = -sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W_ij + g,
// with Pi_ij the artificial viscosity of eq. (5) and grad_i W_ij = F_ij r_ij (F = dW/dr / r).
namespace sph {

struct MomentumEquation {
  // P_i / rho_i^2, once per particle i.
  static double pressure_term(double p, double rho) { return p / (rho * rho); }
  // The pair's coefficient c of dv_i/dt -= c r_ij: m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) F_ij.
  static double pair(double mj, double pi_term, double pj, double rhoj, double Pi, double F) {
    return mj * (pi_term + pj / (rhoj * rhoj) + Pi) * F;
  }
};

}  // namespace sph
