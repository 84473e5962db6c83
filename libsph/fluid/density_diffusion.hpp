#pragma once
// Density diffusion added to eq. (3) (delta-SPH, Molteni & Colagrossi 2009, with the hydrostatic
// correction of Fourtakas et al. 2019): drho_i/dt -= delta h C sum_j (m_j / rho_j) psi_ij . grad_i W_ij,
// psi_ij = 2 (rho_j - rho_i - rho_H) r_ji / (r^2 + 0.01 h^2). Two members: off (the paper) and on.
namespace sph {

struct NoDensityDiffusion {
  static constexpr bool on = false;
  static double pair(double, double, double, double, double) { return 0.0; }
};

struct DeltaSphDiffusion {
  static constexpr bool on = true;
  double coef;   // 2 delta h C
  double rho_h;  // hydrostatic density gradient rho0 g / C^2
  double eta2;   // 0.01 h^2
  DeltaSphDiffusion(double delta, double h, double c, double rho0, double g)
      : coef(2.0 * delta * h * c), rho_h(rho0 * g / (c * c)), eta2(0.01 * h * h) {}
  // The pair's term, subtracted from drho_i/dt: mF = m_j F_ij, dz the vertical component of
  // r_ij, r2 = |r_ij|^2.
  double pair(double mF, double rhoi, double rhoj, double dz, double r2) const {
    const double drho_ij = rhoj - rhoi - rho_h * dz;
    return coef * (mF / rhoj) * drho_ij * r2 / (r2 + eta2);
  }
};

}  // namespace sph
