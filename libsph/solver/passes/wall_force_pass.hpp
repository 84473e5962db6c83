#pragma once
// The fluid force on the dummy wall particles, summed per tagged group: for a wall particle i,
// m_i times the momentum terms of eq. (1) with eq. (5) of the fluid j near it, the exact
// reaction of what the fluid gets from i (wall_momentum_pass.hpp). A functor of the engine for
// non-fluid particles (neighbour/range_pair_loop.hpp); the pads (j = i, r = 0) add zero.
#include <cstdint>

#include "core/particles.hpp"
#include "solver/passes/momentum_pass.hpp"

namespace sph {

template <int D, class Kernel, class Mass>
struct WallForcePass : MomentumTerms<D, Kernel, Mass> {
  using Own = typename MomentumTerms<D, Kernel, Mass>::Own;
  const double* M;            // m of the wall particles
  const std::int32_t* tag;    // their groups
  const std::uint8_t* wet;    // 1 where fluid is within 2h (wall_pressure_pass.hpp)

  bool skip(std::size_t i) const { return !wet[i]; }

  void finish(std::uint32_t i, const Own&, const double (&sum)[D], Vec<D>* groups) const {
    if (tag[i] < 0) return;
    Vec<D>& f = groups[tag[i]];
    for (int d = 0; d < D; ++d) f[d] += M[i] * sum[d];
  }
};

}  // namespace sph
