#pragma once
// Stops a run whose numbers are going wrong before they turn into frames of garbage, and says
// what went wrong. Called after every step (RunHooks::check); two checks besides the solver's own
// (NaN, density off by 30 %, a particle through a wall or out of the domain):
//  1. growing density oscillation: beyond the stability limit of the leapfrog (dt omega > 2 for
//     the fastest acoustic mode of eqs. 1, 3, 4) that mode grows by a factor |lambda| > 1 per
//     step and flips sign every step. A fluid particle whose step-to-step density change flips
//     sign and grows for `osc_steps` steps in a row, ending above 1e-3 rho0, stops the run (the
//     solver keeps the record as it steps: density_oscillation.hpp).
//     Stable runs show short runs of such steps only (measured: at most 4 in a row, see
//     tests/stability/README.md).
//  2. energy: in the main phase the mechanical energy (energy_budget.hpp: fluid kinetic,
//     potential, elastic, wall potential, and the rigid bodies) must not exceed its value at
//     t = 0 by more than energy_margin * E_s, with E_s the energy scale of the case: the
//     potential energy of fluid and bodies above the lowest fluid particle plus the initial
//     kinetic energy. The work of prescribed bodies and of open boundaries (an inflow) is subtracted
//     (EnergyBudget::input); any other rise is numerical.
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "solver/blowup_site.hpp"
#include "solver/energy_budget.hpp"
#include "core/vec_format.hpp"
#include "solver/solver_state.hpp"
#include "solver/stability_limit.hpp"

namespace sph {

struct StabilityGuardOptions {
  int osc_steps = 8;            // consecutive growing sign flips that stop a run (ending in a change
                                // above DensityOscillation::kLoudFraction of rho0)
  double energy_margin = 0.05;  // allowed rise of the mechanical energy, fraction of E_s
  int energy_every = 20;        // steps between energy evaluations (each loops over all particles)
};

template <int D>
class StabilityGuard {
 public:
  explicit StabilityGuard(StabilityGuardOptions o = {}) : o_(o), limit_(o.osc_steps) {}

  // A reason to stop the run, or nothing. Call after every step (damping phase included).
  // True when check() reads the particles after this step (its energy evaluation); otherwise it
  // reads the state's scalars only (a distributed run then gathers no particles).
  bool wants_state(const SolverState<D>& s) const {
    return s.time >= 0 && (!started_ || s.steps % o_.energy_every == 0);
  }
  std::optional<std::string> check(const SolverState<D>& s) {
    if (!have_gaps_) gaps0_ = fluid_wall_gaps(s), have_gaps_ = true;  // the fluid's gaps at the start
    if (auto bad = check_oscillation(s)) return bad;
    if (s.time >= 0 && (!started_ || s.steps % o_.energy_every == 0)) return check_energy(s);
    return std::nullopt;
  }

  // The cause of a blow-up as the run's data show it: a time step at its limit
  // (stability_limit.hpp), else the site of the particle that went wrong (blowup_site.hpp): a
  // gap the fluid started with at a wall is the cause; at a wall, part or body, in a jet or in
  // the bulk the site comes first, then what the parameters and the largest speed suggest.
  std::string cause(const SolverState<D>& s) const {
    if (step_at_limit(s.prm, vmax_)) return blowup_cause(s.prm, vmax_);
    const BlowupSite site = classify_blowup_site(s, gaps0_, stop_id_);
    if (site.kind == BlowupSite::Kind::Gap) return site.text;
    return site.text + "; " + blowup_cause(s.prm, vmax_);
  }

  // Figures of the run so far (for logs and tests).
  double max_speed() const { return vmax_; }
  int longest_streak() const { return longest_; }
  double energy_start() const { return e0_; }
  double energy_scale() const { return scale_; }
  double max_energy_rise() const { return max_rise_; }  // J (J/m in 2D), largest E(t) - E(0) seen
  std::string summary() const {
    if (!started_)
      return fmt::format("stability guard: longest growing density oscillation {} steps (limit {}); mechanical energy "
                         "not measured (the run stopped before t = 0)", longest_, limit_);
    return fmt::format("stability guard: longest growing density oscillation {} steps (limit {}); mechanical "
                       "energy at t = 0 {:.6g} J{}, largest rise {:+.3g} J = {:+.2f} % of the energy scale {:.4g} "
                       "J{} (limit {:.1f} %)", longest_, limit_, e0_, D == 2 ? "/m" : "", max_rise_,
                       scale_ > 0 ? 100 * max_rise_ / scale_ : 0.0, scale_, D == 2 ? "/m" : "", 100 * o_.energy_margin);
  }

