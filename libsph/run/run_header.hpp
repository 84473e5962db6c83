#pragma once
// The opening of run.log: what runs (case, threads, the active modules, the parameters the
// solver resolved, the output's size), warnings about the set-up (a fixed step above the
// stability limit, a fluid lattice that cannot stay at rest under pressure), and the monitors,
// outflow regions and gates of the case.
#include <algorithm>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <omp.h>

#include "analysis/lattice_stability.hpp"
#include "core/lattice.hpp"
#include "core/vec_format.hpp"
#include "kernel/kernel_kind.hpp"
#include "neighbour/simd_path.hpp"
#include "params/case_input.hpp"
#include "run/disk_budget.hpp"
#include "run/run_log.hpp"
#include "solver/active_modules.hpp"
#include "solver/stability_limit.hpp"

namespace sph {

// The note on a fluid lattice of this kernel and h/dx that is linearly unstable under the
// pressure of the water column, or nothing.
template <int D>
std::optional<std::string> unstable_lattice_note(const SolverState<D>& sim, const std::string& lattice) {
  const auto& prm = sim.prm;
  double zlo = 1e300, zhi = -1e300;
  for (std::size_t i = 0; i < sim.fluid_count(); ++i) {
    zlo = std::min(zlo, sim.P.x[D - 1][i]);
    zhi = std::max(zhi, sim.P.x[D - 1][i]);
  }
  const double p_bed = prm.rho0 * prm.g * std::max(zhi - zlo + prm.dx, prm.dx);
  const auto L = make_lattice<D>(lattice_kind(lattice), prm.dx);
  const auto ls = visit_kernel<D>(prm.kernel, prm.h, [&](const auto& W) {
    return lattice_stability<D>(W, L, prm.rho0, prm.c, p_bed);
  });
  if (!(prm.g > 0 && sim.fluid_count() > 0 && !ls.stable())) return std::nullopt;
  return fmt::format("note: kernel {} at h/dx = {:.3g}: the {} fluid lattice is linearly unstable under the "
                     "pressure of the water column (growth rate {:.0f} 1/s at {:.0f} Pa; analysis/lattice_stability.hpp), "
                     "so water at rest does not stay at rest after the default damping phase (a still tank keeps moving "
                     "at several % of sqrt(g d)); a jittered lattice (resolution.jitter) with a damping phase run to a "
                     "tight static equilibrium holds it at rest: pipelines/stillwater/still3d_settled.toml",
                     kernel_name(prm.kernel), prm.h / prm.dx, lattice, ls.growth_rate(), p_bed);
}

template <int D>
void log_run_header(RunLog& log, const CaseInput& in, const SolverState<D>& sim,
                    const RunOptions& opt, const DiskBudget& disk) {
  const auto& prm = sim.prm;
  log.say(fmt::format("threads: {}{}; SIMD path {}; CPU {}", omp_get_max_threads(),
                      omp_get_max_threads() == 1 ? " (deterministic: a restart continues bit for bit)" : "",
                      simd_path_note(), cpu_description()));
  log.say(format_active_modules(active_modules(sim, in, opt)));
  log.say(fmt::format("h = {:g} m, dx = {:g} m, c = {:g} m/s, alpha = {:g}, epsilon = {:g}, D = {:g} m^2/s^2, r0 = {:g} m",
                      prm.h, prm.dx, prm.c, prm.alpha, prm.epsilon, prm.D_rep, prm.r0));
  log.say(fmt::format("output: {}; {} free in {}", disk.budget.describe(), human_bytes(disk.free), disk.where));
  if (auto w = time_step_warning(prm)) log.say("warning: " + *w);
  if (auto n = unstable_lattice_note(sim, in["resolution"].str("lattice"))) log.say(*n);
}

// The lines of the case's outflow regions, inflows, velocity outlets and gates.
template <int D>
void log_open_boundaries(RunLog& log, const SolverState<D>& sim, const RunOptions& opt) {
  for (const auto& o : opt.outflow)
    log.say(fmt::format("outflow region [{}] - [{}]", format_coords(o.first, D), format_coords(o.second, D)));
  for (const auto& r : sim.prm.open)
    log.say(fmt::format("{} [{}] - [{}] at {} m/s (held from t = 0)", r.inflow() ? "inflow" : "velocity outlet",
                        format_coords(r.lo, D), format_coords(r.hi, D), format_coords(r.velocity(), D)));
  for (const auto& w : sim.walls)
    if (w.gate) log.say(fmt::format("gate '{}': removed at t = 0", sim.tag_label(w.tag)));
}

}  // namespace sph
