#pragma once
// A start without a jolt: r(t) = (1 - cos(pi t / T)) / 2 over the first T (then 1; 0 before t = 0;
// T = 0: 1 at once), and its rate. The regular-wave paddles' stroke and the open boundaries'
// velocity rise by it.
#include <cmath>
#include <numbers>

namespace sph {

struct CosineRamp {
  double T = 0;  // [s]
  double at(double t) const {
    if (t < 0) return 0.0;
    return t < T ? 0.5 * (1.0 - std::cos(std::numbers::pi * t / T)) : 1.0;
  }
  double rate(double t) const {
    return t >= 0 && t < T ? 0.5 * std::numbers::pi / T * std::sin(std::numbers::pi * t / T) : 0.0;
  }
};

}  // namespace sph
