#pragma once
// A piston wave maker that makes one solitary wave of height H in depth d: Goring's (1978)
// trajectory (waves/goring_piston.hpp) along the paddle's axis, from rest at t = 0 to rest a
// stroke S = sqrt(16 H d / 3) further, the crest leaving the paddle's mid-stroke at t0.
#include "body/axis_motion.hpp"
#include "waves/goring_piston.hpp"

namespace sph {

template <int D>
class PistonSolitaryMotion final : public AxisMotion<D> {
 public:
  PistonSolitaryMotion(int axis, double H, double d, double g) : AxisMotion<D>(axis), p_{H, d, g} {}
  const char* name() const override { return "piston_solitary"; }
  double along(double t) const override { return p_.offset(t); }
  double along_rate(double t) const override { return p_.velocity(t); }
  const goring::Piston& piston() const { return p_; }

 private:
  goring::Piston p_;
};

}  // namespace sph
