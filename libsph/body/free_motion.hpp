#pragma once
// Eq. (7), free motion: M dV/dt = F_fluid + M g along the body's free axes (rigid_body.hpp).
// The paper's block (Section 2.3): it stops for good once its bottom is within stop_gap (2h)
// of the floor.
#include "body/body_motion.hpp"

namespace sph {

template <int D>
class FreeMotion final : public BodyMotion<D> {
 public:
  const char* name() const override { return "free"; }
  void kick(RigidBody<D>& b, double, double h, double g) const override { b.vel += h * b.accel(g); }
  Vec<D> displacement(const RigidBody<D>& b, double, double dt) const override { return dt * b.vel; }
  void end_step(RigidBody<D>& b) const override {
    if (b.pos[up_axis<D>()] - b.floor < b.stop_gap) {
      b.stopped = true;
      b.vel.setZero();
    }
  }
};

// The motion of b: its own, or free (eq. 7).
template <int D>
const BodyMotion<D>& motion_of(const RigidBody<D>& b) {
  static const FreeMotion<D> free_motion;
  return b.motion ? *b.motion : free_motion;
}

}  // namespace sph
