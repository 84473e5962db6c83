#pragma once
// Cubic spline kernel (Monaghan & Lattanzio 1985), support 2h, the kernel of the paper (Section 2.1).
#include <algorithm>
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

  // Branch-free (both pieces are evaluated and one is selected) so that pair loops vectorise;
  // exactly zero for r >= 2h.
  double W(double r) const {
    const double q = r * inv_h;
    const double t = std::max(2.0 - q, 0.0);
    const double inner = 1.0 - 1.5 * q * q + 0.75 * q * q * q;
    const double outer = 0.25 * t * t * t;
    return norm * (q < 1.0 ? inner : outer);
  }
  // dW/dr divided by r (so grad_i W_ij = (r_i - r_j) * dW_over_r); finite at r = 0.
  double dW_over_r(double r) const {
    const double q = r * inv_h;
    const double t = std::max(2.0 - q, 0.0);
    const double inner = norm * inv_h * inv_h * (-3.0 + 2.25 * q);
    const double outer = -norm * inv_h * 0.75 * t * t / std::max(r, 1e-300);
    return q < 1.0 ? inner : outer;
  }
};

}  // namespace sph
