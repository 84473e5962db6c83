#pragma once
// Linear (Airy) dispersion relation, omega^2 = g k tanh(k d): the wave number k of a wave of
// period T in depth d, by Newton from the deep/shallow-water blend of Fenton & McKee (1990).
#include <cmath>
#include <numbers>

namespace sph::waves {

inline double wave_number(double T, double d, double g) {
  const double w = 2.0 * std::numbers::pi / T, k0 = w * w / g;  // deep-water k
  double k = k0 / std::pow(std::tanh(std::pow(k0 * d, 0.75)), 2.0 / 3.0);
  for (int it = 0; it < 50; ++it) {
    const double th = std::tanh(k * d);
    const double f = g * k * th - w * w, df = g * th + g * k * d * (1.0 - th * th);
    const double step = f / df;
    k -= step;
    if (std::abs(step) < 1e-14 * k) break;
  }
  return k;
}

}  // namespace sph::waves
