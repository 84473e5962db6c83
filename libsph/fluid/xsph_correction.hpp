#pragma once
// Eq. (2), XSPH: vbar_i = v_i + dv_i, dv_i = -eps sum_j m_j / rho_i (v_i - v_j) W_ij; the fluid
// moves with vbar (the drift) and eq. (3) uses it.
namespace sph {

struct XsphCorrection {
  double eps;
  // The pair's weight m_j W_ij, which multiplies each component of v_i - v_j in the sum.
  static double weight(double mj, double W) { return mj * W; }
  // The factor -eps / rho_i that turns the sum into dv_i.
  double factor(double rhoi) const { return -eps / rhoi; }
};

}  // namespace sph