 private:
  StabilityGuardOptions o_;
  int longest_ = 0;
  int limit_;        // the streak limit of the last check (streak_limit)
  double vmax_ = 0;  // largest fluid speed at the checks that passed
  bool started_ = false;
  double e0_ = 0, scale_ = 0, max_rise_ = -std::numeric_limits<double>::infinity();
  RepulsiveParticles<D> energy_cells_;  // kept between the energy checks (no allocation once grown)
  std::vector<double> gaps0_;           // per wall, the fluid's distance to it at the first check
  bool have_gaps_ = false;
  std::int64_t stop_id_ = -1;           // the particle a stop by the oscillation check names

  // The streak that stops a run: osc_steps, and with the Verlet scheme verlet_steps more. Its
  // odd-even mode flips the density change every step and may grow until the next step from the
  // current state (every verlet_steps-th) cuts it (tests/stability/README.md); a step above the
  // stability limit grows through those steps too.
  int streak_limit(const SolverState<D>& s) const {
    return s.scheme() == TimeScheme::Verlet ? o_.osc_steps + s.prm.verlet_steps : o_.osc_steps;
  }
  // The solver's drift keeps the record (density_oscillation.hpp); the guard reads its last step.
  std::optional<std::string> check_oscillation(const SolverState<D>& s) {
    const OscillationStep& o = s.oscillation();
    longest_ = std::max(longest_, o.longest);
    limit_ = streak_limit(s);
    if (o.loud_streak >= limit_) {
      stop_id_ = o.loud_id;
      std::string where;
      for (std::size_t i = 0; i < s.fluid_count(); ++i)
        if (s.P.id[i] == o.loud_id) where = " at (" + format_position<D>(s.P.pos(i)) + ")";
      return fmt::format("the density of fluid particle {}{} flipped the sign of its step-to-step change "
                         "and grew for {} steps in a row, to {:+.3g} kg/m^3 per step at t = {:.6f} s: a growing "
                         "oscillation, the signature of a time step above the stability limit",
                         o.loud_id, where, o.loud_streak, o.loud_change, s.time);
    }
    const double v = s.step_end_max_speed();
    if (std::isfinite(v)) vmax_ = std::max(vmax_, v);
    return std::nullopt;
  }

  std::optional<std::string> check_energy(const SolverState<D>& s) {
    const EnergyBudget e = energy_budget(s, energy_cells_);
    if (!started_) {
      started_ = true;
      e0_ = e.created();
      double zmin = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < s.P.size(); ++i)
        if (s.is_fluid(i)) zmin = std::min(zmin, s.P.x[up_axis<D>()][i]);
      if (!std::isfinite(zmin)) zmin = 0;
      double m_fluid = 0;
      for (std::size_t i = 0; i < s.P.size(); ++i)
        if (s.is_fluid(i)) m_fluid += s.P.m[i];
      double m_body = 0;
      for (const auto& b : s.bodies) m_body += b.mass;
      scale_ = (e.potential - m_fluid * s.prm.g * zmin) + (e.bodies - m_body * s.prm.g * zmin) + e.kinetic;
      return std::nullopt;
    }
    const double rise = e.created() - e0_;
    max_rise_ = std::max(max_rise_, rise);
    if (scale_ > 0 && rise > o_.energy_margin * scale_)
      return fmt::format("the mechanical energy rose by {:.4g} J{} ({:.1f} % of the energy scale {:.4g} J{}, limit "
                         "{:.1f} %) since t = 0 at t = {:.6f} s (kinetic {:.4g}, potential {:.4g}, elastic {:.4g}, "
                         "wall {:.4g}, bodies {:.4g}): energy is being created",
                         rise, D == 2 ? "/m" : "", 100 * rise / scale_, scale_, D == 2 ? "/m" : "",
                         100 * o_.energy_margin, s.time, e.kinetic, e.potential, e.elastic, e.wall, e.bodies);
    return std::nullopt;
  }
};

}  // namespace sph
