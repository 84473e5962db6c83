#pragma once
// Adami, Hu & Adams 2012 (J. Comput. Phys. 231, eq. 27): the pressure of a dummy wall particle w
// extrapolated from the fluid f around it,
//   P_w = (sum_f P_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf) / sum_f W_wf,   r_wf = r_w - r_f,
// with a_w the wall's acceleration; its density from the equation of state (eq. 4) inverted.
// Clamped at 0: a wall in tension would pull the water of a run-up or a jet onto it (that made
// energy in the dam break, pipelines/dambreak/README.md). No fluid near: P_w = 0.
#include <algorithm>

#include "core/vec.hpp"

namespace sph {

struct WallPressure {
  // sw = sum W, spw = sum P_f W, srw = sum rho_f r_wf W; ga = g - a_w.
  template <int D>
  static double pressure(double sw, double spw, const Vec<D>& srw, const Vec<D>& ga) {
    return sw > 0 ? std::max(0.0, (spw + ga.dot(srw)) / sw) : 0.0;
  }
};

}  // namespace sph
