#pragma once
// Solitary-wave theory used by the Section 3 analyses: the KdV profile (eq. 9), its celerity
// (eq. 10), the block's sinking velocity of Monaghan & Kos (eq. 11) and their amplitude-mass
// relation (eq. 12).
#include <cmath>

namespace sph::solitary {

// eq. (9): eta(x) = d + A sech^2( sqrt(3A / (4 d^3)) (x - x_crest) )
inline double profile(double x, double x_crest, double A, double d) {
  const double s = 1.0 / std::cosh(std::sqrt(3.0 * A / (4.0 * d * d * d)) * (x - x_crest));
  return d + A * s * s;
}
// eq. (10)
inline double celerity(double A, double d, double g) { return std::sqrt(g * (d + A)); }
// eq. (11): V / sqrt(g d) as a function of Z / d; M / W is the mass per unit width [kg/m]
inline double sinking_velocity(double z_over_d, double mass_per_width, double rho, double L) {
  if (z_over_d <= 0 || z_over_d >= 1) return 0.0;
  return std::sqrt(mass_per_width / (rho * L * L)) * z_over_d * std::sqrt(1.0 - z_over_d);
}
// eq. (12): A / d = 3 (M / (40 rho L d W))^(2/3) (L / d)^(2/3)
inline double amplitude(double mass_per_width, double rho, double L, double d) {
  return 3.0 * std::pow(mass_per_width / (40.0 * rho * L * d), 2.0 / 3.0) * std::pow(L / d, 2.0 / 3.0);
}

}  // namespace sph::solitary
