#pragma once
// The paddle stroke of a regular-wave maker at the still-water surface: X(t) = (S/2) r(t) sin(2 pi t / T),
// r = (1 - cos(pi t / T_ramp)) / 2 over the first T_ramp (then 1), so that the paddle starts from
// rest without a jolt; S from Biesel's first-order transfer function of the paddle (piston or flap).
#include <cmath>
#include <numbers>

#include "core/cosine_ramp.hpp"

namespace sph {

class RegularStroke {
 public:
  RegularStroke(double stroke, double period, double ramp) : stroke_(stroke), w_(2.0 * std::numbers::pi / period), ramp_{ramp} {}
  double at(double t) const { return t > 0 ? 0.5 * stroke_ * r(t) * std::sin(w_ * t) : 0.0; }
  double rate(double t) const {
    if (t <= 0) return 0.0;
    return 0.5 * stroke_ * (dr(t) * std::sin(w_ * t) + r(t) * w_ * std::cos(w_ * t));
  }
  double stroke() const { return stroke_; }

 private:
  double r(double t) const { return ramp_.at(t); }
  double dr(double t) const { return ramp_.rate(t); }
  double stroke_, w_;
  CosineRamp ramp_;
};

}  // namespace sph
