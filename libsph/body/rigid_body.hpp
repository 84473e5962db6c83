#pragma once
// Eq. (7), a rigid body (Section 2.3): M dV/dt = F_fluid + M g, the fluid force F of eq. (8)
// summed over its particles. Translation, with a mask of the free axes (the paper's block
// moves vertically only); held fixed until released (after the damping phase); stopped for good
// once its bottom comes within `stop_gap` of the floor. How it moves is its BodyMotion
// (body_motion.hpp): free under eq. (7) unless a prescribed motion is given; a prescribed motion
// may turn it about a hinge (angle, omega, and the moment of the fluid force about the hinge).
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "core/vec.hpp"

namespace sph {

template <int D>
class BodyMotion;

template <int D>
struct RigidBody {
  std::string name;
  std::int32_t tag = -1;
  double mass = 1.0;                  // kg (kg/m in 2D)
  std::array<bool, D> free{};         // translational degrees of freedom
  Vec<D> pos = Vec<D>::Zero();        // reference point: the lowest corner of its box
  Vec<D> vel = Vec<D>::Zero();
  Vec<D> force = Vec<D>::Zero();      // fluid force of eq. (8) at the last evaluation [N, N/m in 2D]
  double floor = 0.0, stop_gap = 0.0; // stop when pos[up] - floor < stop_gap
  bool held = true, stopped = false;
  std::shared_ptr<const BodyMotion<D>> motion;  // null: free, eq. (7)
  double work_in = 0.0;  // work a prescribed motion has done on the fluid [J, J/m in 2D]
  double angle = 0.0, omega = 0.0;  // a hinged body's turn from its release [rad] and rate [rad/s]
  double moment = 0.0;   // moment of the fluid force about its hinge, in the sense of angle [N m, N m/m in 2D]

  bool moving() const { return !held && !stopped; }

  // dV/dt along the free axes (eq. 7).
  Vec<D> accel(double g) const {
    Vec<D> a = force / mass;
    a[up_axis<D>()] -= g;
    for (int d = 0; d < D; ++d)
      if (!free[d]) a[d] = 0.0;
    return a;
  }
};

}  // namespace sph
