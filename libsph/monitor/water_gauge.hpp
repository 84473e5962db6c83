#pragma once
// Water-level gauge: the free-surface height eta above a horizontal position, by the fluid-
// fraction method of analysis/free_surface.hpp (the highest point of the vertical where the
// kernel-interpolated fluid fraction reaches a threshold, 0.5 by default), evaluated on the
// solver's particle arrays.
// NaN where no fluid particle lies within 2h of the vertical (a dry gauge).
#include "analysis/free_surface.hpp"
#include "core/particles.hpp"
#include "core/vec.hpp"

namespace sph {

// xh: the horizontal coordinates (x in 2D; x, y in 3D); threshold: the fluid fraction that
// counts as water (0.5 by default; lower reads a thin bore one particle layer earlier).
template <int D>
double gauge_level(const Particles<D>& P, double h, double dx, const double* xh, double threshold = 0.5) {
  return FreeSurface(fluid_cloud<D>(P, h, dx, xh)).eta(xh, threshold);
}

}  // namespace sph
