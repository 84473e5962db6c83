#pragma once
// sphgeom's estimate of what sphrun will take, before the run: particles, steps, peak memory and
// wall time. The step is the adaptive one, dt = cfl h / (c + v) with v = sqrt(2 g H) the speed
// of a fall over the height H between the lowest fluid particle and the highest fluid or body
// particle (or time.dt when fixed), plus one step per frame (the runner lands on output times);
// the damping phase ends at static equilibrium, which cannot be known before: it is counted at
// the middle of [min_time, max_time], or at max_time when the kernel's fluid lattice is unstable
// under the pressure of the column (analysis/lattice_stability.hpp: the paper's cubic spline at
// h = dx), for such water never comes to rest. The work of a step is in the loops over the
// fluid particles: a part per candidate (the distance filter) and a part per neighbour, about
// (h/dx)^D times those at h = dx; measured, the cost per particle-step grows as about
// (1 + (h/dx)^D) / 2, plus a fixed cost per step (frames, checks) that matters for small cases. Memory
// and throughput are calibrated from measured runs (pipelines/convergence/README.md): peak
// resident memory kBaseBytes + kBytesPerParticle N, and fluid particle-steps per second of CPU
// by dimension; below kParallelMinParticles particles the solver runs on one thread.
#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "analysis/lattice_stability.hpp"
#include "core/particles.hpp"
#include "kernel/cubic_spline.hpp"
#include "kernel/wendland_c2.hpp"
#include "params/case_input.hpp"

namespace sph {

struct CostEstimate {
  std::size_t particles = 0, fluid = 0;
  double damping_steps = 0, steps = 0;  // main phase
  double memory_mb = 0, wall_s = 0;
  int threads = 1;

  // One line a pipeline can read (key value pairs), and one for people.
  std::string line() const {
    return fmt::format("estimate: particles {} fluid {} damping_steps {:.0f} steps {:.0f} memory_mb {:.1f} wall_s {:.1f} "
                       "threads {}\n", particles, fluid, damping_steps, steps, memory_mb, wall_s, threads);
  }
  std::string text() const {
    return fmt::format("estimated run: {} particles, about {:.0f} damping steps + {:.0f} steps, peak memory about {:.0f} "
                       "MB, wall time about {:.0f} s on {} thread{}\n", particles, damping_steps, steps, memory_mb,
                       wall_s, threads, threads > 1 ? "s" : "");
  }
};

// peak resident memory, fitted to the 3D dam break at 25.7 k to 1.03 M particles with the Verlet
// scheme, the larger of the two (pipelines/bench/README.md, memory against the peer)
inline constexpr double kBaseBytes = 13e6;         // resident size of sphrun before the particles
inline constexpr double kBytesPerParticle = 160.0;  // peak resident bytes per particle
// fluid particle-steps per CPU second at h = dx with the cubic spline, measured in the full
// `make convergence` study (one thread per run, two runs side by side): 2D solitary h = 0.02 to
// 0.005, 4.2-4.6e6; 3D houses h = 0.02 and 0.015, 2.1e6; 3D solitary h = 0.02, 2.6e6.
inline constexpr double kStepsPerSecond2D = 4.2e6;
inline constexpr double kStepsPerSecond3D = 2.1e6;
// cost of a step with Wendland C2 relative to the cubic spline (no division, one polynomial:
// measured 0.73 on the 2D solitary case at h = 0.01)
inline constexpr double kWendlandCost = 0.75;
inline constexpr double kSecondsPerStep = 3e-5;     // fixed cost of a step (checks, monitors; the 2D h = 0.02 runs)
inline constexpr double kParallelEfficiency = 0.9;  // per extra thread (measured 1.79 on 2)
inline constexpr std::size_t kParallelMinParticles = 4096;

template <int D>
CostEstimate estimate_cost(const CaseInput& in, const Particles<D>& P, int threads) {
  CostEstimate e;
  e.particles = P.size();
  e.fluid = P.count(Kind::Fluid);
  double zlo = 1e300, zhi = -1e300, zfhi = -1e300;  // fluid bottom, top of fluid and bodies, fluid top
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double z = P.x[up_axis<D>()][i];
    if (P.kind[i] == static_cast<std::uint8_t>(Kind::Fluid)) {
      zlo = std::min(zlo, z);
      zfhi = std::max(zfhi, z);
    }
    if (P.kind[i] != static_cast<std::uint8_t>(Kind::Boundary)) zhi = std::max(zhi, z);
  }
  const double g = in["physics"].real("g"), c = in["physics"].real("c"), h = in["resolution"].real("h");
  const double cfl = in["time"].real("cfl"), dt_fixed = in["time"].real("dt");
  const double v = zhi > zlo ? std::sqrt(2.0 * g * (zhi - zlo)) : 0.0;
  const double dt = dt_fixed > 0 ? dt_fixed : cfl * h / (c + v);
  const double dt_rest = dt_fixed > 0 ? dt_fixed : cfl * h / c;
  const double t_end = in["time"].real("end"), interval = in["output"].real("interval");
  const bool wendland = in["physics"].str("kernel") == "wendland_c2";
  const double dx = h / in["resolution"].real("h_over_dx"), rho0 = in["physics"].real("rho0");
  const double p_bed = rho0 * g * std::max(zfhi - zlo + dx, dx);  // at the bed of the column
  const auto L = make_lattice<D>(lattice_kind(in["resolution"].str("lattice")), dx);
  const bool unstable = g > 0 && e.fluid > 0 &&
                        !(wendland ? lattice_stability<D>(WendlandC2<D>(h), L, rho0, c, p_bed).stable()
                                   : lattice_stability<D>(CubicSpline<D>(h), L, rho0, c, p_bed).stable());
  const double t_damp = unstable ? in["damping"].real("max_time")
                                 : 0.5 * (in["damping"].real("min_time") + in["damping"].real("max_time"));
  e.damping_steps = in["damping"].flag("enabled") ? std::ceil(t_damp / dt_rest) : 0.0;
  e.steps = std::ceil(t_end / dt) + std::ceil(t_end / interval);
  e.memory_mb = (kBaseBytes + kBytesPerParticle * e.particles) / 1e6;
  e.threads = e.particles <= kParallelMinParticles ? 1 : std::max(threads, 1);
  const double rate = (D == 2 ? kStepsPerSecond2D : kStepsPerSecond3D) * (1.0 + kParallelEfficiency * (e.threads - 1));
  const double neighbours = 0.5 * (1.0 + std::pow(in["resolution"].real("h_over_dx"), D));
  e.wall_s = (e.damping_steps + e.steps) * (e.fluid * neighbours * (wendland ? kWendlandCost : 1.0) / rate + kSecondsPerStep);
  return e;
}

}  // namespace sph
