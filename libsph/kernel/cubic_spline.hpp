#pragma once
// Cubic spline kernel (Monaghan & Lattanzio 1985), support 2h, the kernel of the paper (Section 2.1).
#include <numbers>

namespace sph {

template <int D>
struct CubicSpline {
  static constexpr const char* name = "cubic_spline";
  static constexpr double sigma() {
    return D == 2 ? 10.0 / (7.0 * std::numbers::pi) : 1.0 / std::numbers::pi;
  }
  double h, inv_h, norm;  // norm = sigma / h^D
  explicit CubicSpline(double h_) : h(h_), inv_h(1.0 / h_), norm(sigma() / (D == 2 ? h_ * h_ : h_ * h_ * h_)) {}
  static constexpr double support = 2.0;  // in units of h

  double W(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    if (q < 1.0) return norm * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const double t = 2.0 - q;
    return norm * 0.25 * t * t * t;
  }
  // dW/dr divided by r (so grad_i W_ij = (r_i - r_j) * dW_over_r); finite at r = 0.
  double dW_over_r(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    if (q < 1.0) return norm * inv_h * inv_h * (-3.0 + 2.25 * q);
    const double t = 2.0 - q;
    return q > 0 ? -norm * inv_h * 0.75 * t * t / r : 0.0;
  }
};

}  // namespace sph
