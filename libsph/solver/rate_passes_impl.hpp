#pragma once
// The passes of rate_passes.hpp for one kernel: the physics functors (solver/passes/) run by the
// pair-loop engine, with the mass and density-diffusion members chosen for the case.
#include "fluid/density_diffusion.hpp"
#include "fluid/particle_mass.hpp"
#include "solver/passes/momentum_pass.hpp"
#include "solver/passes/xsph_continuity_pass.hpp"
#include "solver/rate_passes.hpp"

namespace sph {

template <int D>
std::array<const double*, 3> fluid_coordinates(const Particles<D>& P) {
  return {P.x[0].data(), P.x[1].data(), P.x[D - 1].data()};
}

// f(mass) with the case's mass member.
template <int D, class F>
void with_mass(const RateInputs<D>& in, F&& f) {
  if (in.uniform_mass)
    f(UniformMass{in.m_fluid});
  else
    f(ParticleMass{in.s.P.m.data()});
}

template <int D, class K>
void xsph_continuity_rates(RateInputs<D>& in) {
  SolverState<D>& s = in.s;
  const auto& P = s.P;
  const auto& prm = s.prm;
  auto run = [&](auto mass, auto diffusion) {
    XsphContinuityPass<D, K, decltype(mass), decltype(diffusion)> p{
        P.v[0].data(), P.v[1].data(), P.v[D - 1].data(),
        s.xsph[0].data(), s.xsph[1].data(), s.xsph[D - 1].data(),
        P.rho.data(),
        in.xsph_out[0].data(), in.xsph_out[1].data(), in.xsph_out[D - 1].data(),
        s.drho.data(),
        K(prm.h), mass, diffusion, XsphCorrection{prm.epsilon}};
    in.loop.run(p, fluid_coordinates(P), 4.0 * prm.h * prm.h);
  };
  with_mass(in, [&](auto mass) {
    if (prm.delta > 0)
      run(mass, DeltaSphDiffusion(prm.delta, prm.h, prm.c, prm.rho0, prm.g));
    else
      run(mass, NoDensityDiffusion{});
  });
}

template <int D, class K>
void momentum_rates(RateInputs<D>& in) {
  SolverState<D>& s = in.s;
  const auto& P = s.P;
  const auto& prm = s.prm;
  with_mass(in, [&](auto mass) {
    MomentumPass<D, K, decltype(mass), RepulsiveParticles<D>, RepulsiveWalls<D>> p{
        P.v[0].data(), P.v[1].data(), P.v[D - 1].data(),
        P.rho.data(), P.p.data(), P.m.data(), &P,
        s.acc[0].data(), s.acc[1].data(), s.acc[D - 1].data(),
        K(prm.h), mass, ArtificialViscosity{s.alpha, prm.c, prm.h}, prm.g,
        {in.particles, in.walls}};
    s.pair_count = in.loop.run(p, fluid_coordinates(P), 4.0 * prm.h * prm.h, s.tag_names.size(), &s.tag_force);
  });
}

template <int D>
RatePasses<D> rate_passes(KernelKind k) {
  return visit_kernel<D>(k, 1.0, [](auto kernel) {
    using K = decltype(kernel);
    return RatePasses<D>{&xsph_continuity_rates<D, K>, &momentum_rates<D, K>};
  });
}

}  // namespace sph
