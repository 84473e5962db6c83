#pragma once
// The dummy walls' part of the continuity equation (3) for a fluid particle i: the wall
// particles j near it, with the wall's velocity (boundary/dummy_particles.hpp); added to the
// drho/dt of the fluid pass. No XSPH and no density diffusion across the wall. A functor of the
// pair-loop engine (PairLoop::run_near).
#include <cstdint>

#include "fluid/continuity_equation.hpp"
#include "neighbour/pair_loop.hpp"

namespace sph {

template <int D, class Kernel>
struct WallContinuityPass {
  static constexpr int kSums = 1;
  const double* V0; const double* V1; const double* V2;  // v (the walls': their velocity)
  const float* W0; const float* W1; const float* W2;     // XSPH corrections of the fluid
  const double* M;                                       // m of the wall particles
  float* DR;                                             // in/out: drho/dt
  Kernel K;

  struct Own {
    double bi0, bi1, bi2;  // vbar_i
  };
  Own own(std::uint32_t i) const { return {V0[i] + W0[i], V1[i] + W1[i], V2[i] + W2[i]}; }
  // j is a wall particle, or a pad (i itself, at r = 0: zero)
  void pair(const Own& o, std::size_t j, const PairGeometry& g, LaneSums<kSums> s) const {
    double vr = (o.bi0 - V0[j]) * g.d0 + (o.bi1 - V1[j]) * g.d1;
    if constexpr (D == 3) vr += (o.bi2 - V2[j]) * g.d2;
    s[0] += ContinuityEquation::pair(M[j] * K.dW_over_r(g.r), vr);
  }
  void finish(std::uint32_t i, const Own&, const double (&sum)[kSums], Vec<D>*) const {
    DR[i] = static_cast<float>(DR[i] + sum[0]);
  }
};

}  // namespace sph
