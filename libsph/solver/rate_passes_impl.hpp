#pragma once
// The passes of rate_passes.hpp for one kernel: the physics functors (solver/passes/) run by the
// pair-loop engine, with the mass and density-diffusion members chosen for the case.
#include "fluid/density_diffusion.hpp"
#include "fluid/particle_mass.hpp"
#include "solver/passes/all_rates_pass.hpp"
#include "solver/passes/momentum_pass.hpp"
#include "solver/passes/wall_continuity_pass.hpp"
#include "solver/passes/wall_force_pass.hpp"
#include "solver/passes/wall_momentum_pass.hpp"
#include "solver/passes/wall_pressure_pass.hpp"
#include "solver/passes/xsph_continuity_pass.hpp"
#include "solver/rate_passes.hpp"

namespace sph {

template <int D>
std::array<const double*, 3> fluid_coordinates(const Particles<D>& P) {
  return {P.x[0].data(), P.x[1].data(), P.x[D - 1].data()};
}

// A pass and, under a symmetry plane, the same pass reading j as its ghost (for the engines).
template <int D, class Pass>
struct WithGhost {
  const Pass& p;
  Pass view;
  const Pass* ghost;
  WithGhost(const Pass& pass, const GhostFields<D>* g)
      : p(pass), view(g ? ghost_view<D>(pass, *g) : pass), ghost(g ? &view : nullptr) {}
};

// f(mass) with the case's mass member.
template <int D, class F>
void with_mass(const RateInputs<D>& in, F&& f) {
  if (in.uniform_mass)
    f(UniformMass{in.m_fluid});
  else
    f(ParticleMass{in.s.P.m.data()});
}

// The XSPH and continuity functor for a mass and density-diffusion member.
template <int D, class K, class Mass, class Diffusion>
XsphContinuityPass<D, K, Mass, Diffusion> xsph_continuity_functor(RateInputs<D>& in, Mass mass, Diffusion diffusion) {
  SolverState<D>& s = in.s;
  const auto& P = s.P;
  return {P.v[0].data(), P.v[1].data(), P.v[D - 1].data(),
          s.xsph[0].data(), s.xsph[1].data(), s.xsph[D - 1].data(),
          P.rho.data(),
          in.xsph_out[0].data(), in.xsph_out[1].data(), in.xsph_out[D - 1].data(),
          s.drho.data(),
          K(s.prm.h), mass, diffusion, XsphCorrection{s.prm.epsilon}};
}

// f(mass, diffusion) with the case's mass and density-diffusion members.
template <int D, class F>
void with_mass_and_diffusion(const RateInputs<D>& in, F&& f) {
  const auto& prm = in.s.prm;
  with_mass(in, [&](auto mass) {
    if (prm.delta > 0)
      f(mass, DeltaSphDiffusion(prm.delta, prm.h, prm.c, prm.rho0, prm.g));
    else
      f(mass, NoDensityDiffusion{});
  });
}

// The dummy walls' terms in the continuity of the fluid, with the XSPH velocities of the last
// evaluation, as the fluid pass.
template <int D, class K, SimdPath S>
void wall_continuity_rates(RateInputs<D>& in) {
  SolverState<D>& s = in.s;
  const auto& P = s.P;
  const WallContinuityPass<D, K> w{P.v[0].data(), P.v[1].data(), P.v[D - 1].data(),
                                   s.xsph[0].data(), s.xsph[1].data(), s.xsph[D - 1].data(),
                                   P.m.data(), s.drho.data(), K(s.prm.h)};
  const auto q = on_simd_path<S>(w);
  const WithGhost<D, decltype(q)> g(q, in.ghosts);
  in.loop.run_near(q, fluid_coordinates(P), 4.0 * s.prm.h * s.prm.h, [&](const double* x) { return in.dummy.rows_near(x); },
                   0, nullptr, g.ghost);
}

template <int D, class K, SimdPath S>
void xsph_continuity_rates(RateInputs<D>& in) {
  const auto& prm = in.s.prm;
  with_mass_and_diffusion(in, [&](auto mass, auto diffusion) {
    const auto q = on_simd_path<S>(xsph_continuity_functor<D, K>(in, mass, diffusion));
    const WithGhost<D, decltype(q)> g(q, in.ghosts);
    in.loop.run(q, fluid_coordinates(in.s.P), 4.0 * prm.h * prm.h, 0, nullptr, g.ghost);
  });
  if (in.dummy.on()) wall_continuity_rates<D, K, S>(in);
}

// The dummy walls around the fluid: their pressure from it, then their terms in its momentum,
// then their forces per group (the reaction), added to s.tag_force.
template <int D, class K, SimdPath S>
void wall_momentum_rates(RateInputs<D>& in) {
  SolverState<D>& s = in.s;
  auto& P = s.P;
  const auto& prm = s.prm;
  const auto X = fluid_coordinates(P);
  const double r2 = 4.0 * prm.h * prm.h;
  const std::size_t nf = s.fluid_count();
  auto fluid_rows = [&](const double* x) { return in.loop.grid().rows_near(x); };
  WallPressurePass<D, K> wp{P.rho.data(), P.p.data(), P.rho.data(), P.tag.data(),
                            in.tag_accel.empty() ? nullptr : in.tag_accel.data(), in.dummy.wet(), K(prm.h),
                            LinearEOS(prm.c, prm.rho0), prm.g};
  const auto qp = on_simd_path<S>(wp);
  const WithGhost<D, decltype(qp)> gp(qp, in.ghosts);
  in.wall_loop.run(qp, X, r2, nf, P.size(), fluid_rows, 0, nullptr, gp.ghost);
  const ArtificialViscosity visc{s.alpha, prm.c, prm.h};
  WallMomentumPass<D, K> wm{{P.v[0].data(), P.v[1].data(), P.v[D - 1].data(), P.rho.data(), P.p.data(), K(prm.h),
                             ParticleMass{P.m.data()}, visc},
                            s.acc[0].data(), s.acc[1].data(), s.acc[D - 1].data()};
  const auto qm = on_simd_path<S>(wm);
  const WithGhost<D, decltype(qm)> gm(qm, in.ghosts);
  in.loop.run_near(qm, X, r2, [&](const double* x) { return in.dummy.rows_near(x); }, 0, nullptr, gm.ghost);
  with_mass(in, [&](auto mass) {
    WallForcePass<D, K, decltype(mass)> wf{{P.v[0].data(), P.v[1].data(), P.v[D - 1].data(), P.rho.data(),
                                            P.p.data(), K(prm.h), mass, visc},
                                           P.m.data(), P.tag.data(), in.dummy.wet()};
    const auto qf = on_simd_path<S>(wf);
    const WithGhost<D, decltype(qf)> gf(qf, in.ghosts);
    in.wall_loop.run(qf, X, r2, nf, P.size(), fluid_rows, s.tag_names.size(), &s.tag_force, gf.ghost);  // added
  });
}

// The momentum functor with the repulsive boundary models, for a mass member.
template <int D, class K, class Mass>
MomentumPass<D, K, Mass, RepulsiveParticles<D>, RepulsiveWalls<D>> momentum_functor(RateInputs<D>& in, Mass mass) {
  SolverState<D>& s = in.s;
  const auto& P = s.P;
  const auto& prm = s.prm;
  return {{P.v[0].data(), P.v[1].data(), P.v[D - 1].data(), P.rho.data(), P.p.data(), K(prm.h), mass,
           ArtificialViscosity{s.alpha, prm.c, prm.h}},
          P.m.data(), &P,
          s.acc[0].data(), s.acc[1].data(), s.acc[D - 1].data(),
          prm.g,
          {in.particles, in.walls},
          in.ghosts ? &in.ghosts->plane : nullptr, prm.r0};
}

template <int D, class K, SimdPath S>
void momentum_rates(RateInputs<D>& in) {
  SolverState<D>& s = in.s;
  const auto& prm = s.prm;
  with_mass(in, [&](auto mass) {
    const auto q = on_simd_path<S>(momentum_functor<D, K>(in, mass));
    const WithGhost<D, decltype(q)> g(q, in.ghosts);
    s.pair_count = in.loop.run(q, fluid_coordinates(s.P), 4.0 * prm.h * prm.h, s.tag_names.size(), &s.tag_force,
                               g.ghost);
  });
  if (in.dummy.on()) wall_momentum_rates<D, K, S>(in);
}

// Every rate from the current state: one neighbour walk of both functors (all_rates_pass.hpp);
// with dummy walls, the two passes one after the other (their wall passes come between).
template <int D, class K, SimdPath S>
void all_rates(RateInputs<D>& in) {
  if (in.dummy.on()) {
    xsph_continuity_rates<D, K, S>(in);
    momentum_rates<D, K, S>(in);
    return;
  }
  SolverState<D>& s = in.s;
  const auto& prm = s.prm;
  with_mass_and_diffusion(in, [&](auto mass, auto diffusion) {
    using A = decltype(xsph_continuity_functor<D, K>(in, mass, diffusion));
    using B = decltype(momentum_functor<D, K>(in, mass));
    const auto q = on_simd_path<S>(AllRatesPass<D, A, B>{xsph_continuity_functor<D, K>(in, mass, diffusion),
                                                         momentum_functor<D, K>(in, mass)});
    const WithGhost<D, decltype(q)> g(q, in.ghosts);
    s.pair_count = in.loop.run(q, fluid_coordinates(s.P), 4.0 * prm.h * prm.h, s.tag_names.size(), &s.tag_force,
                               g.ghost);
  });
}

// Each pass is tagged with S (on_simd_path), so that the loop engine's instantiations of this
// path's translation unit are its own.
template <int D, SimdPath S>
RatePasses<D> rate_passes_on(KernelKind k) {
  return visit_kernel<D>(k, 1.0, [](auto kernel) {
    using K = decltype(kernel);
    return RatePasses<D>{&xsph_continuity_rates<D, K, S>, &momentum_rates<D, K, S>, &all_rates<D, K, S>};
  });
}

}  // namespace sph
