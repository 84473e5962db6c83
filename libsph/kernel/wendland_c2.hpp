#pragma once
// Wendland C2 kernel (Wendland 1995), support 2h: an alternative to the paper's cubic spline
// that does not suffer from pairing instability.
#include <algorithm>
#include <numbers>

namespace sph {

template <int D>
struct WendlandC2 {
  static constexpr const char* name = "wendland_c2";
  static constexpr double sigma() {
    return D == 2 ? 7.0 / (4.0 * std::numbers::pi) : 21.0 / (16.0 * std::numbers::pi);
  }
  double h, inv_h, norm;
  explicit WendlandC2(double h_) : h(h_), inv_h(1.0 / h_), norm(sigma() / (D == 2 ? h_ * h_ : h_ * h_ * h_)) {}
  static constexpr double support = 2.0;

  double W(double r) const {
    const double q = r * inv_h;
    const double t = std::max(1.0 - 0.5 * q, 0.0);  // branch-free: zero for r >= 2h
    return norm * t * t * t * t * (2.0 * q + 1.0);
  }
  // W = n (1-q/2)^4 (2q+1); dW/dq = -5 n q (1-q/2)^3; dW/dr / r = -5 n (1-q/2)^3 / h^2
  double dW_over_r(double r) const {
    const double q = r * inv_h;
    const double t = std::max(1.0 - 0.5 * q, 0.0);
    return -5.0 * norm * t * t * t * inv_h * inv_h;
  }
};

}  // namespace sph
