#pragma once
// An absorbing (sponge) zone ([[absorber]]): a box in which the fluid's velocity is relaxed
// toward zero after each step of the main phase, v *= exp(-rate (s/L)^2 dt), with s the distance
// from the zone's entrance along the waves' direction and L the zone's length along it: no
// damping where the waves enter, so that the zone itself reflects little, the full rate at its
// far end. It takes energy out (the stability guard's budget can only fall by it).
#include <cmath>
#include <vector>

#include "core/vec.hpp"

namespace sph {

struct AbsorbingZone {
  std::vector<double> min, max;  // the box
  int axis = 0, sign = 1;        // the waves travel along +/- axis into it
  double rate = 0;               // [1/s] at the far end

  // The relaxation rate at a position (0 outside the box).
  template <int D>
  double rate_at(const Vec<D>& x) const {
    for (int d = 0; d < D; ++d)
      if (x[d] < min[d] || x[d] > max[d]) return 0.0;
    const double L = max[axis] - min[axis];
    const double s = sign > 0 ? x[axis] - min[axis] : max[axis] - x[axis];
    return rate * (s / L) * (s / L);
  }
};

// Relax the fluid velocities in every zone over a step dt (s: the solver's state, SolverState<D>).
template <int D, class State>
void absorb(State& s, const std::vector<AbsorbingZone>& zones, double dt) {
  auto& P = s.P;
  const std::size_t nf = s.fluid_count();
  for (const auto& z : zones)
    for (std::size_t i = 0; i < nf; ++i) {
      const double r = z.rate_at<D>(P.pos(i));
      if (r <= 0) continue;
      const double f = std::exp(-r * dt);
      for (int d = 0; d < D; ++d) P.v[d][i] *= f;
      for (auto& v : s.dv_prev)  // (the Verlet scheme's v(n-1) - v(n), if any)
        if (!v.empty()) v[i] *= static_cast<float>(f);
    }
}

}  // namespace sph
