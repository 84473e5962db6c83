#pragma once
// A piston wave maker for regular waves of height H and period T in depth d: the first-order
// stroke S = H / (H/S)_Biesel(kd) (waves/biesel_transfer.hpp, k from waves/linear_dispersion.hpp),
// f(t) = (S/2) r(t) sin(2 pi t / T), r = (1 - cos(pi t / T_ramp)) / 2 over the first T_ramp (then 1),
// so that the paddle starts from rest without a jolt.
#include <cmath>
#include <numbers>

#include "body/axis_motion.hpp"
#include "waves/biesel_transfer.hpp"
#include "waves/linear_dispersion.hpp"

namespace sph {

template <int D>
class PistonRegularMotion final : public AxisMotion<D> {
 public:
  PistonRegularMotion(int axis, double H, double T, double d, double g, double ramp)
      : AxisMotion<D>(axis), w_(2.0 * std::numbers::pi / T), ramp_(ramp) {
    kd_ = waves::wave_number(T, d, g) * d;
    stroke_ = H / waves::piston_height_over_stroke(kd_);
  }
  const char* name() const override { return "piston_regular"; }
  double along(double t) const override { return t > 0 ? 0.5 * stroke_ * r(t) * std::sin(w_ * t) : 0.0; }
  double along_rate(double t) const override {
    if (t <= 0) return 0.0;
    return 0.5 * stroke_ * (dr(t) * std::sin(w_ * t) + r(t) * w_ * std::cos(w_ * t));
  }
  double stroke() const { return stroke_; }
  double kd() const { return kd_; }

 private:
  double r(double t) const { return t < ramp_ ? 0.5 * (1.0 - std::cos(std::numbers::pi * t / ramp_)) : 1.0; }
  double dr(double t) const {
    return t < ramp_ ? 0.5 * std::numbers::pi / ramp_ * std::sin(std::numbers::pi * t / ramp_) : 0.0;
  }
  double w_, ramp_, kd_ = 0, stroke_ = 0;
};

}  // namespace sph
