#pragma once
// A hinge line: the horizontal line through `point` normal to the plane of `axis` (horizontal)
// and the vertical, about which a body turns (a flap wave maker). A positive angle turns the
// body's upper part towards +axis: (a, u) -> (a cos + u sin, -a sin + u cos) relative to the hinge.
#include <cmath>

#include "core/vec.hpp"

namespace sph {

template <int D>
struct Hinge {
  Vec<D> point = Vec<D>::Zero();
  int axis = 0;  // the horizontal axis the upper part moves along

  // x turned by the angle (cos c, sin s given) about the hinge.
  Vec<D> turn(const Vec<D>& x, double c, double s) const {
    constexpr int u = up_axis<D>();
    const double ra = x[axis] - point[axis], ru = x[u] - point[u];
    Vec<D> y = x;
    y[axis] = point[axis] + (ra * c + ru * s);
    y[u] = point[u] + (ru * c - ra * s);
    return y;
  }
  // The velocity of the point x of a body turning at omega (rad/s): omega x r.
  Vec<D> velocity(const Vec<D>& x, double omega) const {
    constexpr int u = up_axis<D>();
    Vec<D> v = Vec<D>::Zero();
    v[axis] = omega * (x[u] - point[u]);
    v[u] = -omega * (x[axis] - point[axis]);
    return v;
  }
  // The moment about the hinge of a force f at x, in the sense of a positive angle (power = moment * omega).
  double moment(const Vec<D>& x, const Vec<D>& f) const {
    constexpr int u = up_axis<D>();
    return (x[u] - point[u]) * f[axis] - (x[axis] - point[axis]) * f[u];
  }
};

}  // namespace sph
