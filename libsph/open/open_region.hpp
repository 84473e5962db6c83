#pragma once
// An open boundary's buffer: a box in which the fluid moves at a prescribed velocity U along one
// axis, its rates held (held_rates.hpp), so that the particles there keep their lattice and move
// at U. Two members: an [[inflow]], whose upstream face gets a new layer of particles each time
// the last one has moved a spacing away (inflow_layer.hpp), its density frozen; and a velocity
// outlet ([[outflow]] with a velocity), whose particles are removed as they leave its downstream
// face, its density free (the fluid's pressure reaches it).
#include "core/cosine_ramp.hpp"
#include "core/vec.hpp"

namespace sph {

template <int D>
struct OpenRegion {
  enum class Kind { Inflow, Outlet };
  Kind kind = Kind::Inflow;
  Vec<D> lo = Vec<D>::Zero(), hi = Vec<D>::Zero();  // the box
  int axis = 0;                                     // the axis of the velocity
  double speed = 0;                                 // its component along axis (signed) [m/s]
  CosineRamp ramp;                                  // the velocity's rise from t = 0

  bool inflow() const { return kind == Kind::Inflow; }
  Vec<D> velocity() const {
    Vec<D> u = Vec<D>::Zero();
    u[axis] = speed;
    return u;
  }
  Vec<D> velocity_at(double t) const { return ramp.at(t) * velocity(); }  // (0 before t = 0)
  // Point i of the coordinate arrays x within the box's cross-section (every axis but the flow's).
  template <class X>
  bool across(const X& x, std::size_t i) const {
    for (int d = 0; d < D; ++d)
      if (d != axis && (x[d][i] < lo[d] || x[d][i] > hi[d])) return false;
    return true;
  }
  template <class X>
  bool contains(const X& x, std::size_t i) const {
    return x[axis][i] >= lo[axis] && x[axis][i] <= hi[axis] && across(x, i);
  }
  // Distance of a coordinate along axis from the upstream face, into the box.
  double from_upstream(double s) const { return speed > 0 ? s - lo[axis] : hi[axis] - s; }
  // True for a point of the box's cross-section beyond its downstream face (an outlet's particle that left).
  template <class X>
  bool past_downstream(const X& x, std::size_t i) const {
    return (speed > 0 ? x[axis][i] > hi[axis] : x[axis][i] < lo[axis]) && across(x, i);
  }
};

}  // namespace sph
