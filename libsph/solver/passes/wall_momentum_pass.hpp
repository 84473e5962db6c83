#pragma once
// The dummy walls' part of the momentum equation (1) with eq. (5) for a fluid particle i: the
// wall particles j near it, with their extrapolated pressure and density and the wall's
// velocity (boundary/dummy_particles.hpp); added to the dv/dt of the fluid pass. A functor of
// the pair-loop engine (PairLoop::run_near).
#include <cstdint>

#include "fluid/particle_mass.hpp"
#include "solver/passes/momentum_pass.hpp"

namespace sph {

template <int D, class Kernel>
struct WallMomentumPass : MomentumTerms<D, Kernel, ParticleMass> {
  using Own = typename MomentumTerms<D, Kernel, ParticleMass>::Own;
  float* A0; float* A1; float* A2;  // in/out: dv/dt

  void finish(std::uint32_t i, const Own&, const double (&sum)[D], Vec<D>*) const {
    A0[i] = static_cast<float>(A0[i] + sum[0]);
    A1[i] = static_cast<float>(A1[i] + sum[1]);
    if constexpr (D == 3) A2[i] = static_cast<float>(A2[i] + sum[2]);
  }
};

}  // namespace sph
