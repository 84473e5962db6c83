#pragma once
// A piston wave maker for regular waves of height H and period T in depth d: the first-order
// stroke S = H / (H/S)_Biesel(kd) (waves/biesel_transfer.hpp, k from waves/linear_dispersion.hpp),
// the paddle at f(t) = X(t) of body/regular_stroke.hpp (ramped over the first T_ramp).
#include "body/axis_motion.hpp"
#include "body/regular_stroke.hpp"
#include "waves/biesel_transfer.hpp"
#include "waves/linear_dispersion.hpp"

namespace sph {

template <int D>
class PistonRegularMotion final : public AxisMotion<D> {
 public:
  PistonRegularMotion(int axis, double H, double T, double d, double g, double ramp)
      : AxisMotion<D>(axis), kd_(waves::wave_number(T, d, g) * d), x_(H / waves::piston_height_over_stroke(kd_), T, ramp) {}
  const char* name() const override { return "piston_regular"; }
  double along(double t) const override { return x_.at(t); }
  double along_rate(double t) const override { return x_.rate(t); }
  double stroke() const { return x_.stroke(); }
  double kd() const { return kd_; }

 private:
  double kd_;
  RegularStroke x_;
};

}  // namespace sph
