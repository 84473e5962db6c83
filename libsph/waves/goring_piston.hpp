#pragma once
// Goring (1978), "Tsunamis: the propagation of long waves onto a shelf", Ch. 2: the piston
// trajectory X(t) that makes a solitary wave of height H in depth d (eqs. 9, 10 of Liang et al.).
// The paddle moves with the depth-averaged velocity under the wave, dX/dt = c eta / (d + eta),
// eta = H sech^2(k (X - c tau)), whose solution is implicit:
//   X = (H / (k d)) tanh(k (c tau - X)),  k = sqrt(3 H / (4 d^3)),  c = sqrt(g (d + H)),
// with tau = t - t0, t0 = (3.8 + H/d) / (k c) (half of Goring's duration). The stroke is
// S = 2 H / (k d) = sqrt(16 H d / 3). Offsets here are from the paddle's start, X(0) taken off.
#include <cmath>

namespace sph::goring {

struct Piston {
  double H, d, g;
  double k() const { return std::sqrt(3.0 * H / (4.0 * d * d * d)); }
  double c() const { return std::sqrt(g * (d + H)); }
  double stroke() const { return 2.0 * H / (k() * d); }
  double t0() const { return (3.8 + H / d) / (k() * c()); }

  // X(t) about the stroke's middle, from the implicit equation by Newton (f' >= 1: one root).
  double centred(double t) const {
    const double kk = k(), cc = c(), a = H / (kk * d), ct = cc * (t - t0());
    double x = a * std::tanh(kk * ct);
    for (int it = 0; it < 50; ++it) {
      const double th = std::tanh(kk * (ct - x));
      const double f = x - a * th, df = 1.0 + a * kk * (1.0 - th * th);
      const double step = f / df;
      x -= step;
      if (std::abs(step) < 1e-15 * (1.0 + std::abs(x))) break;
    }
    return x;
  }
  // The surface elevation above d at the paddle, eta(X(t), t).
  double eta_at_paddle(double t) const {
    const double s = 1.0 / std::cosh(k() * (centred(t) - c() * (t - t0())));
    return H * s * s;
  }
  double offset(double t) const { return t > 0 ? centred(t) - centred(0.0) : 0.0; }  // from the start
  double velocity(double t) const {
    if (t <= 0) return 0.0;
    const double e = eta_at_paddle(t);
    return c() * e / (d + e);
  }
};

}  // namespace sph::goring
