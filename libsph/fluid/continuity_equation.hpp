#pragma once
// Eq. (3), continuity: drho_i/dt = sum_j m_j (vbar_i - vbar_j) . grad_i W_ij, with the XSPH
// velocities vbar of eq. (2) and grad_i W_ij = F_ij r_ij.
namespace sph {

struct ContinuityEquation {
  // mF = m_j F_ij, vr = (vbar_i - vbar_j) . r_ij.
  static double pair(double mF, double vr) { return mF * vr; }
};

}  // namespace sph
