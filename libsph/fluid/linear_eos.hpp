#pragma once
// Linear equation of state, eq. (4): P = C^2 (rho - rho0).
namespace sph {

struct LinearEOS {
  double c2, rho0;
  LinearEOS(double c, double rho0_) : c2(c * c), rho0(rho0_) {}
  double pressure(double rho) const { return c2 * (rho - rho0); }
  double density(double p) const { return rho0 + p / c2; }
};

}  // namespace sph
