#pragma once
// A prescribed rotation about a fixed hinge (body/hinge.hpp): the body turns by the angle theta(t)
// from its position at release, its points move with omega x r (omega = theta'(t)), and the work
// it does on the fluid is -M omega dt (M the moment of the fluid force about the hinge, RigidBody::moment).
#include "body/hinge.hpp"
#include "body/prescribed_motion.hpp"

namespace sph {

template <int D>
class HingedMotion : public PrescribedMotion<D> {
 public:
  explicit HingedMotion(const Hinge<D>& h) : hinge_(h) {}
  virtual double angle(double t) const = 0;       // theta(t), 0 for t <= 0 [rad]
  virtual double angle_rate(double t) const = 0;  // theta'(t) [rad/s]
  Vec<D> offset(double) const override { return Vec<D>::Zero(); }  // the hinge stays where it is
  Vec<D> velocity(double) const override { return Vec<D>::Zero(); }
  const Hinge<D>* hinge() const override { return &hinge_; }
  double turn(const RigidBody<D>&, double t, double dt) const override { return angle(t + dt) - angle(t); }
  void kick(RigidBody<D>& b, double t, double h, double) const override {
    b.work_in -= h * b.moment * b.omega;  // the work over [t, t + h] at the rate of t
    b.omega = angle_rate(t + h);
  }

 private:
  Hinge<D> hinge_;
};

}  // namespace sph
