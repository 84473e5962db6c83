#pragma once
// The body-motion family: how a rigid body moves in the leapfrog (solver/leapfrog.cpp). Two
// kinds: free under eq. (7) (free_motion.hpp, the paper's falling block) and prescribed as a
// function of time (prescribed_motion.hpp: a wave maker's paddle), which declares the work it
// does on the fluid, so that the stability guard does not take it for energy created. A motion
// may also turn the body about a hinge (body/hinged_motion.hpp: a flap).
#include <memory>

#include "body/hinge.hpp"
#include "body/rigid_body.hpp"

namespace sph {

template <int D>
class BodyMotion {
 public:
  virtual ~BodyMotion() = default;
  virtual const char* name() const = 0;
  // A half kick: the velocity at t + h from that at t (h = dt / 2; t from the release).
  virtual void kick(RigidBody<D>& b, double t, double h, double g) const = 0;
  // The displacement over [t, t + dt], with the velocity of the half step.
  virtual Vec<D> displacement(const RigidBody<D>& b, double t, double dt) const = 0;
  // After the step's last kick: a stop rule (the free block stops near the bed).
  virtual void end_step(RigidBody<D>&) const {}
  // True when the motion is imposed: it may put energy into the case (RigidBody::work_in).
  virtual bool prescribed() const { return false; }
  // A turning body's hinge (null: the body translates only) and its angle over [t, t + dt].
  virtual const Hinge<D>* hinge() const { return nullptr; }
  virtual double turn(const RigidBody<D>&, double, double) const { return 0.0; }
};

}  // namespace sph
