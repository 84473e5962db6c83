#pragma once
// A flap wave maker for regular waves of height H and period T in depth d: a paddle hinged at the
// bed whose face crosses the still-water level (a height d above the hinge) at X(t) of
// body/regular_stroke.hpp, with the stroke S = H / (H/S)_Biesel,flap(kd) (waves/biesel_transfer.hpp):
// theta(t) = atan(X(t) / d), turning about the hinge (body/hinged_motion.hpp).
#include <cmath>

#include "body/hinged_motion.hpp"
#include "body/regular_stroke.hpp"
#include "waves/biesel_transfer.hpp"
#include "waves/linear_dispersion.hpp"

namespace sph {

template <int D>
class FlapRegularMotion final : public HingedMotion<D> {
 public:
  FlapRegularMotion(const Hinge<D>& hinge, double H, double T, double d, double g, double ramp)
      : HingedMotion<D>(hinge), d_(d), kd_(waves::wave_number(T, d, g) * d),
        x_(H / waves::flap_height_over_stroke(kd_), T, ramp) {}
  const char* name() const override { return "flap_regular"; }
  double angle(double t) const override { return std::atan(x_.at(t) / d_); }
  double angle_rate(double t) const override {
    const double x = x_.at(t);
    return x_.rate(t) * d_ / (d_ * d_ + x * x);
  }
  double surface_offset(double t) const { return x_.at(t); }  // X(t): the face at the still-water level
  double stroke() const { return x_.stroke(); }
  double kd() const { return kd_; }

 private:
  double d_, kd_;
  RegularStroke x_;
};

}  // namespace sph
