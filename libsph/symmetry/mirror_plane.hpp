#pragma once
// A mirror-symmetry plane x[axis] = at ([domain] symmetry_axis, symmetry_at): the scene is
// symmetric about it and only the side x[axis] <= at is simulated. Each particle within 2h of the
// plane has a ghost, its mirror image (position reflected, the normal velocity component negated),
// which is a neighbour like any other (ghost particles, Libersky et al. 1993); a particle on the
// plane carries half its mass (its ghost the other half). axis < 0: no plane.
#include "core/vec.hpp"

namespace sph {

template <int D>
struct MirrorPlane {
  int axis = -1;
  double at = 0.0;

  bool on() const { return axis >= 0; }
  // True when x (a point of the kept side) is closer than r to the plane.
  bool reaches(const double* x, double r) const { return on() && at - x[axis] < r; }
  bool reaches(const Vec<D>& x, double r) const { return on() && at - x[axis] < r; }
  double reflect(double c) const { return 2.0 * at - c; }  // of the axis coordinate
  Vec<D> reflect(Vec<D> x) const {
    x[axis] = reflect(x[axis]);
    return x;
  }
  Vec<D> flip(Vec<D> v) const {  // a vector's mirror image
    v[axis] = -v[axis];
    return v;
  }
  // A load on a part together with its mirror image: for a part across the plane, the load on
  // the whole part of the symmetric scene (the normal component cancels).
  Vec<D> with_image(const Vec<D>& f) const { return on() ? Vec<D>(f + flip(f)) : f; }
};

}  // namespace sph
