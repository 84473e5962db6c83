#pragma once
// The time-step limit of each time scheme (solver/leapfrog.cpp, verlet.cpp), and what a blow-up
// most likely came from (the line sphrun writes after "error: numerical blow-up"). The limits are
// measured on the solitary case (tests/stability/README.md); the adaptive step (time.cfl = 0.25)
// is 4.2 below the leapfrog's, 1.5 below the Verlet scheme's (a three-level scheme: about half).
#include <optional>
#include <string>

#include <fmt/format.h>

#include "boundary/repulsive_stiffness.hpp"
#include "solver/solver_params.hpp"

namespace sph {

inline constexpr double kCourantLimit = 1.05;         // largest stable C of dt = C h / (c + max|v|), measured
inline constexpr double kCourantLimitVerlet = 0.37;   // the same with time.scheme = "verlet" (0.42 blew up)

template <int D>
double courant_limit(const SolverParams<D>& p) {
  return p.scheme == TimeScheme::Verlet ? kCourantLimitVerlet : kCourantLimit;
}

// The largest stable step at fluid speed vmax.
template <int D>
double stable_step_limit(const SolverParams<D>& p, double vmax = 0.0) {
  return courant_limit(p) * p.h / (p.c + vmax);
}

// A warning before the run when a fixed time step exceeds the limit at rest, or the limit of the
// boundary model's stiffness (boundary/repulsive_stiffness.hpp).
template <int D>
std::optional<std::string> time_step_warning(const SolverParams<D>& p) {
  const double wall = repulsive_stable_dt(RepulsiveForce{p.D_rep, p.r0});
  if (p.dt_fixed > wall)
    return fmt::format("time.dt = {:g} s is {:.2f} times the stability limit sqrt(2) r0 / sqrt(D) = {:.3g} s of the "
                       "repulsive boundary force of eq. (6) (r0 = {:g} m, D = {:g} m^2/s^2): expect particles to go "
                       "through the walls; use time.dt below {:.3g} s, or 0 (adaptive)",
                       p.dt_fixed, p.dt_fixed / wall, wall, p.r0, p.D_rep, wall);
  if (p.dt_fixed <= 0 || p.dt_fixed <= stable_step_limit(p)) return std::nullopt;
  return fmt::format("time.dt = {:g} s is {:.2f} times the stability limit {:.3g} h / c = {:g} s of the {} (h = {:g} "
                     "m, c = {:g} m/s): expect the run to blow up; use time.dt below {:g} s, or 0 (adaptive)",
                     p.dt_fixed, p.dt_fixed / stable_step_limit(p), courant_limit(p), stable_step_limit(p),
                     time_scheme_name(p.scheme), p.h, p.c, stable_step_limit(p));
}

// Whether the time step itself is at its limit (the first two causes of blowup_cause).
template <int D>
bool step_at_limit(const SolverParams<D>& p, double vmax) {
  return (p.dt_fixed > 0 && p.dt_fixed > 0.9 * stable_step_limit(p, vmax)) ||
         (p.dt_fixed <= 0 && p.cfl > 0.9 * courant_limit(p));
}

// The most likely cause of a blow-up, from the parameters and the largest fluid speed seen.
template <int D>
std::string blowup_cause(const SolverParams<D>& p, double vmax) {
  const double lim = stable_step_limit(p, vmax);
  if (p.dt_fixed > 0 && p.dt_fixed > 0.9 * lim)
    return fmt::format("the fixed time step time.dt = {:g} s is {:.2f} times the stability limit {:.3g} h / (c + "
                       "max|v|) = {:.3g} s of the {} (h = {:g} m, c = {:g} m/s, largest fluid speed {:.3g} "
                       "m/s): reduce time.dt below {:.3g} s, or set it to 0 (adaptive)",
                       p.dt_fixed, p.dt_fixed / lim, courant_limit(p), lim, time_scheme_name(p.scheme), p.h, p.c, vmax,
                       0.9 * lim);
  if (p.dt_fixed <= 0 && p.cfl > 0.9 * courant_limit(p))
    return fmt::format("time.cfl = {:g} is near or above the stability limit {:.3g} of the {}: use 0.25 (the "
                       "default)", p.cfl, courant_limit(p), time_scheme_name(p.scheme));
  if (vmax > 0.2 * p.c)
    return fmt::format("the sound speed physics.c = {:g} m/s is only {:.1f} times the largest fluid speed {:.3g} "
                       "m/s; weak compressibility needs c of about 10 times it (density variations ~ (v/c)^2): "
                       "raise physics.c", p.c, p.c / vmax, vmax);
  return fmt::format("the time step is within its limit (time.{} = {:g}) and c = {:g} m/s is {:.0f} times the largest "
                     "fluid speed {:.3g} m/s: raise physics.alpha (viscosity) or physics.D (wall repulsion), or refine "
                     "resolution.h", p.dt_fixed > 0 ? "dt" : "cfl", p.dt_fixed > 0 ? p.dt_fixed : p.cfl, p.c,
                     vmax > 0 ? p.c / vmax : 0.0, vmax);
}

}  // namespace sph
