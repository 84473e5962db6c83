#pragma once
// The pressure and density of each dummy wall particle i from the fluid j around it
// (boundary/wall_pressure.hpp, Adami et al. 2012), with its group's acceleration (a body's, or
// zero). A functor of the engine for non-fluid particles (neighbour/range_pair_loop.hpp); the
// pads (j = i, r = 0) are weighed zero.
#include <cstdint>

#include "boundary/wall_pressure.hpp"
#include "core/vec.hpp"
#include "fluid/linear_eos.hpp"
#include "neighbour/pair_loop.hpp"

namespace sph {

template <int D, class Kernel>
struct WallPressurePass {
  static constexpr int kSums = 2 + D;  // sum W, sum P W, sum rho r_ij W
  const double* R;                      // rho of the fluid
  double* Pp;                           // P: the fluid's in, the wall particles' out
  double* Rw;                           // out: rho of the wall particles
  const std::int32_t* tag;              // groups of the wall particles
  const Vec<D>* tag_accel;              // acceleration per group (null: all zero)
  std::uint8_t* wet;                    // out: 1 where fluid is within 2h
  Kernel K;
  LinearEOS eos;
  double g;

  struct Own {};
  Own own(std::uint32_t) const { return {}; }
  void pair(const Own&, std::size_t j, const PairGeometry& gm, LaneSums<kSums> s) const {
    const double w = gm.r2 > 0.0 ? K.W(gm.r) : 0.0;
    const double rw = R[j] * w;
    s[0] += w;
    s[1] += Pp[j] * w;
    s[2] += rw * gm.d0;
    s[3] += rw * gm.d1;
    if constexpr (D == 3) s[4] += rw * gm.d2;
  }
  void finish(std::uint32_t i, const Own&, const double (&sum)[kSums], Vec<D>*) const {
    Vec<D> ga = Vec<D>::Zero(), srw;
    ga[up_axis<D>()] = -g;
    if (tag_accel && tag[i] >= 0) ga -= tag_accel[tag[i]];
    for (int d = 0; d < D; ++d) srw[d] = sum[2 + d];
    const double p = WallPressure::pressure<D>(sum[0], sum[1], srw, ga);
    Pp[i] = p;
    Rw[i] = eos.density(p);
    wet[i] = sum[0] > 0.0;
  }
};

}  // namespace sph
