#pragma once
// A prescribed motion along one axis: s(t) = f(t) e_axis, for the wave makers whose paddle
// moves along x (a piston). Subclasses give the scalar f(t) and f'(t).
#include <stdexcept>

#include "body/prescribed_motion.hpp"

namespace sph {

template <int D>
class AxisMotion : public PrescribedMotion<D> {
 public:
  explicit AxisMotion(int axis) : axis_(axis) {
    if (axis < 0 || axis >= D) throw std::invalid_argument("AxisMotion: axis out of range");
  }
  virtual double along(double t) const = 0;        // f(t), 0 for t <= 0
  virtual double along_rate(double t) const = 0;   // f'(t)
  Vec<D> offset(double t) const override { return unit() * along(t); }
  Vec<D> velocity(double t) const override { return unit() * along_rate(t); }
  int axis() const { return axis_; }

 private:
  Vec<D> unit() const {
    Vec<D> e = Vec<D>::Zero();
    e[axis_] = 1.0;
    return e;
  }
  int axis_;
};

}  // namespace sph
