#pragma once
// A [[fluid]] box that starts as a solitary wave (`wave = "solitary"`): the box is the still
// water, depth d = its height; its lattice is filled up to the surface of eq. (9),
// bed + d + H sech^2(k (x - crest)), rounded to the nearest row (a column holds round(eta / dx)
// rows above the still water, so that the wave's volume is eq. 9's), and each particle gets the first-order (long-wave) velocity
// of the wave travelling along +x: the depth-averaged u = c eta / (d + eta) of mass conservation
// under a profile that moves at c (eq. 10), and w = -(z - bed) du/dx from continuity.
// (Eq. 9's k = sqrt(3H / (4 d^3)); x is the first axis.)
#include <cmath>

#include "core/vec.hpp"
#include "params/input_error.hpp"
#include "params/param_set.hpp"

namespace sph {

template <int D>
struct InitialSolitaryWave {
  bool on = false;
  double H = 0, d = 0, bed = 0, crest = 0, g = 9.8, dx = 0;

  InitialSolitaryWave() = default;
  InitialSolitaryWave(const ParamSet& f, double gravity, double spacing) : g(gravity), dx(spacing) {
    on = f.str("wave") == "solitary";
    if (!on) return;
    H = f.real("wave_height");
    bed = f.vec<D>("min")[up_axis<D>()];
    d = f.vec<D>("max")[up_axis<D>()] - bed;
    crest = f.real("crest");
    if (!(H > 0) || H / d > 0.6)
      throw InputError(f.where("wave_height") + ": wave = \"solitary\" needs 0 < wave_height <= 0.6 d (the box's "
                                                "height d is the still-water depth)");
  }
  double k() const { return std::sqrt(3.0 * H / (4.0 * d * d * d)); }
  double c() const { return std::sqrt(g * (d + H)); }
  double eta(double x) const {  // above the still water
    const double s = 1.0 / std::cosh(k() * (x - crest));
    return H * s * s;
  }
  // the top of the fill: the crest above the box
  double top(double box_top) const { return on ? box_top + H + dx : box_top; }
  // the point lies in the water (at or below the surface)
  bool holds(const Vec<D>& p) const { return !on || p[up_axis<D>()] < bed + d + eta(p[0]) + 0.5 * dx; }
  double surface(const Vec<D>& p, double box_top) const { return on ? bed + d + eta(p[0]) : box_top; }
  Vec<D> velocity(const Vec<D>& p) const {
    Vec<D> v = Vec<D>::Zero();
    if (!on) return v;
    const double kk = k(), th = std::tanh(kk * (p[0] - crest)), e = eta(p[0]);
    const double dedx = -2.0 * kk * e * th;
    v[0] = c() * e / (d + e);
    v[up_axis<D>()] = -(p[up_axis<D>()] - bed) * c() * d * dedx / ((d + e) * (d + e));
    return v;
  }
};

}  // namespace sph
