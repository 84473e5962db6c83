#pragma once
// Prescribed motion: the body's displacement from its position at release is a given function
// of time, s(t), with velocity s'(t) (a wave maker's paddle). The leapfrog takes the exact
// displacement s(t + dt) - s(t) each step and the velocity s'(t + h) at each half kick; the
// work the body does on the fluid, -F . V per unit time (F the fluid force of eq. 8 on it), is
// added up in RigidBody::work_in for the stability guard's energy budget. Two sources of s(t):
// a sine along one axis, and a table of (t, s) points interpolated linearly.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "body/body_motion.hpp"

namespace sph {

template <int D>
class PrescribedMotion : public BodyMotion<D> {
 public:
  virtual Vec<D> offset(double t) const = 0;    // s(t); s = 0 before release (t <= 0)
  virtual Vec<D> velocity(double t) const = 0;  // s'(t)
  bool prescribed() const override { return true; }
  void kick(RigidBody<D>& b, double t, double h, double) const override {
    b.work_in -= h * b.force.dot(b.vel);  // the work over [t, t + h] at the velocity of t
    b.vel = velocity(t + h);
  }
  Vec<D> displacement(const RigidBody<D>&, double t, double dt) const override { return offset(t + dt) - offset(t); }
};

// s(t) = A sin(2 pi t / T) along one axis.
template <int D>
class SineMotion final : public PrescribedMotion<D> {
 public:
  SineMotion(int axis, double amplitude, double period) : axis_(axis), a_(amplitude), w_(2 * std::numbers::pi / period) {
    if (axis < 0 || axis >= D || !(period > 0)) throw std::invalid_argument("SineMotion: axis or period out of range");
  }
  const char* name() const override { return "sine"; }
  Vec<D> offset(double t) const override {
    Vec<D> s = Vec<D>::Zero();
    s[axis_] = t > 0 ? a_ * std::sin(w_ * t) : 0.0;
    return s;
  }
  Vec<D> velocity(double t) const override {
    Vec<D> v = Vec<D>::Zero();
    v[axis_] = t > 0 ? a_ * w_ * std::cos(w_ * t) : 0.0;
    return v;
  }

 private:
  int axis_;
  double a_, w_;
};

// s(t) from a table of times (increasing) and offsets, linear between them, held at the ends.
template <int D>
class TableMotion final : public PrescribedMotion<D> {
 public:
  TableMotion(std::vector<double> t, std::vector<Vec<D>> s) : t_(std::move(t)), s_(std::move(s)) {
    if (t_.size() < 2 || t_.size() != s_.size()) throw std::invalid_argument("TableMotion: needs two or more (t, s) rows");
    for (std::size_t k = 1; k < t_.size(); ++k)
      if (!(t_[k] > t_[k - 1])) throw std::invalid_argument("TableMotion: times must increase");
  }
  const char* name() const override { return "table"; }
  Vec<D> offset(double t) const override {
    if (t <= t_.front()) return s_.front();
    if (t >= t_.back()) return s_.back();
    const std::size_t k = segment(t);
    const double f = (t - t_[k]) / (t_[k + 1] - t_[k]);
    return s_[k] + f * (s_[k + 1] - s_[k]);
  }
  Vec<D> velocity(double t) const override {
    if (t < t_.front() || t >= t_.back()) return Vec<D>::Zero();
    const std::size_t k = segment(t);
    return (s_[k + 1] - s_[k]) / (t_[k + 1] - t_[k]);
  }

 private:
  std::size_t segment(double t) const {  // k with t_[k] <= t < t_[k + 1]
    return static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  }
  std::vector<double> t_;
  std::vector<Vec<D>> s_;
};

}  // namespace sph
